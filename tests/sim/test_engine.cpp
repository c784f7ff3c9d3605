#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "sim/engine.hpp"
#include "sim/engine_test_util.hpp"
#include "sim/ode/ode_engine.hpp"

using namespace quadevo;
using quadevo::test::hold;
using quadevo::test::run_wiggle;
using quadevo::test::wiggle;

namespace {

constexpr double kDeg = M_PI / 180.0;

EngineSettings settings_for(PhysicsSolver solver) {
  EngineSettings s;
  s.solver = solver;
  return s;
}

}  // namespace

TEST(Engine, GroundHeightFollowsTheTerrain) {
  const Robot r = default_robot();
  auto slope = make_ode_engine(r, parse_terrain("slope:14", "t"), EngineSettings{});
  EXPECT_NEAR(slope->ground_height(1.0, 0.3), std::tan(14 * kDeg), 1e-9);
  EXPECT_NEAR(slope->ground_height(-2.0, 0.0), -2.0 * std::tan(14 * kDeg), 1e-9);

  auto rough = make_ode_engine(r, parse_terrain("rough:height=0.05,spacing=0.1,seed=3", "t"), EngineSettings{});
  // Flat where the robot starts, bumpy further out, never above the height.
  EXPECT_NEAR(rough->ground_height(0.0, 0.0), 0.0, 1e-9);
  EXPECT_NEAR(rough->ground_height(0.2, -0.15), 0.0, 1e-9);
  double highest = 0.0, sum = 0.0;
  int n = 0;
  for (double x = 1.0; x < 5.0; x += 0.037) {
    for (double y = -1.0; y < 1.0; y += 0.053) {
      const double h = rough->ground_height(x, y);
      highest = std::max(highest, h);
      sum += h;
      ++n;
      ASSERT_GE(h, -1e-9);
      ASSERT_LE(h, 0.05 + 1e-9);
    }
  }
  EXPECT_GT(highest, 0.04);
  EXPECT_NEAR(sum / n, 0.025, 0.005);  // uniform bumps in [0, 0.05]
  auto other = make_ode_engine(r, parse_terrain("rough:height=0.05,spacing=0.1,seed=4", "t"), EngineSettings{});
  EXPECT_NE(rough->ground_height(2.0, 0.5), other->ground_height(2.0, 0.5));
}

TEST(Engine, JointConventionMatchesJointMap) {
  // Build with a stance that abducts: left feet go to +y, right feet to -y,
  // and hip_x > 0 puts the knee in front of the hip.
  Robot r = default_robot();
  r.stance = {0.2, 0.3, 0.6, 0.3};
  OdeEngine e(r, TerrainSpec{}, EngineSettings{});
  JointAngles a;
  e.read_joint_angles(a);
  for (int leg = 0; leg < kLegs; ++leg)
    for (int j = 0; j < kJointsPerLeg; ++j) EXPECT_NEAR(a[leg][j], r.stance[j], 1e-9) << leg << " " << j;
  for (int leg = 0; leg < kLegs; ++leg) {
    const double hip_y = (is_right(leg) ? -1 : 1) * r.hip_offset[1];
    const double hip_x = (is_hind(leg) ? -1 : 1) * r.hip_offset[0];
    const auto sole = e.foot_sole_position(leg);
    if (is_right(leg)) {
      EXPECT_LT(sole[1], hip_y - 0.05) << leg;
    } else {
      EXPECT_GT(sole[1], hip_y + 0.05) << leg;
    }
    // Bodies: torso, then thigh, shank, foot per leg. Knee joint = thigh's far end.
    const auto thigh = e.body_position(1 + 3 * leg);
    EXPECT_GT(thigh[0], hip_x + 0.02) << leg;  // thigh swung forward
    EXPECT_NEAR(sole[0], hip_x + r.foot_offset[0], 1e-9) << leg;  // foot under the hip
  }
  // Level sole at the stance: all four sole centres at the same height.
  for (int leg = 1; leg < kLegs; ++leg) EXPECT_NEAR(e.foot_sole_position(leg)[2], e.foot_sole_position(0)[2], 1e-9);
}

