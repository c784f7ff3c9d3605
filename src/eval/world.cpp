#include "eval/world.hpp"

#include <cmath>

#include "core/error.hpp"
#include "core/files.hpp"
#include "eval/fitness.hpp"

namespace quadevo {

const char* to_string(TiltReading r) {
  return r == TiltReading::kOscillation ? "oscillation" : r == TiltReading::kRate ? "rate" : "angle";
}
const char* to_string(DistanceReading r) { return r == DistanceReading::kResultant ? "resultant" : "x"; }

TiltReading parse_tilt_reading(const std::string& text, const std::string& where) {
  if (text == "angle") return TiltReading::kAngle;
  if (text == "oscillation") return TiltReading::kOscillation;
  if (text == "rate") return TiltReading::kRate;
  throw_input_error(where, "", "\"angle\", \"oscillation\" or \"rate\"", "'" + text + "'");
}

DistanceReading parse_distance_reading(const std::string& text, const std::string& where) {
  if (text == "x") return DistanceReading::kForward;
  if (text == "resultant") return DistanceReading::kResultant;
  throw_input_error(where, "", "\"x\" or \"resultant\"", "'" + text + "'");
}

int EpisodeSettings::sample_count() const {
  return static_cast<int>(std::lround(seconds / control_dt));
}

EngineSettings engine_settings(const EpisodeSettings& e) {
  EngineSettings s;
  s.engine = e.engine;
  s.step_seconds = e.control_dt / e.physics_substeps;
  s.solver = e.solver;
  s.quickstep_iterations = e.quickstep_iterations;
  s.mujoco_servo = e.mujoco_servo;
  return s;
}

World default_world(const TerrainSpec& terrain) {
  World w;
  w.robot = default_robot();
  w.terrain = terrain;
  return w;
}

void validate_world(const World& w, const std::string& where) {
  const EpisodeSettings& e = w.episode;
  auto fail = [&](const std::string& field, const std::string& expected, double got) {
    throw_input_error(where, field, expected, format_double(got));
  };
  if (!(e.control_dt > 0.0 && e.control_dt <= 1.0)) fail("episode.control_dt", "a time in (0, 1] s", e.control_dt);
  if (!(e.seconds > 0.0 && e.seconds <= 3600.0)) fail("episode.seconds", "a time in (0, 3600] s", e.seconds);
  if (e.sample_count() < 1) fail("episode.seconds", "at least one control sample", e.seconds);
  if (!(e.sensor_noise_deg >= 0.0 && e.sensor_noise_deg <= 90.0))
    fail("episode.sensor_noise_deg", "an angle in [0, 90] deg", e.sensor_noise_deg);
  if (!(e.contact_error >= 0.0 && e.contact_error <= 1.0)) fail("episode.contact_error", "a probability in [0, 1]", e.contact_error);
  if (e.control_delay_samples < 0 || e.control_delay_samples > 100)
    fail("episode.control_delay_samples", "an integer in 0..100", e.control_delay_samples);
  if (e.physics_substeps < 1 || e.physics_substeps > 100) {
    fail("episode.physics_substeps", "an integer in 1..100", e.physics_substeps);
  }
  if (!(e.fall_height >= 0.0 && e.fall_height < 1.0)) fail("episode.fall_height", "a fraction in [0, 1)", e.fall_height);
  if (!(e.fall_tilt_deg > 0.0 && e.fall_tilt_deg <= 90.0)) {
    fail("episode.fall_tilt_deg", "an angle in (0, 90] deg", e.fall_tilt_deg);
  }
  if (e.quickstep_iterations < 1 || e.quickstep_iterations > 1000) {
    fail("episode.quickstep_iterations", "an integer in 1..1000", e.quickstep_iterations);
  }
  const FitnessParams& f = w.fitness;
  if (!(std::isfinite(f.alpha1) && f.alpha1 >= 0.0)) fail("fitness.alpha1", "a non-negative number", f.alpha1);
  if (!(std::isfinite(f.alpha2) && f.alpha2 >= 0.0)) fail("fitness.alpha2", "a non-negative number", f.alpha2);
  if (!std::isfinite(f.upsilon)) fail("fitness.upsilon", "a finite speed (cm/s)", f.upsilon);
  if (!(std::isfinite(f.fall_penalty) && f.fall_penalty > 0.0)) {
    fail("fitness.fall_penalty", "a positive number", f.fall_penalty);
  }
  if (!std::isfinite(f.diverged_fitness)) fail("fitness.diverged_fitness", "a finite number", f.diverged_fitness);
  if (const std::string why = check_fitness_params(f, e.fall_tilt_deg); !why.empty()) {
    throw_input_error(where, "fitness", why);
  }
  validate_robot(w.robot, where);
}

}  // namespace quadevo
