#pragma once
// Shared by the engine tests (ODE and MuJoCo): a leg-moving target sequence
// and the state fingerprint that determinism tests compare bit for bit.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "sim/engine.hpp"

namespace quadevo::test {

// Trot-like swings of hip_x and knee around the stance.
inline JointAngles wiggle(const Robot& r, int step, double dt) {
  JointAngles t = stance_angles(r);
  const double phase = 2.0 * M_PI * 1.5 * step * dt;
  for (int leg = 0; leg < kLegs; ++leg) {
    const double sign = (leg == 0 || leg == 3) ? 1.0 : -1.0;
    auto& a = t[static_cast<std::size_t>(leg)];
    a[kHipX] += 0.3 * sign * std::sin(phase);
    a[kKnee] += 0.4 * std::max(0.0, sign * std::cos(phase));
    a[kAnkle] = a[kKnee] - a[kHipX];
  }
  return t;
}

// Every body pose after `steps` of the wiggle, plus the sensors and joint angles.
inline std::vector<double> run_wiggle(Engine& e, const Robot& r, int steps, std::uint64_t seed = 7) {
  e.reset(seed);
  for (int i = 0; i < steps; ++i) e.step(wiggle(r, i, e.settings().step_seconds));
  std::vector<double> out;
  std::vector<BodyPose> poses;
  e.read_body_poses(poses);
  for (const BodyPose& p : poses) {
    out.insert(out.end(), p.position.begin(), p.position.end());
    out.insert(out.end(), p.quaternion.begin(), p.quaternion.end());
  }
  SensorReadings s;
  e.read_sensors(s);
  out.insert(out.end(), {s.pitch, s.roll, s.yaw, s.angular_velocity[0], s.angular_velocity[1], s.angular_velocity[2],
                         s.linear_velocity[0], s.linear_velocity[1], s.linear_velocity[2], s.height_above_ground});
  for (bool c : s.contact) out.push_back(c);
  JointAngles a;
  e.read_joint_angles(a);
  for (const auto& leg : a) out.insert(out.end(), leg.begin(), leg.end());
  return out;
}

// Step with fixed targets for `seconds`.
inline void hold(Engine& e, const JointAngles& targets, double seconds) {
  const int n = static_cast<int>(std::lround(seconds / e.settings().step_seconds));
  for (int i = 0; i < n; ++i) e.step(targets);
}

}  // namespace quadevo::test
