#include "engine/protocol/run_recorder.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "engine/output/atomic_file.hpp"
#include "physics/units.hpp"

namespace claydem::engine {
namespace {

constexpr double kKiloPascal = 1e3 * units::kPascal;  // 1 kPa in MPa

}  // namespace

std::string formatNumber(double x) {
  if (!std::isfinite(x)) return "";
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.10g", x);
  return buffer;
}

double bedVoidRatio(const Simulation& sim) {
  const Configuration& c = sim.configuration();
  Box bed = c.box;
  bed.upper.z() = std::min(bed.upper.z(), sim.highestPoint());
  return voidRatio(bed.volume(), solidVolume(sim.library().prisms(), c));
}

Record observe(const Simulation& sim, const std::string& stage, const std::string& state) {
  Record r;
  r.stage = stage;
  r.state = state;
  r.step = sim.stepCount();
  const Configuration& c = sim.configuration();
  const Box& box = c.box;
  const StepStats& st = sim.stats();
  const double area = box.crossSection();
  r.pTop = st.wallForce[Wall::Top] / area;
  r.pBottom = st.wallForce[Wall::Floor] / area;
  const std::vector<PairSample> pairs = sim.pairSamples();
  r.contactStress = contactStress(pairs, sim.wallSamples(), box.volume());
  r.voidRatio = voidRatio(sim.library().prisms(), c);
  r.bedVoidRatio = bedVoidRatio(sim);
  r.coordination = coordination(pairs, static_cast<int>(c.size()));
  r.fabric = fabricTensor(c);
  r.fabricIndex = fabricIndex(r.fabric);
  r.inclinations = inclinationHistogram(c);
  r.meanForceRatio = st.meanForceRatio;
  r.maxForceRatio = st.maxForceRatio;
  r.maxBodyRatio = st.maxBodyRatio;
  r.maxDisplacement = st.maxDisplacement;
  r.unsupported = st.unsupportedBodies;
  r.pTopWindow = r.pTop;
  r.kineticEnergy = st.kineticEnergy;
  r.inertiaRatio = st.inertiaRatio;
  r.height = box.height();
  r.iv = std::nan("");
  return r;
}

std::string recordsCsv(const std::vector<Record>& records) {
  std::ostringstream out;
  out << "state,stage,step,wall_time_s,target_kPa,converged,p_kPa,p_bottom_kPa,p_contact_kPa,"
         "sxx_kPa,syy_kPa,szz_kPa,sxy_kPa,sxz_kPa,syz_kPa,e,e_bed,Iv,CN,CN_contact,n_interacting,"
         "n_contact,n_face_face,n_edge_face,n_other,IF,Fxx,Fyy,Fzz,Fxy,Fxz,Fyz";
  for (int b = 0; b < 9; ++b) out << ",incl_" << 10 * b << "_" << 10 * (b + 1);
  out << ",mean_force_ratio,max_force_ratio,max_body_ratio,max_step_m,unsupported,"
         "p_window_kPa,steps,kinetic_energy_J,inertia_ratio,height_m,rest_failed\n";
  for (const Record& r : records) {
    const Mat3& s = r.contactStress;
    const Mat3& f = r.fabric;
    const CoordinationCounts& n = r.coordination;
    out << r.state << ',' << r.stage << ',' << r.step << ',' << formatNumber(r.wallTime) << ','
        << (r.targetPressure > 0 ? formatNumber(r.targetPressure / kKiloPascal) : "") << ','
        << (r.converged ? 1 : 0) << ',' << formatNumber(r.pTop / kKiloPascal) << ','
        << formatNumber(r.pBottom / kKiloPascal) << ',' << formatNumber(s(2, 2) / kKiloPascal);
    for (const auto& [a, b] : {std::pair{0, 0}, {1, 1}, {2, 2}, {0, 1}, {0, 2}, {1, 2}}) {
      out << ',' << formatNumber(s(a, b) / kKiloPascal);
    }
    out << ',' << formatNumber(r.voidRatio) << ',' << formatNumber(r.bedVoidRatio) << ','
        << formatNumber(r.iv) << ',' << formatNumber(n.cn) << ',' << formatNumber(n.cnContact)
        << ',' << n.interacting << ',' << n.contacts << ',' << n.faceToFace << ',' << n.edgeToFace
        << ',' << n.other << ',' << formatNumber(r.fabricIndex);
    for (const auto& [a, b] : {std::pair{0, 0}, {1, 1}, {2, 2}, {0, 1}, {0, 2}, {1, 2}}) {
      out << ',' << formatNumber(f(a, b));
    }
    for (int count : r.inclinations) out << ',' << count;
    out << ',' << formatNumber(r.meanForceRatio) << ',' << formatNumber(r.maxForceRatio) << ','
        << formatNumber(r.maxBodyRatio) << ',' << formatNumber(r.maxDisplacement / units::kMetre)
        << ',' << r.unsupported << ',' << formatNumber(r.pTopWindow / kKiloPascal) << ','
        << r.stageSteps << ',' << formatNumber(r.kineticEnergy / units::kJoule) << ','
        << formatNumber(r.inertiaRatio) << ',' << formatNumber(r.height / units::kMetre) << ",\""
        << r.restFailed << "\"\n";
  }
  return out.str();
}

RunRecorder::RunRecorder(std::string outDir, bool states, bool paraview)
    : outDir_(std::move(outDir)), states_(states), paraview_(paraview) {
  ensureDirectory(outDir_);
  if (states_ || paraview_) ensureDirectory(outDir_ + "/states");
}

void RunRecorder::writeState(const Simulation& sim, const std::string& name, long long step) {
  if (states_)
    writeFileAtomically(outDir_ + "/states/" + name + ".csv", stateCsv(sim.configuration()));
  if (paraview_) {
    writeFileAtomically(outDir_ + "/states/" + name + ".vtp",
                        paraviewPolyData(sim.library().prisms(), sim.configuration()));
    pvd_.push_back({static_cast<double>(step), "states/" + name + ".vtp"});
    writeFileAtomically(outDir_ + "/states.pvd", paraviewCollection(pvd_));
  }
}

void RunRecorder::record(const Simulation& sim, Record record) {
  writeState(sim, record.state, record.step);
  if (record.stage == "sedimentation") {
    sedimentation_.push_back(std::move(record));
    writeFileAtomically(outDir_ + "/sedimentation.csv", recordsCsv(sedimentation_));
    return;
  }
  compression_.push_back(std::move(record));
  // Iv needs e100 and e1000 from the whole curve (Eq. 17): recomputed at every record, on
  // the target levels (the measured stress is within the tolerance of them).
  std::vector<CurvePoint> curve;
  for (const Record& r : compression_) {
    curve.push_back({r.targetPressure > 0 ? r.targetPressure : r.pTop, r.voidRatio});
  }
  const std::vector<double> iv = voidIndex(curve);
  for (std::size_t k = 0; k < compression_.size(); ++k) compression_[k].iv = iv[k];
  writeFileAtomically(outDir_ + "/compression.csv", recordsCsv(compression_));
}

void RunRecorder::writeSummary(const std::string& json) const {
  // SPEC 12 lists compression.csv among a run's outputs: a run without compression
  // (`compression: none`) has it with the header and no rows, as readers expect.
  if (compression_.empty()) writeFileAtomically(outDir_ + "/compression.csv", recordsCsv({}));
  writeFileAtomically(outDir_ + "/summary.json", json);
}

namespace {

void writeRecord(checkpoint::ByteWriter& out, const Record& r) {
  out.string(r.stage);
  out.string(r.state);
  out.i64(r.step);
  out.f64(r.wallTime);
  out.f64(r.targetPressure);
  out.boolean(r.converged);
  out.f64(r.pTop);
  out.f64(r.pBottom);
  out.mat3(r.contactStress);
  out.f64(r.voidRatio);
  out.f64(r.bedVoidRatio);
  const CoordinationCounts& c = r.coordination;
  for (const int k : {c.interacting, c.contacts, c.faceToFace, c.edgeToFace, c.other}) out.i32(k);
  out.f64(c.cn);
  out.f64(c.cnContact);
  out.mat3(r.fabric);
  out.f64(r.fabricIndex);
  for (const int k : r.inclinations) out.i32(k);
  out.f64(r.meanForceRatio);
  out.f64(r.maxForceRatio);
  out.f64(r.maxBodyRatio);
  out.f64(r.maxDisplacement);
  out.i32(r.unsupported);
  out.f64(r.pTopWindow);
  out.i64(r.stageSteps);
  out.string(r.restFailed);
  out.f64(r.kineticEnergy);
  out.f64(r.inertiaRatio);
  out.f64(r.height);
  out.f64(r.iv);
}

Record readRecord(checkpoint::ByteReader& in) {
  Record r;
  r.stage = in.string();
  r.state = in.string();
  r.step = in.i64();
  r.wallTime = in.f64();
  r.targetPressure = in.f64();
  r.converged = in.boolean();
  r.pTop = in.f64();
  r.pBottom = in.f64();
  r.contactStress = in.mat3();
  r.voidRatio = in.f64();
  r.bedVoidRatio = in.f64();
  CoordinationCounts& c = r.coordination;
  c.interacting = in.i32();
  c.contacts = in.i32();
  c.faceToFace = in.i32();
  c.edgeToFace = in.i32();
  c.other = in.i32();
  c.cn = in.f64();
  c.cnContact = in.f64();
  r.fabric = in.mat3();
  r.fabricIndex = in.f64();
  for (int& k : r.inclinations) k = in.i32();
  r.meanForceRatio = in.f64();
  r.maxForceRatio = in.f64();
  r.maxBodyRatio = in.f64();
  r.maxDisplacement = in.f64();
  r.unsupported = in.i32();
  r.pTopWindow = in.f64();
  r.stageSteps = in.i64();
  r.restFailed = in.string();
  r.kineticEnergy = in.f64();
  r.inertiaRatio = in.f64();
  r.height = in.f64();
  r.iv = in.f64();
  return r;
}

void writeRecords(checkpoint::ByteWriter& out, const std::vector<Record>& records) {
  out.u64(records.size());
  for (const Record& r : records) writeRecord(out, r);
}

std::vector<Record> readRecords(checkpoint::ByteReader& in) {
  std::vector<Record> records(in.count(100));
  for (Record& r : records) r = readRecord(in);
  return records;
}

}  // namespace

void RunRecorder::save(checkpoint::ByteWriter& out) const {
  out.tag("RECO");
  writeRecords(out, sedimentation_);
  writeRecords(out, compression_);
  out.u64(pvd_.size());
  for (const PvdEntry& e : pvd_) {
    out.f64(e.time);
    out.string(e.file);
  }
}

void RunRecorder::restore(checkpoint::ByteReader& in) {
  in.tag("RECO");
  sedimentation_ = readRecords(in);
  compression_ = readRecords(in);
  pvd_.assign(in.count(16), PvdEntry{});
  for (PvdEntry& e : pvd_) {
    e.time = in.f64();
    e.file = in.string();
  }
}

}  // namespace claydem::engine
