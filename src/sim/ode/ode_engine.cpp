#include "sim/ode/ode_engine.hpp"

#include <algorithm>
#include <cmath>
#include <cstdarg>
#include <limits>
#include <mutex>

#include "core/rng.hpp"

namespace quadevo {

namespace {

// ---- small rotation helpers (row-major 3x3) -------------------------------

using Mat3 = std::array<double, 9>;

constexpr Mat3 kIdentity{1, 0, 0, 0, 1, 0, 0, 0, 1};

Mat3 mul(const Mat3& a, const Mat3& b) {
  Mat3 c{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      double s = 0.0;
      for (int k = 0; k < 3; ++k) s += a[static_cast<std::size_t>(3 * i + k)] * b[static_cast<std::size_t>(3 * k + j)];
      c[static_cast<std::size_t>(3 * i + j)] = s;
    }
  return c;
}

Vec3 mul(const Mat3& a, const Vec3& v) {
  return {a[0] * v[0] + a[1] * v[1] + a[2] * v[2], a[3] * v[0] + a[4] * v[1] + a[5] * v[2],
          a[6] * v[0] + a[7] * v[1] + a[8] * v[2]};
}

Vec3 add(const Vec3& a, const Vec3& b) { return {a[0] + b[0], a[1] + b[1], a[2] + b[2]}; }

// Rotation by `angle` (rad) about the unit `axis` (right hand).
Mat3 axis_angle(const Vec3& axis, double angle) {
  const double c = std::cos(angle), s = std::sin(angle), t = 1.0 - c;
  const double x = axis[0], y = axis[1], z = axis[2];
  return {t * x * x + c,     t * x * y - s * z, t * x * z + s * y,
          t * x * y + s * z, t * y * y + c,     t * y * z - s * x,
          t * x * z - s * y, t * y * z + s * x, t * z * z + c};
}

void to_ode(const Mat3& m, dMatrix3 out) {
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) out[4 * i + j] = m[static_cast<std::size_t>(3 * i + j)];
    out[4 * i + 3] = 0.0;
  }
}

// ---- process-wide ODE state -------------------------------------------------

void quiet_message(int, const char*, va_list) {
  // ODE reports recoverable solver trouble ("LCP internal error") through
  // dMessage; it is dropped, not printed, so it cannot flood a run's stderr.
  // What matters of it shows as divergence (Engine::diverged()).
}

// Serializes use of ODE's process-global random generator (QuickStep).
std::mutex g_ode_rng_mutex;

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
Vec3 ode_axis(int leg, int joint) {
  const Vec3 a = positive_joint_axis(leg, joint);
  return {-a[0], -a[1], -a[2]};
}

Mat3 slope_frame(double slope_deg) {
  // Nose-up rotation: +x tilts towards +z, a rotation about -y.
  return axis_angle({0.0, -1.0, 0.0}, slope_deg * M_PI / 180.0);
}

}  // namespace

void ode_init_for_this_thread() {
  static std::once_flag once;
  std::call_once(once, [] {
    dInitODE2(0);
    dSetMessageHandler(&quiet_message);
  });
  thread_local bool ready = false;
  if (!ready) {
    dAllocateODEDataForThread(dAllocateMaskAll);
    ready = true;
  }
}

OdeEngine::OdeEngine(const Robot& robot, const TerrainSpec& terrain, const EngineSettings& settings)
    : robot_(robot), terrain_(terrain), settings_(settings) {
  validate_robot(robot_, "robot");
  ode_init_for_this_thread();
  build();
  reset(0);
}

OdeEngine::~OdeEngine() { destroy(); }

