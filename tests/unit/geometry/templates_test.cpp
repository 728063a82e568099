// The paper's nine platelet templates (paper 2.4, SPEC 2): count, area, thickness, aspect
// ratios, strict convexity, the octagon's construction and the equal-volume radius.
#include "geometry/templates.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <vector>

namespace claydem::geometry {
namespace {

struct Extent {
  double x = 0;
  double y = 0;
};

Extent extent(const ConvexPolygon& p) {
  double x0 = INFINITY, x1 = -INFINITY, y0 = INFINITY, y1 = -INFINITY;
  for (const Vec2& v : p.vertices()) {
    x0 = std::min(x0, v.x());
    x1 = std::max(x1, v.x());
    y0 = std::min(y0, v.y());
    y1 = std::max(y1, v.y());
  }
  return {x1 - x0, y1 - y0};
}

TEST(PaperTemplates, NineTemplatesOfTheRequestedSize) {
  const std::vector<Prism> t = paperTemplates();
  ASSERT_EQ(t.size(), 9u);
  for (int id = 0; id < 9; ++id) {
    const Prism& p = t[id];
    EXPECT_NEAR(p.polygon().area(), 0.64e6, 1e-12 * 0.64e6) << "id " << id;
    EXPECT_EQ(p.thickness(), 40.0) << "id " << id;
    EXPECT_EQ(p.edgeCount(), 8) << "id " << id;
    EXPECT_EQ(p.vertices().size(), 16u) << "id " << id;
    EXPECT_NEAR(p.massProperties().volume, 0.64e6 * 40, 1e-12 * 0.64e6 * 40);
    // Strictly convex, counter-clockwise: every turn is a left turn, and the polygon passes
    // the full validation again.
    const std::vector<Vec2>& v = p.polygon().vertices();
    for (int i = 0; i < 8; ++i) {
      const Vec2 in = v[i] - v[(i + 7) % 8];
      const Vec2 out = v[(i + 1) % 8] - v[i];
      EXPECT_GT(in.x() * out.y() - in.y() * out.x(), 1e-3 * in.norm() * out.norm());
    }
    EXPECT_TRUE(ConvexPolygon::create(v).ok()) << "id " << id;
    // Equal-volume sphere radius (3 V / 4 pi)^(1/3) = 182.8 nm (SPEC 2, the paper's R).
    EXPECT_NEAR(p.equalVolumeSphereRadius(), 182.8, 0.05) << "id " << id;
    EXPECT_NEAR(p.equalVolumeSphereRadius(), std::cbrt(3 * 0.64e6 * 40 / (4 * std::numbers::pi)),
                1e-9);
  }
}

TEST(PaperTemplates, AspectRatios) {
  const std::vector<Prism> t = paperTemplates();
  const double expected[9] = {1.0, 1.1, 1.2, 1.3, 1.4, 1.1, 1.2, 1.3, 1.4};
  for (int id = 0; id < 9; ++id) {
    EXPECT_EQ(paperTemplateAspectRatio(id), expected[id]);
    const Extent e = extent(t[id].polygon());
    if (id <= 4) {
      EXPECT_NEAR(e.x / e.y, expected[id], 1e-12) << "id " << id;
    } else {
      EXPECT_NEAR(e.y / e.x, expected[id], 1e-12) << "id " << id;
    }
  }
  EXPECT_THROW(paperTemplateAspectRatio(-1), std::out_of_range);
  EXPECT_THROW(paperTemplateAspectRatio(9), std::out_of_range);
}

TEST(PaperTemplates, OctagonFromEightPointsOnACircle) {
  // Regular octagon of circumradius R has area 2 sqrt(2) R^2; first vertex on +x.
  const Prism oct = paperTemplates()[0];
  const double R = std::sqrt(0.64e6 / (2 * std::numbers::sqrt2));
  const std::vector<Vec2>& v = oct.polygon().vertices();
  for (int k = 0; k < 8; ++k) {
    const double a = 2 * std::numbers::pi * k / 8;
    EXPECT_LT((v[k] - R * Vec2(std::cos(a), std::sin(a))).norm(), 1e-9) << "k " << k;
  }
  EXPECT_NEAR(oct.boundingRadius(), std::hypot(R, 20.0), 1e-9);
  // Octagon symmetry: isotropic in-plane second moments.
  const Mat3& I = oct.massProperties().inertia;
  EXPECT_NEAR(I(0, 0), I(1, 1), 1e-12 * I(0, 0));
  EXPECT_NEAR(I(0, 1), 0.0, 1e-12 * I(0, 0));
}

TEST(PaperTemplates, StretchedVerticesLieOnEllipses) {
  const std::vector<Prism> t = paperTemplates();
  for (int id = 1; id < 9; ++id) {
    const double s = paperTemplateAspectRatio(id);
    // Stretched unit circle, scaled to area: semi-axes (k s, k) or (k, k s) with the
    // octagon area 2 sqrt(2) k^2 s = 0.64e6.
    const double k = std::sqrt(0.64e6 / (2 * std::numbers::sqrt2 * s));
    const double ax = id <= 4 ? k * s : k;
    const double ay = id <= 4 ? k : k * s;
    const std::vector<Vec2>& v = t[id].polygon().vertices();
    EXPECT_LT((v[0] - Vec2(ax, 0)).norm(), 1e-9) << "id " << id;
    for (const Vec2& p : v) {
      EXPECT_NEAR(std::pow(p.x() / ax, 2) + std::pow(p.y() / ay, 2), 1.0, 1e-12) << "id " << id;
    }
  }
}

TEST(PaperTemplates, YStretchedAreXStretchedTurnedByNinetyDegrees) {
  // The octagon is invariant under a quarter turn, so template 4 + j is template j turned
  // by 90 deg: the in-plane moments swap.
  const std::vector<Prism> t = paperTemplates();
  for (int j = 1; j <= 4; ++j) {
    const Mat3& a = t[j].massProperties().inertia;
    const Mat3& b = t[j + 4].massProperties().inertia;
    EXPECT_NEAR(a(0, 0), b(1, 1), 1e-12 * a(2, 2));
    EXPECT_NEAR(a(1, 1), b(0, 0), 1e-12 * a(2, 2));
    EXPECT_NEAR(a(2, 2), b(2, 2), 1e-12 * a(2, 2));
    EXPECT_LT(a(0, 0), a(1, 1));  // elongated along x: more mass far from the y axis
  }
}

TEST(PaperTemplates, CustomSpecAndInvalidSpec) {
  const std::vector<Prism> t = paperTemplates({.area = 2.5e4, .thickness = 7.5});
  ASSERT_EQ(t.size(), 9u);
  for (const Prism& p : t) {
    EXPECT_NEAR(p.polygon().area(), 2.5e4, 1e-12 * 2.5e4);
    EXPECT_EQ(p.thickness(), 7.5);
  }
  EXPECT_THROW(paperTemplates({.area = -1.0, .thickness = 40}), std::invalid_argument);
  EXPECT_THROW(paperTemplates({.area = 0.64e6, .thickness = 0}), std::invalid_argument);
}

}  // namespace
}  // namespace claydem::geometry
