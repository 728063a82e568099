// Files other tools read (SPEC 12): templates.json and states/NAME.csv, plus ParaView
// files of the platelets as polyhedra. Writers return the text; the caller writes it
// atomically (output/atomic_file.hpp). All lengths in these files are in metres.
//
// Lengths are converted nm -> m by shifting the decimal exponent of the value's 17
// significant digits by log10(units::kMetre) = 9, not by a floating-point division: the
// text is then exactly the nm value times 1e-9, and parsing shifts the exponent back before
// the (correctly rounded) decimal -> double conversion, so a state read back gives the same
// doubles bit for bit. Rejected alternative: x / 1e9 on writing and x * 1e9 on reading,
// which cannot round-trip (multiplication by 1e9 does not reach every double).
#pragma once

#include <string>
#include <vector>

#include "engine/assembly/configuration.hpp"
#include "geometry/prism.hpp"
#include "geometry/result.hpp"

namespace claydem::engine {

// {"templates": [{"id": 0, "polygon_m": [[x, y], ...], "thickness_m": t}, ...]}; each
// polygon in its body frame (centroid at the origin, normal along body z).
std::string templatesJson(const std::vector<geometry::Prism>& templates);

// "# box_m: xmin ymin zmin xmax ymax zmax" then the header
// "id,template,x_m,y_m,z_m,qw,qx,qy,qz" and one row per platelet (17 significant digits,
// so that a state read back gives the same doubles). Quaternions are written as stored.
std::string stateCsv(const Configuration& config);
// Parses stateCsv's format (the inverse, bit for bit). Accepts CRLF line ends, blank lines
// and spaces around fields; requires the box line first, then the header exactly, then rows
// with ids 0, 1, 2, ... in order, a template id >= 0, finite numbers, a box with
// upper > lower and quaternions of norm 1 to within 1e-6 (kept as read, not normalised).
// Errors read "state CSV line N: message" with N 1-based.
Result<Configuration> parseStateCsv(const std::string& text);
// The content of a file a run wrote (a state, templates.json): a regular file of at most 1 GiB,
// so that a device (/dev/zero) or a folder is refused instead of read; errors start "PATH: ".
Result<std::string> readRunFile(const std::string& path);
// Reads and parses a state file; errors read "PATH: not a readable file" (readRunFile) or
// "PATH: state CSV line N: message".
Result<Configuration> readStateFile(const std::string& path);

// The platelets as polyhedra in VTK's XML PolyData format (.vtp, ASCII): every face of every
// prism as a polygon, cell data "platelet" (id), "template", "inclination_deg" and "image"
// (1 for the periodic image of a platelet that crosses a side of a periodic cell, drawn after
// it, shifted by a period into the cell; 0 otherwise); lengths in metres. ParaView opens it
// directly. Platelet k with n edges owns 2n points (its vertices() in that order) and n + 2 cells:
// the bottom facet, the top facet, then the lateral faces i -> i + 1; every face's vertices run
// counter-clockwise seen from outside (right-hand rule gives the outward normal). Throws
// std::out_of_range for an unknown template id.
std::string paraviewPolyData(const std::vector<geometry::Prism>& templates,
                             const Configuration& config);
// A ParaView collection (.pvd) listing (time value, file) pairs, so a run's states play as
// an animation. File names are XML-escaped.
struct PvdEntry {
  double time = 0;   // the step number or any increasing label
  std::string file;  // relative to the .pvd file
};
std::string paraviewCollection(const std::vector<PvdEntry>& entries);

}  // namespace claydem::engine