void OdeEngine::build() {
  world_ = dWorldCreate();
  dWorldSetGravity(world_, 0.0, 0.0, -kGravity);
  dWorldSetERP(world_, kWorldErp);
  dWorldSetCFM(world_, kWorldCfm);
  dWorldSetContactSurfaceLayer(world_, kContactSurfaceLayer);
  dWorldSetQuickStepNumIterations(world_, std::max(settings_.quickstep_iterations, 1));
  dWorldSetAutoDisableFlag(world_, 0);
  // A private threading implementation per world: ODE's shared default one
  // aborts when two worlds step in two threads.
  threading_ = dThreadingAllocateSelfThreadedImplementation();
  dWorldSetStepThreadingImplementation(world_, dThreadingImplementationGetFunctions(threading_), threading_);
  dWorldSetStepIslandsProcessingMaxThreadCount(world_, 1);

  robot_space_ = dSimpleSpaceCreate(nullptr);
  terrain_space_ = dSimpleSpaceCreate(nullptr);
  contact_group_ = dJointGroupCreate(0);

  // Spring-damper contact -> ERP/CFM for this step size (ODE manual 3.7.1).
  const double h = settings_.step_seconds;
  const double k = robot_.contact.stiffness, c = robot_.contact.damping;
  contact_erp_ = h * k / (h * k + c);
  contact_cfm_ = 1.0 / (h * k + c);
  contact_scratch_.assign(static_cast<std::size_t>(robot_.contact.max_contacts), dContact{});

  build_terrain();
  build_robot();
  place_initial_pose();
  diverged_ = false;
}

void OdeEngine::destroy() {
  if (!world_) return;
  dJointGroupDestroy(contact_group_);
  dSpaceDestroy(robot_space_);    // destroys its geoms
  dSpaceDestroy(terrain_space_);  // destroys the plane and heightfield
  if (heightfield_data_) dGeomHeightfieldDataDestroy(heightfield_data_);
  course_geoms_.clear();  // destroyed with the terrain space
  if (ray_) dGeomDestroy(ray_);
  dWorldSetStepThreadingImplementation(world_, nullptr, nullptr);
  dWorldDestroy(world_);  // destroys bodies and joints
  dThreadingFreeImplementation(threading_);
  world_ = nullptr;
  threading_ = nullptr;
  robot_space_ = terrain_space_ = nullptr;
  contact_group_ = nullptr;
  ground_ = heightfield_ = ray_ = nullptr;
  heightfield_data_ = nullptr;
  torso_ = nullptr;
  torso_geom_ = nullptr;
  legs_ = {};
  bodies_.clear();
  initial_state_.clear();
}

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

void OdeEngine::restore_initial_state() {
  for (std::size_t i = 0; i < bodies_.size(); ++i) {
    dBodyID b = bodies_[i];
    const BodyState& s = initial_state_[i];
    dBodySetPosition(b, s.position[0], s.position[1], s.position[2]);
    dBodySetQuaternion(b, s.orientation);
    dBodySetLinearVel(b, 0.0, 0.0, 0.0);
    dBodySetAngularVel(b, 0.0, 0.0, 0.0);
    dBodySetForce(b, 0.0, 0.0, 0.0);
    dBodySetTorque(b, 0.0, 0.0, 0.0);
    dBodyEnable(b);
  }
  for (Leg& L : legs_) {
    dJointSetUniversalParam(L.hip, dParamVel, 0.0);
    dJointSetUniversalParam(L.hip, dParamVel2, 0.0);
    dJointSetHingeParam(L.knee, dParamVel, 0.0);
    dJointSetHingeParam(L.ankle, dParamVel, 0.0);
  }
  dJointGroupEmpty(contact_group_);
}

void OdeEngine::reset(std::uint64_t seed) {
  ode_init_for_this_thread();
  if (diverged_ || !world_) {
    // A blown-up world may hold garbage anywhere (joint caches, solver
    // memory): rebuild it from scratch rather than trust a restore.
    destroy();
    build();
  }
  restore_initial_state();
  // ODE's generator is a 32-bit LCG seeded with an unsigned long.
  rng_state_ = static_cast<unsigned long>(mix64(seed) & 0xffffffffULL);
  diverged_ = false;
  // Fill the contact sensors for t = 0 without stepping.
  collide();
  dJointGroupEmpty(contact_group_);
}

void OdeEngine::near_callback(void* data, dGeomID a, dGeomID b) {
  static_cast<OdeEngine*>(data)->on_pair(a, b);
}

