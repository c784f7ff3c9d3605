// The MuJoCo engine against the Engine interface's contract and against ODE.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "core/error.hpp"
#include "sim/engine.hpp"
#include "sim/engine_test_util.hpp"
#include "sim/mujoco/mujoco_engine.hpp"
#include "sim/ode/ode_engine.hpp"

using namespace quadevo;
using quadevo::test::hold;
using quadevo::test::run_wiggle;
using quadevo::test::wiggle;

namespace {

constexpr double kDeg = M_PI / 180.0;

EngineSettings mujoco_settings(double step = 0.01, MujocoServo servo = MujocoServo::kRotor) {
  EngineSettings s;
  s.engine = PhysicsEngine::kMuJoCo;
  s.step_seconds = step;
  s.mujoco_servo = servo;
  return s;
}

}  // namespace

TEST(Mujoco, SameBodiesAndStancePoseAsOde) {
  Robot r = default_robot();
  r.stance = {0.2, 0.3, 0.6, 0.3};  // abducted: hip_y's axis and sign show too
  for (const char* terrain : {"flat", "slope:14"}) {
    const TerrainSpec t = parse_terrain(terrain, "t");
    auto ode = make_ode_engine(r, t, EngineSettings{});
    auto mj = make_mujoco_engine(r, t, mujoco_settings());
    const std::vector<BodyShape> a = ode->describe_bodies(), b = mj->describe_bodies();
    ASSERT_EQ(a.size(), b.size());
    ASSERT_EQ(mj->body_count(), ode->body_count());
    for (std::size_t i = 0; i < a.size(); ++i) {
      EXPECT_EQ(a[i].name, b[i].name) << i;
      EXPECT_EQ(a[i].kind, b[i].kind) << a[i].name;
      for (int k = 0; k < 3; ++k) EXPECT_NEAR(a[i].size[k], b[i].size[k], 1e-12) << a[i].name;
    }
    std::vector<BodyPose> pa, pb;
    ode->read_body_poses(pa);
    mj->read_body_poses(pb);
    for (std::size_t i = 0; i < pa.size(); ++i) {
      for (int k = 0; k < 3; ++k) EXPECT_NEAR(pa[i].position[k], pb[i].position[k], 1e-9) << terrain << " " << a[i].name;
      // q and -q are the same rotation.
      double dot = 0.0;
      for (int k = 0; k < 4; ++k) dot += pa[i].quaternion[k] * pb[i].quaternion[k];
      EXPECT_NEAR(std::fabs(dot), 1.0, 1e-9) << terrain << " " << a[i].name;
    }
    EXPECT_NEAR(mj->stance_height(), ode->stance_height(), 1e-9) << terrain;
    JointAngles ja, jb;
    ode->read_joint_angles(ja);
    mj->read_joint_angles(jb);
    for (int leg = 0; leg < kLegs; ++leg)
      for (int j = 0; j < kJointsPerLeg; ++j) EXPECT_NEAR(jb[leg][j], ja[leg][j], 1e-9) << leg << " " << j;
    SensorReadings sa, sb;
    ode->read_sensors(sa);
    mj->read_sensors(sb);
    EXPECT_NEAR(sb.pitch, sa.pitch, 1e-9);
    EXPECT_NEAR(sb.roll, sa.roll, 1e-9);
    EXPECT_NEAR(sb.yaw, sa.yaw, 1e-9);
    EXPECT_NEAR(sb.height_above_ground, sa.height_above_ground, 1e-9);
  }
}

class MujocoServos : public ::testing::TestWithParam<MujocoServo> {};

