// The run folder's records (SPEC 12): one row of sedimentation.csv or compression.csv per
// recorded state, the state files, ParaView files and summary.json. Every file is
// rewritten atomically when it changes, so a reader never sees half a file.
#pragma once

#include <string>
#include <vector>

#include "engine/checkpoint/byte_stream.hpp"
#include "engine/core/simulation.hpp"
#include "engine/output/state_files.hpp"

namespace claydem::engine {

// The observables of one recorded state (SPEC 11).
struct Record {
  std::string stage;  // "sedimentation" | "compression"
  std::string state;  // the state file's name (states/NAME.csv)
  long long step = 0;
  double wallTime = 0;                // seconds since the run started
  double targetPressure = 0;          // the load step's target [MPa] (compression), 0 otherwise
  bool converged = false;             // the rest / equilibrium criteria were met
  double pTop = 0, pBottom = 0;       // wall force / cross-section [MPa]
  Mat3 contactStress = Mat3::Zero();  // Love-Weber [MPa]
  double voidRatio = 0;               // of the box between the walls (SPEC 11)
  double bedVoidRatio = 0;            // of the bed: the box cut at the highest platelet point
  CoordinationCounts coordination;
  Mat3 fabric = Mat3::Zero();
  double fabricIndex = 0;
  std::array<int, 9> inclinations{};
  // SPEC 10's rest criteria (engine/core/rest_criteria.hpp) at the recorded step.
  double meanForceRatio = 0, maxForceRatio = 0;
  double maxBodyRatio = 0;     // diagnostic: the largest per-body |F| / S
  double maxDisplacement = 0;  // largest point displacement in the last step [nm]
  int unsupported = 0;         // platelets whose cluster nothing carries
  double pTopWindow = 0;       // <p_top> over the last check window [MPa] (compression)
  long long stageSteps = 0;    // steps the stage or level used
  std::string restFailed;      // the criteria not met (empty when converged)
  double kineticEnergy = 0;    // [zJ]
  double inertiaRatio = 1;
  double height = 0;  // box height [nm]
  double iv = 0;      // filled when the curve reaches 100 and 1000 kPa
};

Record observe(const Simulation& sim, const std::string& stage, const std::string& state);

// e of the bed: the box cut at the highest platelet point (during sedimentation the top
// wall is far above the bed, so the box's e stays at its initial value). O(N), no pairs.
double bedVoidRatio(const Simulation& sim);

// 10 significant digits; empty for a non-finite value (an empty CSV cell).
std::string formatNumber(double x);

// The CSV text of a list of records (header + rows), SI-friendly units in the column names.
std::string recordsCsv(const std::vector<Record>& records);

class RunRecorder {
 public:
  RunRecorder(std::string outDir, bool states, bool paraview);
  // Writes states/NAME.csv (and .vtp), appends the row, rewrites the stage's CSV.
  void record(const Simulation& sim, Record record);
  const std::vector<Record>& sedimentation() const { return sedimentation_; }
  const std::vector<Record>& compression() const { return compression_; }
  void writeSummary(const std::string& json) const;
  const std::vector<PvdEntry>& pvdEntries() const { return pvd_; }

  // Checkpoints: the rows so far (with every field, doubles as their bits) and the ParaView
  // collection's entries, so that a resumed run writes the same files.
  void save(checkpoint::ByteWriter& out) const;
  void restore(checkpoint::ByteReader& in);

 private:
  void writeState(const Simulation& sim, const std::string& name, long long step);
  std::string outDir_;
  bool states_, paraview_;
  std::vector<Record> sedimentation_, compression_;
  std::vector<PvdEntry> pvd_;
};

}  // namespace claydem::engine