void OdeEngine::on_pair(dGeomID a, dGeomID b) {
  if (dGeomIsSpace(a) || dGeomIsSpace(b)) {
    dSpaceCollide2(a, b, this, &near_callback);
    return;
  }
  const bool a_robot = (dGeomGetCategoryBits(a) & kRobotCategory) != 0;
  const bool b_robot = (dGeomGetCategoryBits(b) & kRobotCategory) != 0;
  if (a_robot == b_robot) return;  // robot self-collision is not simulated
  dGeomID robot_geom = a_robot ? a : b;
  dGeomID terrain_geom = a_robot ? b : a;
  const int max = static_cast<int>(contact_scratch_.size());
  const int n = dCollide(robot_geom, terrain_geom, max, &contact_scratch_[0].geom, sizeof(dContact));
  if (n <= 0) return;
  const auto tag = reinterpret_cast<std::intptr_t>(dGeomGetData(robot_geom));
  if (tag > 0) foot_contact_[static_cast<std::size_t>(tag - 1)] = true;
  dBodyID body = dGeomGetBody(robot_geom);
  for (int i = 0; i < n; ++i) {
    dContact& c = contact_scratch_[static_cast<std::size_t>(i)];
    c.surface.mode = dContactApprox1 | dContactSoftERP | dContactSoftCFM;
    c.surface.mu = is_course(terrain_) ? ground_friction_at(terrain_, c.geom.pos[0]) : terrain_.friction;
    c.surface.soft_erp = contact_erp_;
    c.surface.soft_cfm = contact_cfm_;
    dJointID j = dJointCreateContact(world_, contact_group_, &c);
    dJointAttach(j, body, nullptr);
  }
  contact_count_ += n;
}

void OdeEngine::collide() {
  foot_contact_.fill(false);
  contact_count_ = 0;
  dSpaceCollide2(reinterpret_cast<dGeomID>(robot_space_), reinterpret_cast<dGeomID>(terrain_space_), this,
                 &near_callback);
}

void OdeEngine::step(const JointAngles& targets) {
  if (diverged_) return;
  const ServoModel& servo = robot_.servo;
  auto command = [&](double target, double angle, const JointLimit& lim) {
    const double t = std::clamp(target, lim.lo, lim.hi);
    return std::clamp(servo.kp * (t - angle), -servo.max_speed, servo.max_speed);
  };
  for (int leg = 0; leg < kLegs; ++leg) {
    const auto& t = targets[static_cast<std::size_t>(leg)];
    for (double v : t) {
      if (!std::isfinite(v)) {
        diverged_ = true;
        return;
      }
    }
    const Leg& L = legs_[static_cast<std::size_t>(leg)];
    const auto& lim = robot_.limits;
    dReal hy = 0.0, hx = 0.0;
    dJointGetUniversalAngles(L.hip, &hy, &hx);
    dJointSetUniversalParam(L.hip, dParamVel, command(t[kHipY], hy, lim[kHipY]));
    dJointSetUniversalParam(L.hip, dParamVel2, command(t[kHipX], hx, lim[kHipX]));
    dJointSetHingeParam(L.knee, dParamVel, command(t[kKnee], dJointGetHingeAngle(L.knee), lim[kKnee]));
    dJointSetHingeParam(L.ankle, dParamVel, command(t[kAnkle], dJointGetHingeAngle(L.ankle), lim[kAnkle]));
  }

  collide();
  const double h = settings_.step_seconds;
  if (settings_.solver == PhysicsSolver::kQuickStep) {
    std::lock_guard<std::mutex> lock(g_ode_rng_mutex);
    dRandSetSeed(rng_state_);
    dWorldQuickStep(world_, h);
    rng_state_ = dRandGetSeed();
  } else {
    dWorldStep(world_, h);
  }
  dJointGroupEmpty(contact_group_);
  if (!state_is_sane()) diverged_ = true;
}

