// The Engine interface's contract, one suite run on every engine: ODE with
// each solver and MuJoCo: standing on flat ground and slopes, bit-identical
// resets and threads, divergence and recovery. What is particular to one engine stays in
// test_engine.cpp (ODE) and test_mujoco.cpp.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <ostream>
#include <string>
#include <thread>
#include <vector>

#include "sim/engine.hpp"
#include "sim/engine_test_util.hpp"
#include "sim/mujoco/mujoco_engine.hpp"
#include "sim/ode/ode_engine.hpp"

using namespace quadevo;
using quadevo::test::hold;
using quadevo::test::run_wiggle;

namespace {

constexpr double kDeg = M_PI / 180.0;

struct EngineCase {
  std::string name;
  EngineSettings settings;
  double stand_seconds = 10.0;  // how long the stance is held on flat ground
  double tilt_tolerance_deg = 0.5;  // |pitch|, |roll| after it
  // Checked where set (MuJoCo): the torso at rest after standing (m/s), and
  // no sliding on a slope within 3 s (m). ODE's stiff contacts jitter at a few
  // mm/s and QuickStep creeps ~1 cm down slope:14 in 3 s, so these are not its contract.
  std::optional<double> rest_speed, slide;
};
void PrintTo(const EngineCase& c, std::ostream* os) { *os << c.name; }

EngineCase ode_case(PhysicsSolver solver) {
  EngineCase c;
  c.name = std::string("ode_") + to_string(solver);
  c.settings.solver = solver;
  return c;
}

EngineCase mujoco_case(MujocoServo servo = MujocoServo::kRotor) {
  EngineCase c;
  c.name = servo == MujocoServo::kRotor ? "mujoco" : "mujoco_joint_servo";
  c.settings.engine = PhysicsEngine::kMuJoCo;
  c.settings.mujoco_servo = servo;
  c.settings.step_seconds = 0.01;
  c.stand_seconds = 5.0;
  c.tilt_tolerance_deg = 1.0;  // MuJoCo's soft contacts settle a little less level
  c.rest_speed = 1e-3;
  c.slide = 0.01;  // its soft friction creeps a little: ~2 mm down slope:14 in 3 s
  return c;
}

class EveryEngine : public ::testing::TestWithParam<EngineCase> {
 protected:
  std::unique_ptr<Engine> make(const std::string& terrain) const {
    return make_engine(robot_, parse_terrain(terrain, "t"), GetParam().settings);
  }
  const Robot robot_ = default_robot();
};

// The white-box hook of each engine: an exploding torso.
void explode(Engine& e) {
  if (auto* ode = dynamic_cast<OdeEngine*>(&e)) {
    ode->set_torso_velocity_for_test(1.0e4, 0.0, 0.0);
  } else {
    dynamic_cast<MujocoEngine&>(e).set_torso_velocity_for_test(1.0e4, 0.0, 0.0);
  }
}

}  // namespace

TEST_P(EveryEngine, StanceHoldsOnFlatGround) {
  auto e = make("flat");
  SensorReadings s;
  e->read_sensors(s);
  const double h0 = s.height_above_ground;
  EXPECT_NEAR(h0, e->stance_height(), 1e-12);
  EXPECT_NEAR(h0 + robot_.torso_size[2] / 2, 0.55, 0.02);  // Section IV-B: 55 cm tall
  for (bool c : s.contact) EXPECT_FALSE(c) << "at reset the soles hover 2 mm above the ground";
  const JointAngles stance = stance_angles(robot_);
  double lowest = h0, highest = h0;
  const int steps = static_cast<int>(std::lround(GetParam().stand_seconds / e->settings().step_seconds));
  for (int i = 0; i < steps; ++i) {
    e->step(stance);
    e->read_sensors(s);
    lowest = std::min(lowest, s.height_above_ground);
    highest = std::max(highest, s.height_above_ground);
    ASSERT_FALSE(e->diverged()) << "step " << i;
  }
  EXPECT_GT(lowest, h0 - 0.02);
  EXPECT_LT(highest, h0 + 0.005);
  EXPECT_LT(std::fabs(s.pitch), GetParam().tilt_tolerance_deg * kDeg);
  EXPECT_LT(std::fabs(s.roll), GetParam().tilt_tolerance_deg * kDeg);
  EXPECT_LT(std::hypot(s.position[0], s.position[1]), 0.01);  // no creeping away
  if (GetParam().rest_speed) EXPECT_LT(std::hypot(s.linear_velocity[0], s.linear_velocity[2]), *GetParam().rest_speed);
  for (bool c : s.contact) EXPECT_TRUE(c);
  JointAngles a;
  e->read_joint_angles(a);
  for (int leg = 0; leg < kLegs; ++leg)
    for (int j = 0; j < kJointsPerLeg; ++j) EXPECT_NEAR(a[leg][j], stance[leg][j], 0.02) << leg << " " << j;
}