TEST_P(MujocoServos, TrackTargetsLikeOde) {
  const Robot r = default_robot();
  auto e = make_mujoco_engine(r, TerrainSpec{}, mujoco_settings(0.01, GetParam()));
  hold(*e, stance_angles(r), 0.5);
  JointAngles t = stance_angles(r);
  t[kFrontLeft][kHipX] = 0.9;  // lift the front-left foot, sole level
  t[kFrontLeft][kKnee] = 1.2;
  t[kFrontLeft][kAnkle] = t[kFrontLeft][kKnee] - t[kFrontLeft][kHipX];
  hold(*e, t, 0.3);
  JointAngles a0, a;
  e->read_joint_angles(a);
  EXPECT_NEAR(a[kFrontLeft][kHipX], 0.9, 0.03);
  EXPECT_NEAR(a[kFrontLeft][kKnee], 1.2, 0.03);
  SensorReadings s;
  e->read_sensors(s);
  EXPECT_FALSE(s.contact[kFrontLeft]) << "a foot in the air reports no contact";
  EXPECT_TRUE(s.contact[kFrontRight]);
  EXPECT_TRUE(s.contact[kHindLeft]);
  // A big step of the foot in the air: up to, never beyond, max_speed.
  a0 = a;
  t[kFrontLeft][kHipY] = 0.6;
  double fastest = 0.0;
  for (int i = 0; i < 40; ++i) {
    e->step(t);
    e->read_joint_angles(a);
    fastest = std::max(fastest, (a[kFrontLeft][kHipY] - a0[kFrontLeft][kHipY]) / e->settings().step_seconds);
    a0 = a;
  }
  EXPECT_LT(fastest, r.servo.max_speed * 1.01);
  EXPECT_GT(fastest, r.servo.max_speed * 0.8);
  EXPECT_NEAR(a[kFrontLeft][kHipY], 0.6, 0.02);
  // Targets beyond the limits are clamped; the joint stops at the limit.
  t[kFrontLeft][kKnee] = 10.0;
  hold(*e, t, 0.5);
  e->read_joint_angles(a);
  EXPECT_NEAR(a[kFrontLeft][kKnee], r.limits[kKnee].hi, 0.05);
  // The servo's torque: at most max_torque, and a standing leg's joints carry load.
  JointAngles torque;
  e->read_servo_torques(torque);
  double largest = 0.0;
  for (int j = 0; j < kJointsPerLeg; ++j) largest = std::max(largest, torque[kHindLeft][j]);
  EXPECT_GT(largest, 0.1) << "a standing leg's servos hold it";
  for (const auto& leg : torque)
    for (double tq : leg) EXPECT_LE(tq, r.servo.max_torque * (1.0 + 1e-9));
}

INSTANTIATE_TEST_SUITE_P(Servos, MujocoServos, ::testing::Values(MujocoServo::kRotor, MujocoServo::kJoint),
                         [](const ::testing::TestParamInfo<MujocoServo>& info) { return std::string(to_string(info.param)); });

// The joint servo has no rotors: 16 fewer dofs, the same joints.
TEST(Mujoco, JointServoHasNoRotors) {
  const Robot r = default_robot();
  MujocoEngine rotor(r, TerrainSpec{}, mujoco_settings(0.01, MujocoServo::kRotor));
  MujocoEngine joint(r, TerrainSpec{}, mujoco_settings(0.01, MujocoServo::kJoint));
  EXPECT_EQ(rotor.model().nv - joint.model().nv, kLegs * kJointsPerLeg);
  EXPECT_EQ(joint.model().ntendon, 0);
  EXPECT_EQ(joint.model().nv, 6 + kLegs * kJointsPerLeg);
}

TEST(Mujoco, GroundHeightFollowsTheTerrain) {
  const Robot r = default_robot();
  auto flat = make_mujoco_engine(r, parse_terrain("flat", "t"), mujoco_settings());
  auto slope = make_mujoco_engine(r, parse_terrain("slope:14", "t"), mujoco_settings());
  for (double x : {-3.0, 0.0, 0.7, 5.0}) {
    for (double y : {-1.0, 0.0, 0.3}) {
      EXPECT_NEAR(flat->ground_height(x, y), 0.0, 1e-9);
      EXPECT_NEAR(slope->ground_height(x, y), x * std::tan(14 * kDeg), 1e-9) << x << " " << y;
    }
  }

  // Rough: the very heights of rough_height_grid() (the grid ODE builds),
  // tilted with the slope; between samples, within the surrounding samples.
  for (const char* spec : {"rough:height=0.05,spacing=0.1,seed=3", "rough+slope:14"}) {
    const TerrainSpec t = parse_terrain(spec, "t");
    auto e = make_mujoco_engine(r, t, mujoco_settings());
    auto ode = make_ode_engine(r, t, EngineSettings{});
    const HeightGrid g = rough_height_grid(t);
    const double theta = t.slope_deg * kDeg;
    auto world_of = [&](double xs, double zs) {  // slope frame (x, z) -> world (x, z)
      return std::array<double, 2>{std::cos(theta) * xs - std::sin(theta) * zs, std::sin(theta) * xs + std::cos(theta) * zs};
    };
    double highest = 0.0;
    for (int ix = 5; ix < g.nx - 5; ix += 3) {
      for (int iy = 5; iy < g.ny - 5; iy += 4) {
        const double xs = g.x0 + ix * g.spacing, ys = g.y0 + iy * g.spacing, zs = g.at(ix, iy);
        const auto w = world_of(xs, zs);
        const double h = e->ground_height(w[0], ys);
        // A ray at the sample's world x meets the tilted surface at the sample
        // when the slope is 0; on a slope, near it (the neighbours' heights).
        if (t.slope_deg == 0.0) {
          ASSERT_NEAR(h, zs, 1e-6) << spec << " " << ix << " " << iy;
        }
        EXPECT_NEAR(h, ode->ground_height(w[0], ys), t.rough_params.height + 1e-6) << spec;
        highest = std::max(highest, h - w[1] + zs);
      }
    }
    if (t.slope_deg == 0.0) {
      EXPECT_GT(highest, 0.8 * t.rough_params.height);
      // Between samples: within the four surrounding samples (MuJoCo and ODE
      // may split a cell into triangles along different diagonals).
      for (double x = 1.0; x < 5.0; x += 0.037) {
        for (double y = -1.0; y < 1.0; y += 0.053) {
          const int ix = static_cast<int>(std::floor((x - g.x0) / g.spacing));
          const int iy = static_cast<int>(std::floor((y - g.y0) / g.spacing));
          const double c[4] = {g.at(ix, iy), g.at(ix + 1, iy), g.at(ix, iy + 1), g.at(ix + 1, iy + 1)};
          const double h = e->ground_height(x, y);
          ASSERT_GE(h, *std::min_element(c, c + 4) - 1e-6) << x << " " << y;
          ASSERT_LE(h, *std::max_element(c, c + 4) + 1e-6) << x << " " << y;
        }
      }
    }
    EXPECT_NEAR(e->ground_height(0.0, 0.0), 0.0, 1e-6) << "flat where the robot starts";
  }
}

