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
  r.pTop = st.wallForce[5] / area;
  r.pBottom = st.wallForce[4] / area;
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
  out << ",mean_force_ratio,max_force_ratio,kinetic_energy_J,inertia_ratio,height_m\n";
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
        << formatNumber(r.kineticEnergy / units::kJoule) << ',' << formatNumber(r.inertiaRatio)
        << ',' << formatNumber(r.height / units::kMetre) << '\n';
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
  writeFileAtomically(outDir_ + "/summary.json", json);
}

}  // namespace claydem::engine
