// The Engine interface's contract, one suite run on every engine: ODE with
// each solver and MuJoCo. What is particular to one engine stays in
// test_engine.cpp (ODE) and test_mujoco.cpp.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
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
};

EngineCase ode_case(PhysicsSolver solver) {
  EngineCase c;
  c.name = std::string("ode_") + to_string(solver);
  c.settings.solver = solver;
  return c;
}

EngineCase mujoco_case() {
  EngineCase c;
  c.name = "mujoco";
  c.settings.engine = PhysicsEngine::kMuJoCo;
  c.settings.step_seconds = 0.01;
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
                                           mujoco_case()),
                         [](const ::testing::TestParamInfo<EngineCase>& info) { return info.param.name; });
