// `simulate --diagnose`'s measurements against what must hold: a robot that
// holds its stance on a 14° slope neither slips nor strains its servos, and
// pitches by the slope; with servos too weak to carry it, the knees spend
// the episode at the torque limit; a knee driven between far targets runs
// at the speed limit. In both engines.
#include <gtest/gtest.h>

#include <cmath>

#include "eval/diagnostics.hpp"
#include "eval/episode.hpp"
#include "sim/engine.hpp"
#include "sim/terrain.hpp"

namespace quadevo {
namespace {

// Holds the stance; with `swing`, drives every knee between two far targets every 0.5 s.
class StanceController final : public Controller {
 public:
  StanceController(const Robot& robot, double dt, bool swing) : robot_(robot), dt_(dt), swing_(swing) {}
  void reset() override { t_ = 0.0; }
  void step(const SensorInputs&, const JointAngles&, JointAngles& targets) override {
    targets = stance_angles(robot_);
    if (swing_) {
      const JointLimit& knee = robot_.limits[kKnee];
      const bool up = static_cast<int>(t_ / 0.5) % 2 == 0;
      for (auto& leg : targets) leg[kKnee] = up ? knee.hi - 0.1 : knee.lo + 0.1;
    }
    t_ += dt_;
  }

 private:
  Robot robot_;
  double dt_, t_ = 0.0;
  bool swing_;
};

class Diagnostics : public ::testing::TestWithParam<PhysicsEngine> {
 protected:
  GaitDiagnostics run(World world, bool swing) {
    world.episode.engine = GetParam();
    world.episode.seconds = 3.0;
    EpisodeRunner runner(world);
    StanceController controller(world.robot, world.episode.control_dt, swing);
    GaitDiagnostics d;
    DiagnosticsRecorder recorder(world, d);
    EpisodeObserver* observers[] = {&recorder};
    last_ = runner.run(controller, observers);
    return d;
  }
  EpisodeResult last_;
};

TEST_P(Diagnostics, StandingOnASlopeNeitherSlipsNorStrains) {
  const GaitDiagnostics d = run(default_world(parse_terrain("slope:14", "test")), false);
  EXPECT_FALSE(last_.fell);
  EXPECT_EQ(d.samples, last_.samples);
  EXPECT_NEAR(d.pitch_mean, 14.0, 1.5) << "the body lies on the slope";
  EXPECT_NEAR(d.tilt_margin_min, default_world().episode.fall_tilt_deg - d.pitch_max, 1e-9);
  EXPECT_LT(d.foot_slip_mean, 0.01);
  EXPECT_GT(d.contact_share, 0.9);
  for (int j = 0; j < kJointsPerLeg; ++j) {
    SCOPED_TRACE(phys_joint_name(j));
    const JointDiagnostics& x = d.joints[static_cast<std::size_t>(j)];
    EXPECT_LT(x.at_max_torque, 0.05);
    EXPECT_EQ(x.at_max_speed, 0.0);
    EXPECT_LE(x.peak_torque, default_world().robot.servo.max_torque * 1.05);
  }
  EXPECT_GT(d.joints[kKnee].peak_torque, 0.1) << "the knees carry the body";
}

TEST_P(Diagnostics, ServosTooWeakToCarryTheBodyWorkAtTheirTorqueLimit) {
  World world = default_world();
  world.robot.servo.max_torque = 0.3;  // N*m: far below a standing knee's load
  const GaitDiagnostics d = run(world, false);
  EXPECT_GT(d.joints[kKnee].at_max_torque, 0.5);
  EXPECT_GE(d.joints[kKnee].peak_torque, 0.95 * 0.3);
}

TEST_P(Diagnostics, AKneeDrivenBetweenFarTargetsRunsAtTheSpeedLimit) {
  const GaitDiagnostics d = run(default_world(), true);
  EXPECT_GT(d.joints[kKnee].at_max_speed, 0.2);
  EXPECT_EQ(d.joints[kHipY].at_max_speed, 0.0);
  EXPECT_GT(d.joints[kKnee].max_angle - d.joints[kKnee].min_angle, 1.0) << "the knees swing";
}

// The two engines measure torque in different ways (ODE: the joint's
// constraint torque about its axis; MuJoCo: the servo tendon's force).
// Holding the same stance, the knees, which carry the body, must agree. The
// hip-x joints need not: with four feet down, statics leaves open how the
// legs share the load, and the engines settle it differently; both stay far
// below the servo's limit.
TEST(DiagnosticsEngines, StandingKneeTorquesAgree) {
  std::array<GaitDiagnostics, 2> d;
  int i = 0;
  for (PhysicsEngine e : {PhysicsEngine::kOde, PhysicsEngine::kMuJoCo}) {
    World world = default_world();
    world.episode.engine = e;
    world.episode.seconds = 2.0;
    EpisodeRunner runner(world);
    StanceController controller(world.robot, world.episode.control_dt, false);
    DiagnosticsRecorder recorder(world, d[static_cast<std::size_t>(i++)]);
    EpisodeObserver* observers[] = {&recorder};
    runner.run(controller, observers);
  }
  const double ode = d[0].joints[kKnee].mean_torque, mujoco = d[1].joints[kKnee].mean_torque;
  EXPECT_GT(mujoco, 0.1);
  EXPECT_NEAR(ode, mujoco, 0.35 * mujoco) << "ODE " << ode << " N*m, MuJoCo " << mujoco << " N*m";
  for (const auto& engine : d) EXPECT_LT(engine.joints[kHipX].mean_torque, 0.2 * default_world().robot.servo.max_torque);
}

INSTANTIATE_TEST_SUITE_P(Engines, Diagnostics, ::testing::Values(PhysicsEngine::kOde, PhysicsEngine::kMuJoCo),
                         [](const ::testing::TestParamInfo<PhysicsEngine>& info) {
                           return std::string(to_string(info.param));
                         });

}  // namespace
}  // namespace quadevo
