// OdeEngine's builders: the terrain (plane, slope, rough heightfield, course),
// the robot's bodies, joints and geoms, and its initial pose
// (docs/robot.md#physics).
#include <algorithm>
#include <cmath>
#include <limits>

#include "sim/ode/ode_detail.hpp"
#include "sim/ode/ode_engine.hpp"

namespace quadevo {

using namespace ode_detail;  // NOLINT: this module's shared pieces (ode_detail.hpp)

void OdeEngine::build_terrain() {
  if (is_course(terrain_)) {
    build_course_terrain();
    return;
  }
  const double theta = terrain_.slope_deg * M_PI / 180.0;
  const double drop = terrain_.rough ? kRoughPlaneDrop : 0.0;
  // Plane n . p = d with n the slope's normal.
  ground_ = dCreatePlane(terrain_space_, -std::sin(theta), 0.0, std::cos(theta), -drop);
  dGeomSetCategoryBits(ground_, kTerrainCategory);
  dGeomSetCollideBits(ground_, kRobotCategory);

  if (terrain_.rough) {
    const RoughSpec& rs = terrain_.rough_params;
    const HeightGrid grid = rough_height_grid(terrain_);
    const int nx = grid.nx, nz = grid.ny;
    const double width = (nx - 1) * grid.spacing, depth = (nz - 1) * grid.spacing;
    const double cx = 0.5 * (kRoughXMin + kRoughXMax);
    // ODE's sample (ix, iz) sits at local (ix*s - width/2, h, iz*s - depth/2);
    // local z maps to slope-frame -y (rotation below), so iz counts down from +y.
    heights_.assign(grid.z.size(), 0.0);
    for (int iz = 0; iz < nz; ++iz)
      for (int ix = 0; ix < nx; ++ix) heights_[static_cast<std::size_t>(iz * nx + ix)] = grid.at(ix, nz - 1 - iz);
    heightfield_data_ = dGeomHeightfieldDataCreate();
    dGeomHeightfieldDataBuildDouble(heightfield_data_, heights_.data(), 1, width, depth, nx, nz, 1.0, 0.0,
                                    0.5 /*thickness, m*/, 0);
    dGeomHeightfieldDataSetBounds(heightfield_data_, 0.0, std::max(rs.height, 1e-6));
    heightfield_ = dCreateHeightfield(terrain_space_, heightfield_data_, 1);
    // Heightfield local y (up) -> slope normal; local x -> slope x.
    const Mat3 to_z_up{1, 0, 0, 0, 0, -1, 0, 1, 0};
    const Mat3 slope = slope_frame(terrain_.slope_deg);
    dMatrix3 r;
    to_ode(mul(slope, to_z_up), r);
    dGeomSetRotation(heightfield_, r);
    const Vec3 centre = mul(slope, Vec3{cx, 0.0, 0.0});
    dGeomSetPosition(heightfield_, centre[0], centre[1], centre[2]);
    dGeomSetCategoryBits(heightfield_, kTerrainCategory);
    dGeomSetCollideBits(heightfield_, kRobotCategory);
  }

  ray_ = dCreateRay(nullptr, 1.0);
  dGeomSetCategoryBits(ray_, 0);
  dGeomSetCollideBits(ray_, 0);
}

// A course (docs/robot.md#courses): one heightfield over the course from
// course_height_grid() (contacts on it behave like those on a plane), and
// under it, 1 mm lower, the boxes of course_base_boxes() (sim/terrain.hpp).
void OdeEngine::build_course_terrain() {
  dMatrix3 r;
  for (const CourseBox& b : course_base_boxes(terrain_, kRoughPlaneDrop)) {
    dGeomID box = dCreateBox(terrain_space_, b.length, b.width, b.thickness);
    to_ode(slope_frame(b.slope_deg), r);
    dGeomSetRotation(box, r);
    dGeomSetPosition(box, b.x, 0.0, b.z);
    dGeomSetCategoryBits(box, kTerrainCategory);
    dGeomSetCollideBits(box, kRobotCategory);
    course_geoms_.push_back(box);
  }

  const HeightGrid grid = course_height_grid(terrain_);
  const int nx = grid.nx, nz = grid.ny;
  const double lowest = *std::min_element(grid.z.begin(), grid.z.end());
  const double highest = *std::max_element(grid.z.begin(), grid.z.end());
  // ODE's heightfield: local y up, sample (ix, iz) at local (ix*s - width/2,
  // z, iz*s - depth/2); local z maps to world -y, so iz counts down from +y.
  heights_.assign(grid.z.size(), 0.0);
  for (int iz = 0; iz < nz; ++iz)
    for (int ix = 0; ix < nx; ++ix) heights_[static_cast<std::size_t>(iz * nx + ix)] = grid.at(ix, nz - 1 - iz);
  const double width = (nx - 1) * grid.spacing, depth = (nz - 1) * grid.spacing;
  heightfield_data_ = dGeomHeightfieldDataCreate();
  dGeomHeightfieldDataBuildDouble(heightfield_data_, heights_.data(), 1, width, depth, nx, nz, 1.0, 0.0,
                                  0.5 /*thickness, m*/, 0);
  dGeomHeightfieldDataSetBounds(heightfield_data_, lowest, std::max(highest, lowest + 1e-6));
  heightfield_ = dCreateHeightfield(terrain_space_, heightfield_data_, 1);
  const Mat3 to_z_up{1, 0, 0, 0, 0, -1, 0, 1, 0};
  to_ode(to_z_up, r);
  dGeomSetRotation(heightfield_, r);
  dGeomSetPosition(heightfield_, grid.x0 + 0.5 * width, grid.y0 + 0.5 * depth, 0.0);
  dGeomSetCategoryBits(heightfield_, kTerrainCategory);
  dGeomSetCollideBits(heightfield_, kRobotCategory);
  ray_ = dCreateRay(nullptr, 1.0);
  dGeomSetCategoryBits(ray_, 0);
  dGeomSetCollideBits(ray_, 0);
}

// A leg's joints at its zero pose: the universal hip (axis 1 hip_y, axis 2
// hip_x) on the torso, the knee and the ankle hinges, with their limits and
// the servos' effort.
void OdeEngine::build_leg_joints(Leg& L, int leg, const Vec3& hip, const Vec3& knee, const Vec3& ankle) {
  const Robot& r = robot_;
  const Vec3 ay = ode_axis(leg, kHipY), ax = ode_axis(leg, kHipX);
  L.hip = dJointCreateUniversal(world_, nullptr);
  dJointAttach(L.hip, torso_, L.thigh);
  dJointSetUniversalAnchor(L.hip, hip[0], hip[1], hip[2]);
  dJointSetUniversalAxis1(L.hip, ay[0], ay[1], ay[2]);
  dJointSetUniversalAxis2(L.hip, ax[0], ax[1], ax[2]);

  const Vec3 ak = ode_axis(leg, kKnee), aa = ode_axis(leg, kAnkle);
  L.knee = dJointCreateHinge(world_, nullptr);
  dJointAttach(L.knee, L.thigh, L.shank);
  dJointSetHingeAnchor(L.knee, knee[0], knee[1], knee[2]);
  dJointSetHingeAxis(L.knee, ak[0], ak[1], ak[2]);

  L.ankle = dJointCreateHinge(world_, nullptr);
  dJointAttach(L.ankle, L.shank, L.foot);
  dJointSetHingeAnchor(L.ankle, ankle[0], ankle[1], ankle[2]);
  dJointSetHingeAxis(L.ankle, aa[0], aa[1], aa[2]);

  // Limits and servo effort; the servo's velocity is set every step.
  const auto& lim = r.limits;
  dJointSetUniversalParam(L.hip, dParamLoStop, lim[kHipY].lo);
  dJointSetUniversalParam(L.hip, dParamHiStop, lim[kHipY].hi);
  dJointSetUniversalParam(L.hip, dParamLoStop2, lim[kHipX].lo);
  dJointSetUniversalParam(L.hip, dParamHiStop2, lim[kHipX].hi);
  dJointSetUniversalParam(L.hip, dParamFMax, r.servo.max_torque);
  dJointSetUniversalParam(L.hip, dParamFMax2, r.servo.max_torque);
  dJointSetHingeParam(L.knee, dParamLoStop, lim[kKnee].lo);
  dJointSetHingeParam(L.knee, dParamHiStop, lim[kKnee].hi);
  dJointSetHingeParam(L.knee, dParamFMax, r.servo.max_torque);
  dJointSetHingeParam(L.ankle, dParamLoStop, lim[kAnkle].lo);
  dJointSetHingeParam(L.ankle, dParamHiStop, lim[kAnkle].hi);
  dJointSetHingeParam(L.ankle, dParamFMax, r.servo.max_torque);
  if (torque_feedback_) enable_feedback(L);
}

void OdeEngine::build_robot() {
  const Robot& r = robot_;
  auto make_body = [&](const Vec3& pos, dMass& mass) {
    dBodyID b = dBodyCreate(world_);
    dBodySetPosition(b, pos[0], pos[1], pos[2]);
    dBodySetMass(b, &mass);
    bodies_.push_back(b);
    return b;
  };
  auto tag_geom = [&](dGeomID g, dBodyID b, int foot_of_leg) {
    dGeomSetBody(g, b);
    dGeomSetCategoryBits(g, kRobotCategory);
    dGeomSetCollideBits(g, kTerrainCategory);
    // Feet carry leg+1 as their data; other robot geoms carry 0.
    dGeomSetData(g, reinterpret_cast<void*>(static_cast<std::intptr_t>(foot_of_leg + 1)));
  };

  // Zero pose: torso at the origin, every leg straight down, all angles 0.
  // The joints take this pose as their zero; place_initial_pose() then moves
  // the bodies into the stance.
  dMass m;
  dMassSetBoxTotal(&m, r.torso_mass, r.torso_size[0], r.torso_size[1], r.torso_size[2]);
  torso_ = make_body({0, 0, 0}, m);
  torso_geom_ = dCreateBox(robot_space_, r.torso_size[0], r.torso_size[1], r.torso_size[2]);
  tag_geom(torso_geom_, torso_, -1);

  for (int leg = 0; leg < kLegs; ++leg) {
    Leg& L = legs_[static_cast<std::size_t>(leg)];
    const double fx = is_hind(leg) ? -1.0 : 1.0;
    const double sy = is_right(leg) ? -1.0 : 1.0;
    const Vec3 hip{fx * r.hip_offset[0], sy * r.hip_offset[1], r.hip_offset[2]};
    const Vec3 knee = add(hip, {0, 0, -r.thigh_length});
    const Vec3 ankle = add(knee, {0, 0, -r.shank_length});
    const Vec3 foot_offset{r.foot_offset[0], sy * r.foot_offset[1], r.foot_offset[2]};

    dMassSetCapsuleTotal(&m, r.thigh_mass, 3, r.thigh_radius, r.thigh_length - 2 * r.thigh_radius);
    L.thigh = make_body(add(hip, {0, 0, -0.5 * r.thigh_length}), m);
    L.thigh_geom = dCreateCapsule(robot_space_, r.thigh_radius, r.thigh_length - 2 * r.thigh_radius);
    tag_geom(L.thigh_geom, L.thigh, -1);

    dMassSetCapsuleTotal(&m, r.shank_mass, 3, r.shank_radius, r.shank_length - 2 * r.shank_radius);
    L.shank = make_body(add(knee, {0, 0, -0.5 * r.shank_length}), m);
    L.shank_geom = dCreateCapsule(robot_space_, r.shank_radius, r.shank_length - 2 * r.shank_radius);
    tag_geom(L.shank_geom, L.shank, -1);

    dMassSetBoxTotal(&m, r.foot_mass, r.foot_size[0], r.foot_size[1], r.foot_size[2]);
    L.foot = make_body(add(ankle, foot_offset), m);
    L.foot_geom = dCreateBox(robot_space_, r.foot_size[0], r.foot_size[1], r.foot_size[2]);
    tag_geom(L.foot_geom, L.foot, leg);

    build_leg_joints(L, leg, hip, knee, ankle);
  }
}

void OdeEngine::place_initial_pose() {
  const Robot& r = robot_;
  const Mat3 slope = slope_frame(spawn_slope_deg(terrain_));

  // Leg chain in the body frame at the stance angles.
  struct Pose {
    Vec3 p;
    Mat3 R;
  };
  std::array<std::array<Pose, 3>, kLegs> leg_pose{};
  double lowest = std::numeric_limits<double>::infinity();  // lowest foot corner, body frame z
  for (int leg = 0; leg < kLegs; ++leg) {
    const double fx = is_hind(leg) ? -1.0 : 1.0;
    const double sy = is_right(leg) ? -1.0 : 1.0;
    const auto& a = r.stance;
    const Vec3 hip{fx * r.hip_offset[0], sy * r.hip_offset[1], r.hip_offset[2]};
    const Mat3 Rt = mul(axis_angle(positive_joint_axis(leg, kHipY), a[kHipY]), axis_angle(positive_joint_axis(leg, kHipX), a[kHipX]));
    const Mat3 Rs = mul(Rt, axis_angle(positive_joint_axis(leg, kKnee), a[kKnee]));
    const Mat3 Rf = mul(Rs, axis_angle(positive_joint_axis(leg, kAnkle), a[kAnkle]));
    const Vec3 knee = add(hip, mul(Rt, Vec3{0, 0, -r.thigh_length}));
    const Vec3 ankle = add(knee, mul(Rs, Vec3{0, 0, -r.shank_length}));
    const Vec3 foot_offset{r.foot_offset[0], sy * r.foot_offset[1], r.foot_offset[2]};
    auto& lp = leg_pose[static_cast<std::size_t>(leg)];
    lp[0] = {add(hip, mul(Rt, Vec3{0, 0, -0.5 * r.thigh_length})), Rt};
    lp[1] = {add(knee, mul(Rs, Vec3{0, 0, -0.5 * r.shank_length})), Rs};
    lp[2] = {add(ankle, mul(Rf, foot_offset)), Rf};
    for (int corner = 0; corner < 8; ++corner) {
      const Vec3 c{(corner & 1 ? 0.5 : -0.5) * r.foot_size[0], (corner & 2 ? 0.5 : -0.5) * r.foot_size[1],
                   (corner & 4 ? 0.5 : -0.5) * r.foot_size[2]};
      lowest = std::min(lowest, add(lp[2].p, mul(Rf, c))[2]);
    }
  }

  // The torso sits so that the lowest sole point is kSpawnClearance above the
  // (slope) plane; the whole robot is tilted with the slope.
  const Vec3 torso_pos = mul(slope, Vec3{0.0, 0.0, -lowest + kSpawnClearance});
  auto set_pose = [&](dBodyID b, const Vec3& p_body, const Mat3& R_body) {
    const Vec3 p = add(torso_pos, mul(slope, p_body));
    dMatrix3 R;
    to_ode(mul(slope, R_body), R);
    dBodySetPosition(b, p[0], p[1], p[2]);
    dBodySetRotation(b, R);
  };
  set_pose(torso_, {0, 0, 0}, kIdentity);
  for (int leg = 0; leg < kLegs; ++leg) {
    const Leg& L = legs_[static_cast<std::size_t>(leg)];
    const auto& lp = leg_pose[static_cast<std::size_t>(leg)];
    set_pose(L.thigh, lp[0].p, lp[0].R);
    set_pose(L.shank, lp[1].p, lp[1].R);
    set_pose(L.foot, lp[2].p, lp[2].R);
  }

  initial_state_.resize(bodies_.size());
  for (std::size_t i = 0; i < bodies_.size(); ++i) {
    const dReal* p = dBodyGetPosition(bodies_[i]);
    const dReal* q = dBodyGetQuaternion(bodies_[i]);
    BodyState& s = initial_state_[i];
    for (int k = 0; k < 3; ++k) s.position[k] = p[k];
    s.position[3] = 0.0;
    for (int k = 0; k < 4; ++k) s.orientation[k] = q[k];
  }
  stance_height_ = torso_pos[2] - ground_height(torso_pos[0], torso_pos[1]);
}

}  // namespace quadevo
