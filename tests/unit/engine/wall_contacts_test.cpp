// The wall contacts kept only within reach (engine/core/wall_contacts.hpp): which (body, wall)
// entries a plan keeps, the gaps beyond reach, the shear histories carried across plans, and a
// checkpoint's dense record read back exactly.
#include "engine/core/wall_contacts.hpp"

#include <gtest/gtest.h>

#include <limits>

#include "geometry/templates.hpp"

namespace claydem::engine {
namespace {

constexpr double kReach = 1.8;  // [nm]

struct Bed {
  PlateletLibrary library{geometry::paperTemplates(), 1650e-6, 1650e-6, 9.81e-9,
                          physics::ContactRadius::EqualVolumeSphere};
  Box box;
  std::vector<Vec3> centroids;
  std::vector<int> templateIds;
  WallContacts walls;
  double radius = 0;  // the octagon's bounding radius [nm]

  Bed() {
    box.upper = Vec3(3000.0, 3000.0, 10000.0);
    radius = library[0].boundingRadius;
    // 0: just above the floor, centred; 1: in the middle of the box; 2: in the floor's corner
    // against x_min.
    centroids = {Vec3(1500.0, 1500.0, radius + 1.0), Vec3(1500.0, 1500.0, 5000.0),
                 Vec3(radius + 0.5, 1500.0, radius + 1.5)};
    templateIds.assign(centroids.size(), 0);
    walls.reset(centroids.size());
  }
  void plan() { walls.plan(box, centroids, templateIds, library, kReach); }
};

TEST(WallContacts, APlanKeepsOnlyTheWallsWithinReachAndBoundsTheOthers) {
  Bed bed;
  bed.plan();
  EXPECT_TRUE(bed.walls.near(0, Wall::Floor));
  EXPECT_TRUE(bed.walls.near(2, Wall::Floor));
  EXPECT_TRUE(bed.walls.near(2, Wall::XMin));
  int near = 0;
  for (std::size_t i = 0; i < 3; ++i)
    for (const Wall w : kWalls) near += bed.walls.near(i, w) ? 1 : 0;
  EXPECT_EQ(near, 3) << "body 1 reaches no wall, body 0 only the floor";

  // Beyond reach: no contact, and the bounding sphere's distance as the gap's lower bound.
  EXPECT_EQ(bed.walls.find(1, Wall::Floor), nullptr);
  EXPECT_FALSE(bed.walls.contact(1, Wall::Floor));
  EXPECT_DOUBLE_EQ(bed.walls.gap(1, Wall::Floor), 5000.0 - bed.radius);
  EXPECT_DOUBLE_EQ(bed.walls.gap(1, Wall::Top), 5000.0 - bed.radius);
  EXPECT_DOUBLE_EQ(bed.walls.gap(0, Wall::XMin), 1500.0 - bed.radius);
  const physics::WallContactForce far = bed.walls.at(1, Wall::XMax);
  EXPECT_FALSE(far.contact);
  EXPECT_DOUBLE_EQ(far.gap, 1500.0 - bed.radius);
  EXPECT_TRUE(far.force.isZero());
  // Within reach and not yet evaluated: no contact at the bound, until the wall stage writes it.
  ASSERT_NE(bed.walls.find(2, Wall::XMin), nullptr);
  EXPECT_FALSE(bed.walls.find(2, Wall::XMin)->contact);
  EXPECT_DOUBLE_EQ(bed.walls.gap(2, Wall::XMin), 0.5);

  std::vector<Wall> visited;
  bed.walls.forEachNear(2, [&](Wall w, const physics::WallContactForce&) { visited.push_back(w); });
  EXPECT_EQ(visited, (std::vector<Wall>{Wall::XMin, Wall::Floor})) << "in Wall order";
}

TEST(WallContacts, AShearHistoryLastsWhileItsWallStaysWithinReach) {
  Bed bed;
  bed.plan();
  bed.walls.historyEntry(0, Wall::Floor).shearForce = Vec3(1.0, 2.0, 0.0);
  bed.walls.historyEntry(2, Wall::Floor).shearForce = Vec3(3.0, 0.0, 0.0);
  bed.walls.historyEntry(2, Wall::XMin).shearForce = Vec3(0.0, 4.0, 5.0);
  bed.walls.outputEntry(2, Wall::XMin).contact = true;
  EXPECT_TRUE(bed.walls.contact(2, Wall::XMin));

  // Body 2 leaves x_min's reach (its entries before it move) and body 1 comes to the top wall.
  bed.centroids[2].x() += 100.0;
  bed.box.upper.z() = 5000.0 + bed.radius + 1.0;
  bed.plan();
  EXPECT_FALSE(bed.walls.near(2, Wall::XMin));
  EXPECT_TRUE(bed.walls.near(1, Wall::Top));
  EXPECT_EQ(bed.walls.history(0, Wall::Floor).shearForce, Vec3(1.0, 2.0, 0.0));
  EXPECT_EQ(bed.walls.history(2, Wall::Floor).shearForce, Vec3(3.0, 0.0, 0.0));
  EXPECT_TRUE(bed.walls.history(2, Wall::XMin).shearForce.isZero());
  EXPECT_TRUE(bed.walls.history(1, Wall::Top).shearForce.isZero());
  EXPECT_FALSE(bed.walls.contact(2, Wall::XMin)) << "outputs are re-evaluated every step";

  // Back within reach, it starts without history: a contact that opened forgets its spring.
  bed.centroids[2].x() -= 100.0;
  bed.plan();
  EXPECT_TRUE(bed.walls.near(2, Wall::XMin));
  EXPECT_TRUE(bed.walls.history(2, Wall::XMin).shearForce.isZero());
  EXPECT_EQ(bed.walls.history(2, Wall::Floor).shearForce, Vec3(3.0, 0.0, 0.0));
}

TEST(WallContacts, APeriodicBoxHasOnlyTheFloorAndTheTop) {
  Bed bed;
  bed.box.periodic = true;
  bed.plan();
  for (const Wall w : {Wall::XMin, Wall::XMax, Wall::YMin, Wall::YMax}) {
    EXPECT_FALSE(bed.walls.near(2, w));
    EXPECT_EQ(bed.walls.gap(2, w), std::numeric_limits<double>::infinity());
  }
  EXPECT_TRUE(bed.walls.near(2, Wall::Floor));
}

TEST(WallContacts, ACheckpointsDenseRecordReadsBackExactly) {
  Bed bed;
  bed.plan();
  bed.walls.historyEntry(2, Wall::XMin).shearForce = Vec3(0.0, 4.0, 5.0);
  physics::WallContactForce& f = bed.walls.outputEntry(2, Wall::XMin);
  f.contact = true;
  f.force = Vec3(7.0, 0.0, 0.0);
  f.overlap = 0.25;
  f.gap = 0.65;

  std::vector<PerWall<physics::WallContactHistory>> histories(3);
  std::vector<PerWall<physics::WallContactForce>> outputs(3);
  for (std::size_t i = 0; i < 3; ++i)
    for (const Wall w : kWalls) {
      histories[i][w] = bed.walls.history(i, w);
      outputs[i][w] = bed.walls.at(i, w);
    }
  WallContacts restored;
  restored.restore(histories, outputs);
  for (std::size_t i = 0; i < 3; ++i)
    for (const Wall w : kWalls) {
      const physics::WallContactForce a = bed.walls.at(i, w), b = restored.at(i, w);
      EXPECT_EQ(a.contact, b.contact);
      EXPECT_EQ(a.force, b.force);
      EXPECT_EQ(a.gap, b.gap);
      EXPECT_EQ(a.overlap, b.overlap);
      EXPECT_EQ(bed.walls.gap(i, w), restored.gap(i, w));
      EXPECT_EQ(bed.walls.history(i, w).shearForce, restored.history(i, w).shearForce);
    }
  // The next plan keeps the histories of the walls within reach and drops the rest.
  restored.plan(bed.box, bed.centroids, bed.templateIds, bed.library, kReach);
  EXPECT_FALSE(restored.near(1, Wall::Floor));
  EXPECT_EQ(restored.history(2, Wall::XMin).shearForce, Vec3(0.0, 4.0, 5.0));
}

}  // namespace
}  // namespace claydem::engine