TEST_P(EveryEngine, StandsOnSlopesNoseUpUphill) {
  for (double deg : {5.0, 14.0, -14.0}) {
    auto e = make("slope:" + std::to_string(deg));
    SensorReadings s0, s;
    e->read_sensors(s0);
    hold(*e, stance_angles(robot_), 3.0);
    e->read_sensors(s);
    ASSERT_FALSE(e->diverged()) << deg;
    // Pitch positive = nose up; the ground rises along +x for a positive slope.
    EXPECT_NEAR(s.pitch, deg * kDeg, 1.5 * kDeg) << deg;
    EXPECT_LT(std::fabs(s.roll), 0.5 * kDeg) << deg;
    EXPECT_GT(s.height_above_ground, 0.9 * e->stance_height()) << deg;
    if (GetParam().slide)
      EXPECT_LT(std::hypot(s.position[0] - s0.position[0], s.position[1] - s0.position[1]), *GetParam().slide) << deg << ": slid";
    for (bool c : s.contact) EXPECT_TRUE(c) << deg;
  }
}

TEST_P(EveryEngine, RoughSlopeStanceStaysUp) {
  auto e = make("rough+slope:14+friction=0.5");
  hold(*e, stance_angles(robot_), 2.0);
  SensorReadings s;
  e->read_sensors(s);
  EXPECT_FALSE(e->diverged());
  EXPECT_NEAR(s.pitch, 14 * kDeg, 2 * kDeg);
  EXPECT_GT(s.height_above_ground, 0.9 * e->stance_height());
}

TEST_P(EveryEngine, ResetReplaysBitIdentically) {
  for (const char* terrain : {"flat", "rough+slope:5"}) {
    auto e = make(terrain);
    const auto first = run_wiggle(*e, robot_, 600);
    const auto shorter = run_wiggle(*e, robot_, 300, 99);
    const auto again = run_wiggle(*e, robot_, 600);
    EXPECT_EQ(first, again) << terrain;
    auto fresh = make(terrain);
    EXPECT_EQ(first, run_wiggle(*fresh, robot_, 600)) << terrain;
    EXPECT_NE(first, shorter) << terrain << ": the wiggle moves the robot (the fingerprint is not trivial)";
    EXPECT_FALSE(e->diverged()) << terrain;
  }
}

TEST_P(EveryEngine, ThreadsAreBitIdenticalToSerial) {
  auto serial_engine = make("rough");
  const auto serial = run_wiggle(*serial_engine, robot_, 800);
  std::vector<std::vector<double>> results(2);
  std::vector<std::thread> threads;
  for (int i = 0; i < 2; ++i) {
    threads.emplace_back([&, i] {
      auto e = make("rough");
      results[static_cast<std::size_t>(i)] = run_wiggle(*e, robot_, 800);
      results[static_cast<std::size_t>(i)] = run_wiggle(*e, robot_, 800);  // and after a reset
    });
  }
  for (auto& th : threads) th.join();
  EXPECT_EQ(results[0], serial);
  EXPECT_EQ(results[1], serial);
}

TEST_P(EveryEngine, DivergenceIsCaughtAndResetRecovers) {
  auto e = make("flat");
  const auto clean = run_wiggle(*e, robot_, 300);
  JointAngles bad = stance_angles(robot_);
  bad[kHindRight][kKnee] = std::nan("");
  e->reset(1);
  e->step(stance_angles(robot_));
  e->step(bad);
  EXPECT_TRUE(e->diverged());
  e->step(stance_angles(robot_));  // stepping a diverged engine is a harmless no-op
  EXPECT_TRUE(e->diverged());
  EXPECT_EQ(run_wiggle(*e, robot_, 300), clean);  // reset rebuilt the world
  EXPECT_FALSE(e->diverged());

  bad[kHindRight][kKnee] = std::numeric_limits<double>::infinity();
  e->reset(1);
  e->step(bad);
  EXPECT_TRUE(e->diverged());
  EXPECT_EQ(run_wiggle(*e, robot_, 300), clean);

  e->reset(1);
  explode(*e);
  e->step(stance_angles(robot_));
  EXPECT_TRUE(e->diverged());
  EXPECT_EQ(run_wiggle(*e, robot_, 300), clean);
  EXPECT_FALSE(e->diverged());
}

INSTANTIATE_TEST_SUITE_P(Engines, EveryEngine,
                         ::testing::Values(ode_case(PhysicsSolver::kQuickStep), ode_case(PhysicsSolver::kDantzig),
                                           mujoco_case(), mujoco_case(MujocoServo::kJoint)),
                         [](const ::testing::TestParamInfo<EngineCase>& info) { return info.param.name; });
