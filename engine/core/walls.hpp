// The six walls of the box (SPEC 9) and the wall stage of a step: every platelet's mechanical
// contact with every wall it can reach (physics/laws/wall_contact.hpp).
//
// The walls are named, not numbered: `Wall::Floor` and `Wall::Top` are the oedometer's
// bottom and loading plates, the four side walls bound x and y. A `PerWall<T>` holds one
// value per wall and is indexed by `Wall`.
#pragma once

#include <array>
#include <cstddef>
#include <vector>

#include "engine/assembly/configuration.hpp"
#include "physics/laws/wall_contact.hpp"

namespace claydem::engine {

class WallContacts;

enum class Wall : int { XMin = 0, XMax = 1, YMin = 2, YMax = 3, Floor = 4, Top = 5 };
inline constexpr int kWallCount = 6;
inline constexpr std::array<Wall, kWallCount> kWalls = {Wall::XMin, Wall::XMax,  Wall::YMin,
                                                        Wall::YMax, Wall::Floor, Wall::Top};

constexpr int wallIndex(Wall w) { return static_cast<int>(w); }
constexpr int wallAxis(Wall w) { return wallIndex(w) / 2; }  // 0: x, 1: y, 2: z
const char* toString(Wall w);

template <class T>
struct PerWall {
  std::array<T, kWallCount> values{};
  T& operator[](Wall w) { return values[static_cast<std::size_t>(wallIndex(w))]; }
  const T& operator[](Wall w) const { return values[static_cast<std::size_t>(wallIndex(w))]; }
};

// The wall's plane with its unit normal pointing into the box.
physics::WallPlane wallPlane(const Box& box, Wall w);

// False for the four side walls of a periodic box (box.lateral: periodic), which do not exist.
inline bool wallExists(const Box& box, Wall w) { return !box.periodic || wallAxis(w) == 2; }

// One body's contacts with the walls this step.
struct BodyWallLoads {
  Vec3 force = Vec3::Zero(), torque = Vec3::Zero();  // on the body, torque about its centroid
  double scale = 0;                                  // sum of the contact forces' magnitudes [pN]
  bool touching = false;
};

// Evaluates the contacts of body i with world vertices `world` and centroid `centroid` with
// the walls the step's plan put within its reach (`contacts`, wall_contacts.hpp; the others
// are open and keep the plan's lower bound on their gap). `lastStep` is the body's motion over
// the last step (the shear spring's increment).
BodyWallLoads evaluateBodyWalls(const Box& box, const std::vector<Vec3>& world,
                                const Vec3& centroid, const physics::WallContactParams& params,
                                const physics::BodyStep& lastStep, WallContacts& contacts,
                                std::size_t i);

}  // namespace claydem::engine
