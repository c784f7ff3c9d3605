#pragma once
// What MujocoEngine's model writer (mujoco_model.cpp: the MJCF text of the
// robot and the terrain) and its state and stepping (mujoco_engine.cpp) share.
// Internal to src/sim/mujoco.
#include <array>
#include <cmath>
#include <vector>

#include "sim/robot.hpp"
#include "sim/terrain.hpp"

namespace quadevo::mujoco_detail {

constexpr double kSpawnClearance = 0.002;        // m between the soles and the ground at reset (as ODE)

// Nose-up rotation of a slope (+x tilts towards +z: a rotation about -y), as a quaternion (w, x, y, z).
inline std::array<double, 4> slope_quat(double slope_deg) {
  const double half = 0.5 * slope_deg * M_PI / 180.0;
  return {std::cos(half), 0.0, -std::sin(half), 0.0};
}

// Slope frame -> world.
inline Vec3 slope_rotate(double slope_deg, const Vec3& v) {
  const double t = slope_deg * M_PI / 180.0, c = std::cos(t), s = std::sin(t);
  return {c * v[0] - s * v[2], v[1], s * v[0] + c * v[2]};
}

// One heightfield of the terrain: a block of columns [col_lo, col_hi] of a
// HeightGrid, placed in the world (docs/robot.md#mujoco).
struct HeightfieldBlock {
  int col_lo = 0, col_hi = 0;
  double friction = 1.0;
  double lowest = 0.0, range = 1e-6;  // m, the block's lowest sample and height span
};

// The course's blocks: one per segment (MuJoCo has one friction per geom),
// from the column at or before the segment's start to the one at or after its
// end, so that neighbours share a column and the surface has no gap.
std::vector<HeightfieldBlock> course_blocks(const TerrainSpec& t, const HeightGrid& g);
// The block's lowest sample and height span.
void set_block_range(HeightfieldBlock& b, const HeightGrid& g);

}  // namespace quadevo::mujoco_detail
