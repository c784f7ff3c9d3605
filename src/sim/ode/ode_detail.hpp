#pragma once
// What OdeEngine's builders (ode_build.cpp: terrain, robot, initial pose) and
// its state and stepping (ode_engine.cpp) share: rotation helpers, geom
// categories and the world's constants. Internal to src/sim/ode.
#include <array>
#include <cmath>

#include <ode/ode.h>

#include "sim/robot.hpp"

namespace quadevo::ode_detail {

// ---- small rotation helpers (row-major 3x3) -------------------------------

using Mat3 = std::array<double, 9>;

constexpr Mat3 kIdentity{1, 0, 0, 0, 1, 0, 0, 0, 1};

inline Mat3 mul(const Mat3& a, const Mat3& b) {
  Mat3 c{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      double s = 0.0;
      for (int k = 0; k < 3; ++k) s += a[static_cast<std::size_t>(3 * i + k)] * b[static_cast<std::size_t>(3 * k + j)];
      c[static_cast<std::size_t>(3 * i + j)] = s;
    }
  return c;
}

inline Vec3 mul(const Mat3& a, const Vec3& v) {
  return {a[0] * v[0] + a[1] * v[1] + a[2] * v[2], a[3] * v[0] + a[4] * v[1] + a[5] * v[2],
          a[6] * v[0] + a[7] * v[1] + a[8] * v[2]};
}

inline Vec3 add(const Vec3& a, const Vec3& b) { return {a[0] + b[0], a[1] + b[1], a[2] + b[2]}; }

// Rotation by `angle` (rad) about the unit `axis` (right hand).
inline Mat3 axis_angle(const Vec3& axis, double angle) {
  const double c = std::cos(angle), s = std::sin(angle), t = 1.0 - c;
  const double x = axis[0], y = axis[1], z = axis[2];
  return {t * x * x + c,     t * x * y - s * z, t * x * z + s * y,
          t * x * y + s * z, t * y * y + c,     t * y * z - s * x,
          t * x * z - s * y, t * y * z + s * x, t * z * z + c};
}

inline void to_ode(const Mat3& m, dMatrix3 out) {
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) out[4 * i + j] = m[static_cast<std::size_t>(3 * i + j)];
    out[4 * i + 3] = 0.0;
  }
}

// Geom categories: robot geoms only ever collide with terrain geoms.
constexpr unsigned long kRobotCategory = 1;
constexpr unsigned long kTerrainCategory = 2;

// World constants (docs/robot.md#physics).
constexpr double kGravity = 9.81;             // m/s^2
constexpr double kWorldErp = 0.2;             // joint error reduction per step
constexpr double kWorldCfm = 1e-6;            // joint softness
constexpr double kContactSurfaceLayer = 0.0005;  // m of allowed penetration (no jitter at rest)
constexpr double kSpawnClearance = 0.002;     // m between the soles and the ground at reset
// The rough heightfield's area and heights: rough_height_grid() (sim/terrain.hpp).
constexpr double kRoughPlaneDrop = 0.001;     // m the base plane sits below a rough heightfield

// ODE measures a joint's angle as the rotation of body 1 relative to body 2
// about the axis, i.e. negative for a positive rotation of the child (probed
// on ODE 0.16.2). Joints are attached (parent, child), so ODE gets the
// negated axis and its angle equals the leg-local angle.
inline Vec3 ode_axis(int leg, int joint) {
  const Vec3 a = positive_joint_axis(leg, joint);
  return {-a[0], -a[1], -a[2]};
}

inline Mat3 slope_frame(double slope_deg) {
  // Nose-up rotation: +x tilts towards +z, a rotation about -y.
  return axis_angle({0.0, -1.0, 0.0}, slope_deg * M_PI / 180.0);
}

}  // namespace quadevo::ode_detail
