#pragma once
// The constant model of one evaluation world: robot, terrain, episode,
// fitness and controller constants. Built once, shared read-only by every
// worker; all mutable state lives in an EpisodeRunner.
#include <cstdint>
#include <string>

#include "cpg/params.hpp"
#include "sim/engine.hpp"
#include "sim/robot.hpp"
#include "sim/terrain.hpp"

namespace quadevo {

struct EpisodeSettings {
  double seconds = 10.0;     // episode length (s): 1000 samples of 0.01 s (Section III-D)
  double control_dt = 0.01;  // control sample (s)
  int physics_substeps = 1;  // physics steps per control sample (1: 10 ms steps; docs/performance.md)
  double fall_height = 0.5;  // fall when the body's height above ground < fall_height * stance height
  double fall_tilt_deg = 60.0;  // fall when |pitch| or |roll| exceeds this (deg)
  std::uint64_t seed = 0;    // seeds the engine's solver randomness each reset
  PhysicsEngine engine = PhysicsEngine::kOde;  // ODE (the paper's) or MuJoCo (faster; docs/performance.md#mujoco)
  PhysicsSolver solver = PhysicsSolver::kDantzig;  // ODE only; direct LCP: robust gaits, no solver RNG (docs/performance.md)
  int quickstep_iterations = 20;                      // QuickStep solver iterations
  // MuJoCo's servo formulation (sim/engine.hpp): rotor, as every run so far;
  // joint has 16 fewer dofs (docs/performance.md#mujoco).
  MujocoServo mujoco_servo = MujocoServo::kRotor;

  // The reality gap, for robustness checks and robust evolution
  // (docs/deploy.md#robustness); all 0 = the ideal robot. They act on what
  // the controller sees and sends only: fall detection and fitness use the
  // true state.
  double sensor_noise_deg = 0.0;  // sigma of Gaussian noise on pitch and roll (deg), every sample
  double contact_error = 0.0;     // chance that a foot's contact reading is flipped, per foot and sample
  int control_delay_samples = 0;  // targets reach the servos this many samples late (stance before)

  // Samples in one episode: round(seconds / control_dt).
  int sample_count() const;
};

// Readings of eq. 9's "tilt oscillation ... that has absolute value"
// (docs/model.md#the-readings-of-eqs-9-and-10).
enum class TiltReading : int {
  kAngle = 0,        // mean of |pitch| + |roll| (deg): the default, as before
  kOscillation = 1,  // mean of |pitch - mean pitch| + |roll - mean roll| (deg)
  kRate = 2,         // mean of |d pitch/dt| + |d roll/dt| (deg/s), from the samples, at most kMaxTiltRate
};
// Readings of eq. 10's l(t): the forward x or the resultant of x and y.
enum class DistanceReading : int {
  kForward = 0,    // x, the walking direction: the default, as before
  kResultant = 1,  // sqrt(x^2 + y^2) of the displacement: any direction counts
};
constexpr double kMaxTiltRate = 400.0;  // deg/s, the rate reading's ceiling (a gait beyond it is falling)
const char* to_string(TiltReading reading);
const char* to_string(DistanceReading reading);
// Throw InputError "<where>: expected ..., got ..." for another text.
TiltReading parse_tilt_reading(const std::string& text, const std::string& where);
DistanceReading parse_distance_reading(const std::string& text, const std::string& where);

struct FitnessParams {
  double alpha1 = 0.75;     // weight of the tilt term, Table II
  double alpha2 = 0.25;     // weight of the remaining-distance term, Table II
  double upsilon = 50.0;    // Upsilon, the desired speed (cm/s), eq. 10
  double fall_penalty = 1000.0;       // added to a fallen episode's score (docs/model.md)
  double diverged_fitness = 1.0e9;    // score of a numerically diverged episode (the worst)
  TiltReading tilt = TiltReading::kAngle;
  DistanceReading distance = DistanceReading::kForward;
};

struct World {
  Robot robot;
  TerrainSpec terrain;
  EpisodeSettings episode;
  FitnessParams fitness;
  CpgParams cpg;
  JointMapParams joint_map;
};

// The engine settings an episode uses: physics step = control_dt / physics_substeps.
EngineSettings engine_settings(const EpisodeSettings& episode);

// The default world: the built-in robot on `terrain` with default settings.
World default_world(const TerrainSpec& terrain = TerrainSpec{});

// Check every setting (positive times, substeps, thresholds, the fitness
// ranking guarantee of docs/model.md, the robot); throws InputError naming
// `where` and the field.
void validate_world(const World& world, const std::string& where);

}  // namespace quadevo
