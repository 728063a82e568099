// Simulation::saveState / restoreState (issue 4): a simulation restored from a checkpoint
// taken mid-run continues bit for bit like the uninterrupted one, through broad-phase
// rebuilds (the AABB tree is not saved: this is the proof that rebuilding it from the boxes
// gives the same pair list), top-wall moves, contacts with histories and GJK warm starts,
// and on another thread count. A payload that does not fit is refused.
#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>

#include "engine/checkpoint/byte_stream.hpp"
#include "engine/core/simulation.hpp"
#include "engine/protocol/generation.hpp"
#include "geometry/templates.hpp"

namespace claydem::engine {
namespace {

using checkpoint::ByteReader;
using checkpoint::ByteWriter;

const std::vector<geometry::Prism>& templates() {
  static const std::vector<geometry::Prism> t = geometry::paperTemplates();
  return t;
}

Configuration cloud() {
  GenerationParams gen;
  gen.count = 24;
  gen.voidRatio = 10.0;
  gen.lateralSize = 2500.0;
  gen.seed = 11;
  Result<Configuration> c = generateAssembly(templates(), gen);
  EXPECT_TRUE(c.ok()) << c.error();
  return std::move(c).value();
}

std::string state(const Simulation& sim) {
  ByteWriter out;
  sim.saveState(out);
  return out.take();
}

// The protocol's own wall program: fall freely, then push the top wall down.
double wallStep(long long step) { return step < 150 ? 0.0 : -0.05; }

TEST(CheckpointSimulation, RestoredRunContinuesBitForBit) {
  omp_set_num_threads(1);
  const SimulationParams params;
  Simulation reference(templates(), cloud(), params);
  std::string saved;
  const long long saveAt = 120, total = 320;
  for (long long s = 0; s < total; ++s) {
    if (s == saveAt) saved = state(reference);
    reference.setTopWall(s == 150 ? reference.highestPoint() + 6.0 : reference.box().upper.z());
    reference.step(wallStep(s));
  }
  ASSERT_FALSE(saved.empty());
  // The reference run must exercise what the checkpoint has to carry.
  EXPECT_GT(reference.stats().contactPairs + reference.stats().interactingPairs, 0);

  // Restored into a fresh Simulation (empty configuration, empty tree), on two threads.
  omp_set_num_threads(2);
  Simulation restored(templates(), Configuration{}, params);
  ByteReader in(saved, "checkpoint");
  restored.restoreState(in);
  in.expectEnd();
  EXPECT_EQ(restored.stepCount(), saveAt);
  EXPECT_EQ(state(restored), saved) << "save -> restore -> save is the identity";
  int rebuilds = 0;
  for (long long s = saveAt; s < total; ++s) {
    restored.setTopWall(s == 150 ? restored.highestPoint() + 6.0 : restored.box().upper.z());
    restored.step(wallStep(s));
    rebuilds += restored.stats().rebuilt ? 1 : 0;
  }
  omp_set_num_threads(1);
  EXPECT_GT(rebuilds, 2) << "the broad phase must be rebuilt after the restore";
  EXPECT_EQ(restored.stepCount(), reference.stepCount());
  EXPECT_TRUE(state(restored) == state(reference)) << "the restored run diverged";
  EXPECT_EQ(restored.configuration().positions, reference.configuration().positions);
}

TEST(CheckpointSimulation, RestoreIntoAUsedSimulationAlsoContinuesBitForBit) {
  omp_set_num_threads(1);
  const SimulationParams params;
  Simulation a(templates(), cloud(), params);
  for (int s = 0; s < 60; ++s) a.step();
  const std::string saved = state(a);
  for (int s = 0; s < 60; ++s) a.step();
  // b has run elsewhere: its tree holds stale boxes.
  Simulation b(templates(), cloud(), params);
  for (int s = 0; s < 90; ++s) b.step();
  ByteReader in(saved, "checkpoint");
  b.restoreState(in);
  for (int s = 0; s < 60; ++s) b.step();
  EXPECT_TRUE(state(a) == state(b));
}

// The comparison above can fail: a checkpoint whose first position differs by one unit in
// the last place (the lowest mantissa bit of platelet 0's x, at payload byte 40: tag, three
// counts, dt and its template id come first) gives a different state.
TEST(CheckpointSimulation, OneUlpOffDiverges) {
  omp_set_num_threads(1);
  const SimulationParams params;
  Simulation a(templates(), cloud(), params);
  for (int s = 0; s < 60; ++s) a.step();
  std::string saved = state(a);
  const double x = a.configuration().positions[0].x();
  saved[40] = static_cast<char>(saved[40] ^ 1);
  Simulation b(templates(), Configuration{}, params);
  ByteReader in(saved, "checkpoint");
  b.restoreState(in);
  ASSERT_NE(b.configuration().positions[0].x(), x);
  EXPECT_EQ(std::abs(b.configuration().positions[0].x() - x),
            std::nextafter(x, 2 * x) - x);  // one ulp
  for (int s = 0; s < 60; ++s) {
    a.step();
    b.step();
  }
  EXPECT_FALSE(state(a) == state(b));
}

TEST(CheckpointSimulation, APayloadThatDoesNotFitIsRefused) {
  const SimulationParams params;
  Simulation a(templates(), cloud(), params);
  for (int s = 0; s < 5; ++s) a.step();
  const std::string saved = state(a);
  Simulation b(templates(), Configuration{}, params);
  ByteReader truncated(std::string_view(saved).substr(0, saved.size() / 2), "c.bin");
  EXPECT_THROW(b.restoreState(truncated), checkpoint::CheckpointError);
  ByteReader wrongTag("XXXX", "c.bin");
  EXPECT_THROW(b.restoreState(wrongTag), checkpoint::CheckpointError);
}

}  // namespace
}  // namespace claydem::engine