bool OdeEngine::state_is_sane() const {
  auto ok = [](const dReal* v, double limit) {
    for (int k = 0; k < 3; ++k)
      if (!(std::fabs(v[k]) < limit)) return false;  // also false for NaN
    return true;
  };
  for (dBodyID b : bodies_) {
    if (!ok(dBodyGetPosition(b), kDivergedPosition) || !ok(dBodyGetLinearVel(b), kDivergedSpeed) ||
        !ok(dBodyGetAngularVel(b), kDivergedSpin)) {
      return false;
    }
    const dReal* q = dBodyGetQuaternion(b);
    for (int k = 0; k < 4; ++k)
      if (!std::isfinite(q[k])) return false;
  }
  return true;
}

void OdeEngine::read_sensors(SensorReadings& out) const {
  const dReal* R = dBodyGetRotation(torso_);  // 3x4, row-major
  out.pitch = std::asin(std::clamp(static_cast<double>(R[8]), -1.0, 1.0));
  out.roll = std::atan2(R[9], R[10]);
  out.yaw = std::atan2(R[4], R[0]);
  const dReal* w = dBodyGetAngularVel(torso_);
  dVector3 wb;
  dBodyVectorFromWorld(torso_, w[0], w[1], w[2], wb);
  out.angular_velocity = {wb[0], wb[1], wb[2]};
  out.contact = foot_contact_;
  const dReal* p = dBodyGetPosition(torso_);
  out.position = {p[0], p[1], p[2]};
  const dReal* q = dBodyGetQuaternion(torso_);
  out.quaternion = {q[0], q[1], q[2], q[3]};
  const dReal* v = dBodyGetLinearVel(torso_);
  out.linear_velocity = {v[0], v[1], v[2]};
  out.height_above_ground = p[2] - ground_height(p[0], p[1]);
}

void OdeEngine::read_joint_angles(JointAngles& out) const {
  for (int leg = 0; leg < kLegs; ++leg) {
    const Leg& L = legs_[static_cast<std::size_t>(leg)];
    auto& a = out[static_cast<std::size_t>(leg)];
    dReal hy = 0.0, hx = 0.0;
    dJointGetUniversalAngles(L.hip, &hy, &hx);
    a[kHipY] = hy;
    a[kHipX] = hx;
    a[kKnee] = dJointGetHingeAngle(L.knee);
    a[kAnkle] = dJointGetHingeAngle(L.ankle);
  }
}

double OdeEngine::ground_height(double x, double y) const {
  const double plane = course_base_height(terrain_, x);  // the slope's plane without a course
  if (!std::isfinite(plane) || !std::isfinite(y)) return plane;
  // Cast a ray straight down onto the terrain geoms.
  const double top = plane + 10.0;
  dGeomRaySetLength(ray_, 20.0);
  dGeomRaySet(ray_, x, y, top, 0.0, 0.0, -1.0);
  double best = -std::numeric_limits<double>::infinity();
  for (dGeomID g : {ground_, heightfield_}) {
    if (!g) continue;
    dContactGeom c;
    if (dCollide(ray_, g, 1, &c, sizeof(dContactGeom)) > 0) best = std::max(best, static_cast<double>(c.pos[2]));
  }
  for (dGeomID g : course_geoms_) {
    dContactGeom c;
    if (dCollide(ray_, g, 1, &c, sizeof(dContactGeom)) > 0) best = std::max(best, static_cast<double>(c.pos[2]));
  }
  return std::isfinite(best) ? best : plane;
}

void OdeEngine::set_torso_velocity_for_test(double vx, double vy, double vz) {
  dBodySetLinearVel(torso_, vx, vy, vz);
}

std::array<double, 3> OdeEngine::foot_sole_position(int leg) const {
  dVector3 p;
  dBodyGetRelPointPos(legs_[static_cast<std::size_t>(leg)].foot, 0.0, 0.0, -0.5 * robot_.foot_size[2], p);
  return {p[0], p[1], p[2]};
}

std::array<double, 3> OdeEngine::body_position(int index) const {
  const dReal* p = dBodyGetPosition(bodies_[static_cast<std::size_t>(index)]);
  return {p[0], p[1], p[2]};
}

std::unique_ptr<Engine> make_ode_engine(const Robot& robot, const TerrainSpec& terrain,
                                        const EngineSettings& settings) {
  return std::make_unique<OdeEngine>(robot, terrain, settings);
}

}  // namespace quadevo
