// The broad phase around Bullet's btDbvt (the tree btDbvtBroadphase uses). Leaves carry
// the body index; a self-collision of the tree visits every intersecting leaf pair once.
#include "geometry/aabb_tree.hpp"

#include <BulletCollision/BroadphaseCollision/btDbvt.h>

#include <algorithm>
#include <limits>
#include <stdexcept>

namespace claydem::geometry {

Aabb boundingBox(const std::vector<Vec3>& bodyVertices, const Pose& pose, double margin) {
  const Mat3 rotation = pose.orientation.toRotationMatrix();
  Vec3 lower = Vec3::Constant(std::numeric_limits<double>::infinity());
  Vec3 upper = -lower;
  for (const Vec3& v : bodyVertices) {
    const Vec3 w = rotation * v;
    lower = lower.cwiseMin(w);
    upper = upper.cwiseMax(w);
  }
  const Vec3 grow = Vec3::Constant(margin);
  return Aabb{pose.position + lower - grow, pose.position + upper + grow};
}

namespace {

btDbvtVolume toVolume(const Aabb& box) {
  return btDbvtVolume::FromMM(btVector3(box.lower.x(), box.lower.y(), box.lower.z()),
                              btVector3(box.upper.x(), box.upper.y(), box.upper.z()));
}

struct PairCollector : btDbvt::ICollide {
  std::vector<std::pair<int, int>>* out = nullptr;
  void Process(const btDbvtNode* a, const btDbvtNode* b) override {
    const int i = a->dataAsInt;
    const int j = b->dataAsInt;
    out->emplace_back(std::min(i, j), std::max(i, j));
  }
};

struct LeafCollector : btDbvt::ICollide {
  std::vector<int>* out = nullptr;
  void Process(const btDbvtNode* leaf) override { out->push_back(leaf->dataAsInt); }
};

}  // namespace

struct AabbTree::Impl {
  btDbvt tree;
  std::vector<btDbvtNode*> leaves;
};

AabbTree::AabbTree() : impl_(std::make_unique<Impl>()) {}
AabbTree::~AabbTree() = default;

int AabbTree::size() const { return static_cast<int>(impl_->leaves.size()); }

void AabbTree::set(int body, const Aabb& box) {
  if (body < 0) throw std::invalid_argument("AabbTree::set: negative body index");
  btDbvtVolume volume = toVolume(box);
  while (static_cast<int>(impl_->leaves.size()) <= body) {
    const int id = static_cast<int>(impl_->leaves.size());
    btDbvtNode* leaf = impl_->tree.insert(volume, nullptr);
    leaf->dataAsInt = id;
    impl_->leaves.push_back(leaf);
  }
  impl_->tree.update(impl_->leaves[static_cast<std::size_t>(body)], volume);
}

std::vector<std::pair<int, int>> AabbTree::overlappingPairs() const {
  std::vector<std::pair<int, int>> pairs;
  if (impl_->tree.m_root == nullptr) return pairs;
  PairCollector collector;
  collector.out = &pairs;
  impl_->tree.collideTT(impl_->tree.m_root, impl_->tree.m_root, collector);
  std::sort(pairs.begin(), pairs.end());
  return pairs;
}

void AabbTree::overlapping(const Aabb& box, std::vector<int>& out) const {
  out.clear();
  if (impl_->tree.m_root == nullptr) return;
  LeafCollector collector;
  collector.out = &out;
  // collideTV keeps its traversal stack on its own frame: re-entrant for concurrent readers.
  impl_->tree.collideTV(impl_->tree.m_root, toVolume(box), collector);
  std::sort(out.begin(), out.end());
}

}  // namespace claydem::geometry
