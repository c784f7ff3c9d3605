#pragma once
// The physics engine interface. An Engine is per-worker mutable state built
// from a const Robot and TerrainSpec; it knows nothing of oscillators or
// fitness. No engine library types appear here: ODE (sim/ode/, the paper's
// engine and the default) and MuJoCo (sim/mujoco/) sit behind it.
#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "body/legs.hpp"
#include "sim/robot.hpp"
#include "sim/terrain.hpp"

namespace quadevo {

enum class PhysicsSolver {
  kQuickStep,  // ODE dWorldQuickStep: iterative (PGS), fast, but gaits depend on its settings
  kDantzig,    // ODE dWorldStep: direct LCP; what episodes use (EpisodeSettings, docs/performance.md)
};
const char* to_string(PhysicsSolver solver);
// "quickstep" or "dantzig"; otherwise throws InputError "<where>: expected ...".
PhysicsSolver parse_solver(const std::string& text, const std::string& where);

enum class PhysicsEngine {
  kOde,     // ODE 0.16 (sim/ode/): the paper's engine; default
  kMuJoCo,  // MuJoCo 2.2 (sim/mujoco/): faster; the same robot, servos and terrains (docs/robot.md#mujoco)
};
const char* to_string(PhysicsEngine engine);
// "ode" or "mujoco"; otherwise throws InputError "<where>: expected ...".
PhysicsEngine parse_engine(const std::string& text, const std::string& where);

// How MuJoCo makes the servo, a velocity motor with at most max_torque
// (docs/robot.md#mujoco). Both are MuJoCo's bounded friction-loss
// constraint, driven to the commanded rate.
enum class MujocoServo {
  kRotor,  // a tendon (joint - rotor) to a free hinge of huge armature whose rate is the command: 16 more dofs
  kJoint,  // the joint's own friction loss, its reference acceleration shifted to the command: no more dofs
};
const char* to_string(MujocoServo servo);
// "rotor" or "joint"; otherwise throws InputError "<where>: expected ...".
MujocoServo parse_mujoco_servo(const std::string& text, const std::string& where);

// The raw engine's settings. These defaults serve engine-level tests and
// benchmarks; episodes take theirs from EpisodeSettings (engine_settings():
// Dantzig at 10 ms by default).
struct EngineSettings {
  PhysicsEngine engine = PhysicsEngine::kOde;
  double step_seconds = 0.005;  // one physics step (s)
  PhysicsSolver solver = PhysicsSolver::kQuickStep;  // ODE only
  int quickstep_iterations = 20;  // iterations of QuickStep's solver (ODE only)
  MujocoServo mujoco_servo = MujocoServo::kRotor;  // MuJoCo only
};

// What the robot's sensors and the logger see after the last step.
struct SensorReadings {
  // Tilt sensor (rad): pitch positive = nose (+x of the body) up; roll
  // positive = left side (+y of the body) up. yaw positive = counter-clockwise
  // seen from above. (Z-Y-X Euler angles of the body.)
  double pitch = 0.0, roll = 0.0, yaw = 0.0;
  std::array<double, 3> angular_velocity{};  // rad/s, body frame (x fwd, y left, z up)
  // Ground touch per leg (leg order of cpg/network.hpp): any contact between
  // that foot's geometry and the terrain in the last physics step.
  std::array<bool, kLegs> contact{};
  std::array<double, 3> position{};         // m, torso centre in the world
  std::array<double, 4> quaternion{};       // torso orientation (w, x, y, z)
  std::array<double, 3> linear_velocity{};  // m/s, torso centre, world frame
  double height_above_ground = 0.0;         // m, torso centre above the terrain below it
};

// A rigid body's shape in its own frame, for drawing (the 3D replay). Capsules
// lie along their body's local z axis.
struct BodyShape {
  enum Kind : int { kBox = 0, kCapsule = 1 };
  std::string name;                // "torso", "leg1.thigh", "leg1.shank", "leg1.foot", ...
  Kind kind = kBox;
  std::array<double, 3> size{};    // m; box: full extents (x, y, z); capsule: (radius, length of the cylinder, 0)
};

// Where a rigid body is: its frame's origin (the centre of mass) and orientation.
struct BodyPose {
  std::array<double, 3> position{};    // m, world
  std::array<double, 4> quaternion{};  // (w, x, y, z), body to world
};

// The divergence rule of Engine::diverged(), the same for every engine.
constexpr double kDivergedPosition = 1000.0;  // m from the origin
constexpr double kDivergedSpeed = 100.0;      // m/s
constexpr double kDivergedSpin = 1000.0;      // rad/s

class Engine {
 public:
  virtual ~Engine() = default;

  // Put the robot back into its stance pose at the start, at rest, and seed
  // any solver randomness with `seed`. After reset the same step sequence
  // gives bit-identical states. Also recovers an engine that diverged.
  virtual void reset(std::uint64_t seed) = 0;

  // Advance one physics step of EngineSettings::step_seconds with the servos
  // tracking `targets` (rad, leg-local; clamped into the joint limits). A
  // non-finite target marks the engine diverged and does not step.
  virtual void step(const JointAngles& targets) = 0;

  virtual void read_sensors(SensorReadings& out) const = 0;
  // Measured joint angles (rad, leg-local convention of cpg/joint_map.hpp).
  virtual void read_joint_angles(JointAngles& out) const = 0;
  // The magnitude of the torque (N*m) the joint applied about each axis in
  // the last physics step: what the servo spends against max_torque (0
  // before the first step). ODE: the joint's constraint torque about its
  // axis, the stop's included when a joint sits at its limit. MuJoCo: the
  // servo tendon's friction force alone (its joint limits are separate).
  // ODE measures only once asked: its first call reads 0 and switches the
  // measurement on from the next step (an observer asks at sample 0).
  virtual void read_servo_torques(JointAngles& out) const = 0;

  // True when the state went non-finite or absurd (|v| > 100 m/s, |w| >
  // 1000 rad/s, |x| > 1 km) or a target was non-finite. Stays true until reset.
  virtual bool diverged() const = 0;

  // Terrain height (m, world z) below world (x, y).
  virtual double ground_height(double x, double y) const = 0;

  // Height of the torso centre above the ground in the initial pose (m).
  virtual double stance_height() const = 0;

  virtual const EngineSettings& settings() const = 0;

  // Every rigid body, in a fixed order (torso first), for replays.
  virtual int body_count() const = 0;
  virtual std::vector<BodyShape> describe_bodies() const = 0;
  // Poses of all bodies now; `out` is resized to body_count() (no allocation
  // once it has that size).
  virtual void read_body_poses(std::vector<BodyPose>& out) const = 0;
};

// The engine that settings.engine names. Validates the robot; throws
// InputError on a bad robot or terrain.
std::unique_ptr<Engine> make_engine(const Robot& robot, const TerrainSpec& terrain, const EngineSettings& settings);

// The ODE engine (sim/ode/), whatever settings.engine says.
std::unique_ptr<Engine> make_ode_engine(const Robot& robot, const TerrainSpec& terrain,
                                        const EngineSettings& settings);

// The MuJoCo engine (sim/mujoco/), whatever settings.engine says; ignores
// settings.solver and quickstep_iterations.
std::unique_ptr<Engine> make_mujoco_engine(const Robot& robot, const TerrainSpec& terrain,
                                           const EngineSettings& settings);

}  // namespace quadevo