TEST(Mujoco, CourseHeightsAndPerSegmentFriction) {
  const Robot r = default_robot();
  const TerrainSpec t = parse_terrain("course:flat(2m),rough+friction=0.4(2m),slope:10(2m),flat+friction=0.8(2m)", "t");
  auto e = make_mujoco_engine(r, t, mujoco_settings());
  const HeightGrid g = course_height_grid(t);
  for (int ix = 2; ix < g.nx - 2; ix += 7) {
    for (int iy = 2; iy < g.ny - 2; iy += 11) {
      const double x = g.x0 + ix * g.spacing, y = g.y0 + iy * g.spacing;
      ASSERT_NEAR(e->ground_height(x, y), g.at(ix, iy), 2e-6) << x << " " << y;
    }
  }
  // Beyond the heightfields' area: the boxes under it carry on the base profile.
  EXPECT_NEAR(e->ground_height(40.0, 0.0), course_base_height(t, 40.0) - 0.001, 1e-6);
  // One heightfield per segment, each with that segment's friction.
  const mjModel& m = dynamic_cast<const MujocoEngine&>(*e).model();
  for (int i = 0; i < 4; ++i) {
    const int geom = mj_name2id(&m, mjOBJ_GEOM, ("course" + std::to_string(i)).c_str());
    ASSERT_GE(geom, 0);
    EXPECT_DOUBLE_EQ(m.geom_friction[3 * geom], t.course[static_cast<std::size_t>(i)].friction);
  }
  hold(*e, stance_angles(r), 2.0);
  SensorReadings s;
  e->read_sensors(s);
  EXPECT_FALSE(e->diverged());
  EXPECT_LT(std::fabs(s.pitch), 1.0 * kDeg);
  EXPECT_GT(s.height_above_ground, 0.9 * e->stance_height());
}

TEST(Mujoco, EngineNamesAndFactory) {
  EXPECT_EQ(parse_engine("ode", "e"), PhysicsEngine::kOde);
  EXPECT_EQ(parse_engine("mujoco", "e"), PhysicsEngine::kMuJoCo);
  EXPECT_STREQ(to_string(PhysicsEngine::kMuJoCo), "mujoco");
  EXPECT_STREQ(to_string(PhysicsEngine::kOde), "ode");
  EXPECT_THROW(parse_engine("MuJoCo", "e"), InputError);
  EngineSettings s;
  EXPECT_EQ(s.engine, PhysicsEngine::kOde) << "ODE stays the default";
  EXPECT_NE(dynamic_cast<OdeEngine*>(make_engine(default_robot(), TerrainSpec{}, s).get()), nullptr);
  s.engine = PhysicsEngine::kMuJoCo;
  EXPECT_NE(dynamic_cast<MujocoEngine*>(make_engine(default_robot(), TerrainSpec{}, s).get()), nullptr);
}

TEST(Mujoco, BadRobotIsAnInputError) {
  Robot r = default_robot();
  r.thigh_mass = -1.0;
  EXPECT_THROW(make_mujoco_engine(r, TerrainSpec{}, mujoco_settings()), InputError);
}
