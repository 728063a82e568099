// The paper's nine platelet templates (paper 2.4, Figure 10; SPEC 2): eight points equally
// spaced on a circle give an octagon of aspect ratio ~1.0; stretched along x, or along y,
// to aspect ratios 1.1, 1.2, 1.3, 1.4; each scaled to a given area and extruded.
#pragma once

#include <vector>

#include "geometry/prism.hpp"

namespace claydem::geometry {

struct TemplateSpec {
  double area = 0.64e6;     // planar area of every template [nm^2] (0.64 um^2)
  double thickness = 40.0;  // [nm] (0.04 um)
};

// Templates in a fixed order: id 0 the regular octagon, ids 1-4 stretched along x to
// aspect ratios 1.1-1.4, ids 5-8 stretched along y to 1.1-1.4.
std::vector<Prism> paperTemplates(const TemplateSpec& spec = {});

// Aspect ratio of the template with the given id (1.0 for id 0).
double paperTemplateAspectRatio(int id);

// The base octagon: the 8 points at angles 2 pi k / 8 on the unit circle, first on +x (its x-
// and y-extents are both exactly 2).
ConvexPolygon unitOctagon();

}  // namespace claydem::geometry
