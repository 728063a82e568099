// The broad phase (geometry/aabb_tree.*): exactly the pairs whose boxes intersect, as
// (i < j) in sorted order, after inserts and updates, checked against brute force.
#include "geometry/aabb_tree.hpp"

#include <gtest/gtest.h>

#include <random>

#include "geometry/templates.hpp"

namespace claydem::geometry {
namespace {

bool intersects(const Aabb& a, const Aabb& b) {
  return (a.lower.array() <= b.upper.array()).all() && (b.lower.array() <= a.upper.array()).all();
}

std::vector<std::pair<int, int>> bruteForce(const std::vector<Aabb>& boxes) {
  std::vector<std::pair<int, int>> out;
  for (int i = 0; i < static_cast<int>(boxes.size()); ++i) {
    for (int j = i + 1; j < static_cast<int>(boxes.size()); ++j) {
      if (intersects(boxes[static_cast<std::size_t>(i)], boxes[static_cast<std::size_t>(j)]))
        out.emplace_back(i, j);
    }
  }
  return out;
}

TEST(AabbTree, PairsEqualBruteForceAfterInsertsAndMoves) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(0.0, 3000.0), s(20.0, 400.0);
  std::vector<Aabb> boxes(300);
  AabbTree tree;
  for (int round = 0; round < 3; ++round) {
    for (std::size_t i = 0; i < boxes.size(); ++i) {
      const Vec3 c(u(rng), u(rng), u(rng));
      const Vec3 h(s(rng), s(rng), s(rng));
      boxes[i] = Aabb{c - h, c + h};
      tree.set(static_cast<int>(i), boxes[i]);
    }
    const auto pairs = tree.overlappingPairs();
    EXPECT_EQ(pairs, bruteForce(boxes)) << "round " << round;
    EXPECT_GT(pairs.size(), 100u);
  }
  EXPECT_EQ(tree.size(), 300);
}

TEST(AabbTree, QueryEqualsBruteForceAndMatchesThePairs) {
  std::mt19937_64 rng(12);
  std::uniform_real_distribution<double> u(0.0, 3000.0), s(20.0, 400.0);
  std::vector<Aabb> boxes(250);
  AabbTree tree;
  for (std::size_t i = 0; i < boxes.size(); ++i) {
    const Vec3 c(u(rng), u(rng), u(rng));
    const Vec3 h(s(rng), s(rng), s(rng));
    boxes[i] = Aabb{c - h, c + h};
    tree.set(static_cast<int>(i), boxes[i]);
  }
  // Move a third of them, then query each body's box: the leaves it hits, itself included.
  for (std::size_t i = 0; i < boxes.size(); i += 3) {
    const Vec3 shift(u(rng) - 1500.0, 0.0, 0.0);
    boxes[i] = Aabb{boxes[i].lower + shift, boxes[i].upper + shift};
    tree.set(static_cast<int>(i), boxes[i]);
  }
  std::vector<std::pair<int, int>> fromQueries;
  std::vector<int> hits;
  for (int i = 0; i < static_cast<int>(boxes.size()); ++i) {
    tree.overlapping(boxes[static_cast<std::size_t>(i)], hits);
    std::vector<int> expected;
    for (int j = 0; j < static_cast<int>(boxes.size()); ++j)
      if (intersects(boxes[static_cast<std::size_t>(i)], boxes[static_cast<std::size_t>(j)]))
        expected.push_back(j);
    ASSERT_EQ(hits, expected) << "body " << i;
    for (const int j : hits)
      if (j > i) fromQueries.emplace_back(i, j);
  }
  EXPECT_EQ(fromQueries, tree.overlappingPairs());
  EXPECT_GT(fromQueries.size(), 100u);
  // A box far from everything hits nothing.
  tree.overlapping(Aabb{Vec3::Constant(1e6), Vec3::Constant(1e6 + 1)}, hits);
  EXPECT_TRUE(hits.empty());
}

TEST(AabbTree, BoundingBoxOfARotatedPrismHoldsEveryVertexWithTheMargin) {
  const Prism prism = paperTemplates()[7];
  Pose pose;
  pose.position = Vec3(5.0, -3.0, 100.0);
  pose.orientation = Quat(Eigen::AngleAxisd(1.1, Vec3(1, 2, 3).normalized()));
  const Aabb box = boundingBox(prism.vertices(), pose, 7.5);
  bool touchesLower = false;
  for (const Vec3& v : prism.vertices()) {
    const Vec3 w = pose.toWorld(v);
    EXPECT_TRUE((w.array() >= box.lower.array() + 7.5 - 1e-9).all());
    EXPECT_TRUE((w.array() <= box.upper.array() - 7.5 + 1e-9).all());
    touchesLower = touchesLower || std::abs(w.x() - (box.lower.x() + 7.5)) < 1e-9;
  }
  EXPECT_TRUE(touchesLower);  // tight: a vertex defines each face
}

}  // namespace
}  // namespace claydem::geometry