// Lift the front-left foot: more hip_x (forward) and more knee flexion, sole level.
JointAngles lift_front_left(const Robot& r) {
  JointAngles t = stance_angles(r);
  t[kFrontLeft][kHipX] = 0.9;
  t[kFrontLeft][kKnee] = 1.2;
  t[kFrontLeft][kAnkle] = t[kFrontLeft][kKnee] - t[kFrontLeft][kHipX];
  return t;
}

TEST(Engine, ServosTrackTargetsAndSwingTheFootForward) {
  const Robot r = default_robot();
  OdeEngine e(r, TerrainSpec{}, EngineSettings{});
  SensorReadings s;
  e.read_sensors(s);
  for (bool c : s.contact) EXPECT_FALSE(c) << "at reset the soles hover 2 mm above the ground";
  hold(e, stance_angles(r), 0.5);
  e.read_sensors(s);
  for (bool c : s.contact) EXPECT_TRUE(c) << "stance feet touch";
  const auto before = e.foot_sole_position(kFrontLeft);
  hold(e, lift_front_left(r), 0.3);
  JointAngles a;
  e.read_joint_angles(a);
  EXPECT_NEAR(a[kFrontLeft][kHipX], 0.9, 0.03);
  EXPECT_NEAR(a[kFrontLeft][kKnee], 1.2, 0.03);
  const auto after = e.foot_sole_position(kFrontLeft);
  // Leg-local kinematics: foot 0.23*(sin 0.9 + sin(0.9-1.2)) = 11 cm forward
  // of the hip and 0.23*(2cos 0.3 - cos 0.9 - cos 0.3) = 7.7 cm higher.
  EXPECT_NEAR(after[0] - before[0], 0.112, 0.02);  // hip_x > 0 swings the foot towards +x
  EXPECT_GT(after[2] - before[2], 0.05);           // lifted
  e.read_sensors(s);
  EXPECT_FALSE(s.contact[kFrontLeft]) << "a foot in the air reports no contact";
  EXPECT_TRUE(s.contact[kFrontRight]);  // the diagonal it rests on
  EXPECT_TRUE(s.contact[kHindLeft]);
}

TEST(Engine, ServoSpeedAndLimitsHold) {
  const Robot r = default_robot();
  // The servo model itself, seen through the exact solver: QuickStep's 20
  // iterations add per-step rate noise of about 2 rad/s rms on this motion
  // (docs/robot.md#physics), which the tracking tests above tolerate.
  OdeEngine e(r, TerrainSpec{}, settings_for(PhysicsSolver::kDantzig));
  hold(e, stance_angles(r), 0.5);
  JointAngles t = lift_front_left(r);
  hold(e, t, 0.3);
  JointAngles a0, a;
  e.read_joint_angles(a0);
  t[kFrontLeft][kHipY] = 0.6;  // a big step of the foot in the air
  // The joint accelerates under max_torque up to, and never beyond, max_speed.
  double fastest = 0.0;
  for (int i = 0; i < 40; ++i) {
    e.step(t);
    e.read_joint_angles(a);
    fastest = std::max(fastest, (a[kFrontLeft][kHipY] - a0[kFrontLeft][kHipY]) / e.settings().step_seconds);
    a0 = a;
  }
  EXPECT_LT(fastest, r.servo.max_speed * 1.01);
  EXPECT_GT(fastest, r.servo.max_speed * 0.8);
  EXPECT_NEAR(a[kFrontLeft][kHipY], 0.6, 0.02);
  // Targets beyond the limits are clamped; the joint stops at the limit.
  t[kFrontLeft][kKnee] = 10.0;
  hold(e, t, 0.5);
  e.read_joint_angles(a);
  EXPECT_NEAR(a[kFrontLeft][kKnee], r.limits[kKnee].hi, 0.05);
}

TEST(Engine, SolverNames) {
  EXPECT_EQ(parse_solver("quickstep", "s"), PhysicsSolver::kQuickStep);
  EXPECT_EQ(parse_solver("dantzig", "s"), PhysicsSolver::kDantzig);
  EXPECT_THROW(parse_solver("pgs", "s"), std::exception);
}
