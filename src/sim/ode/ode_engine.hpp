#pragma once
// The ODE implementation of the Engine interface. Internal to sim/: only
// sim/ode/*.cpp and white-box tests include this header.
//
// Determinism (docs/robot.md#determinism):
//  - reset() restores every body's saved initial state and empties the
//    contact group, so a reset engine replays bit-identically (tested);
//    after a divergence it rebuilds the whole ODE world instead.
//  - dWorldQuickStep draws from ODE's process-global random generator. Each
//    engine keeps its own generator state and swaps it in under a global
//    mutex around every QuickStep, so engines in different threads neither
//    race nor disturb each other. Parallel evaluation uses processes, where
//    the mutex is never contended.
//  - Each world has its own self-threaded threading implementation, so two
//    worlds stepping in two threads do not share ODE's default one.
#include <array>
#include <cstdint>
#include <vector>

#include <ode/ode.h>

#include "sim/engine.hpp"

namespace quadevo {

// Call once per process before any ODE use (idempotent, thread-safe), and
// make the calling thread ready for ODE (once per thread).
void ode_init_for_this_thread();

class OdeEngine final : public Engine {
 public:
  OdeEngine(const Robot& robot, const TerrainSpec& terrain, const EngineSettings& settings);
  ~OdeEngine() override;
  OdeEngine(const OdeEngine&) = delete;
  OdeEngine& operator=(const OdeEngine&) = delete;

  void reset(std::uint64_t seed) override;
  void step(const JointAngles& targets) override;
  void read_sensors(SensorReadings& out) const override;
  void read_joint_angles(JointAngles& out) const override;
  void read_servo_torques(JointAngles& out) const override;
  bool diverged() const override { return diverged_; }
  double ground_height(double x, double y) const override;
  double stance_height() const override { return stance_height_; }
  const EngineSettings& settings() const override { return settings_; }
  int body_count() const override { return static_cast<int>(bodies_.size()); }
  std::vector<BodyShape> describe_bodies() const override;  // ode_bodies.cpp
  void read_body_poses(std::vector<BodyPose>& out) const override;

  // White-box hooks for tests.
  void set_torso_velocity_for_test(double vx, double vy, double vz);
  int contact_count() const { return contact_count_; }  // contact joints in the last step
  std::array<double, 3> foot_sole_position(int leg) const;  // m, world, centre of the sole
  std::array<double, 3> body_position(int index) const;     // m, world

 private:
  struct Leg {
    dBodyID thigh = nullptr, shank = nullptr, foot = nullptr;
    dGeomID thigh_geom = nullptr, shank_geom = nullptr, foot_geom = nullptr;
    dJointID hip = nullptr;  // universal: axis 1 = hip_y, axis 2 = hip_x
    dJointID knee = nullptr, ankle = nullptr;
    // What ODE's solver writes for each joint every step once read_servo_torques
    // asked for it (the simulation is the same with or without).
    dJointFeedback hip_feedback{}, knee_feedback{}, ankle_feedback{};
  };
  static void enable_feedback(Leg& L);
  // Set by the first read_servo_torques(): from then on the solver fills the
  // joints' feedback (a rebuilt world keeps it). Episodes that never ask pay nothing.
  mutable bool torque_feedback_ = false;
  struct BodyState {
    dVector3 position;
    dQuaternion orientation;
  };

  void build();
  void destroy();
  void build_terrain();
  void build_course_terrain();
  void build_robot();
  void build_leg_joints(Leg& leg_bodies, int leg, const Vec3& hip, const Vec3& knee, const Vec3& ankle);
  void place_initial_pose();
  void restore_initial_state();
  void collide();
  static void near_callback(void* data, dGeomID a, dGeomID b);
  void on_pair(dGeomID a, dGeomID b);
  bool state_is_sane() const;

  Robot robot_;
  TerrainSpec terrain_;
  EngineSettings settings_;

  dWorldID world_ = nullptr;
  dThreadingImplementationID threading_ = nullptr;
  dSpaceID robot_space_ = nullptr;
  dSpaceID terrain_space_ = nullptr;
  dJointGroupID contact_group_ = nullptr;
  dGeomID ground_ = nullptr;
  dGeomID heightfield_ = nullptr;
  dHeightfieldDataID heightfield_data_ = nullptr;
  dGeomID ray_ = nullptr;  // for ground_height()
  std::vector<double> heights_;
  std::vector<dGeomID> course_geoms_;  // a course's boxes under its heightfield

  dBodyID torso_ = nullptr;
  dGeomID torso_geom_ = nullptr;
  std::array<Leg, kLegs> legs_{};
  std::vector<dBodyID> bodies_;          // all bodies, torso first
  std::vector<BodyState> initial_state_;  // per body, the stance pose at rest

  // Contact surface for the current step size.
  double contact_erp_ = 0.2;
  double contact_cfm_ = 1e-5;
  std::vector<dContact> contact_scratch_;  // max_contacts entries, reused every pair
  std::array<bool, kLegs> foot_contact_{};
  int contact_count_ = 0;

  unsigned long rng_state_ = 0;  // this engine's QuickStep generator state
  bool diverged_ = false;
  double stance_height_ = 0.0;
};

}  // namespace quadevo
