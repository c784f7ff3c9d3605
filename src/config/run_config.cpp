#include "config/run_config.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <map>
#include <set>
#include <sstream>

#include <toml++/toml.h>

#include "config/controller_settings.hpp"
#include "core/error.hpp"
#include "core/files.hpp"
#include "core/toml_fields.hpp"
#include "core/toml_text.hpp"
#include "eval/fitness.hpp"

namespace quadevo {

namespace {

// The enum keys: parse(text, where) throws InputError naming `where`.
PhysicsSolver parse_solver_field(const std::string& t, const std::string& w) { return parse_solver(t, w); }
CouplingMode parse_coupling_field(const std::string& t, const std::string& w) { return parse_coupling(t, w); }
MujocoServo parse_mujoco_servo_field(const std::string& t, const std::string& w) { return parse_mujoco_servo(t, w); }
PhysicsEngine parse_engine_field(const std::string& t, const std::string& w) { return parse_engine(t, w); }
TiltReading parse_tilt_reading_field(const std::string& t, const std::string& w) { return parse_tilt_reading(t, w); }
DistanceReading parse_distance_reading_field(const std::string& t, const std::string& w) {
  return parse_distance_reading(t, w);
}
TrialAggregate parse_aggregate_field(const std::string& t, const std::string& w) { return parse_trial_aggregate(t, w); }
template <class E>
std::string name_of(E e) {
  return to_string(e);
}

// Every key of the file, in one place: the reader and the writer both walk
// this list, so they cannot disagree.
template <class V>
void visit_config(RunConfig& c, V& v) {
  v.section("", "");
  v.u64("seed", c.seed, "master random seed: every random stream derives from it");
  v.integer("workers", c.workers, 0, 1024, "evaluation worker processes; 0 = one per core");

  v.section("bp", "Bacterial Programming, Table II");
  v.integer("individuals", c.bp.individuals, 2, 100000, "N_ind, bacteria in the population");
  v.integer("generations", c.bp.generations, 0, 100000, "N_gen");
  v.integer("clones", c.bp.clones, 1, 1000, "N_clones per bacterial mutation step");
  v.integer("infections", c.bp.infections, 0, 100000, "N_inf gene transfers per generation");
  v.boolean("phenotype_cache", c.bp.phenotype_cache,
            "reuse the score of a genome whose phenotype was simulated before (exact: the same run either way)");
  v.choice("algorithm", c.bp.algorithm, {"bacterial", "cmaes", "ga", "random"},
           "the optimiser (docs/optimisers.md), bacterial being the paper's");
  v.integer("budget", c.bp.budget, 0, 1000000000,
            "stop after the last whole generation within this many episodes requested; 0 = no budget");
  v.string("seed_genome", c.bp.seed_genome,
           "genome file generation 0 starts from (itself, and mutants of it); empty = random genomes");
  v.string("structure", c.bp.structure,
           "empty = evolve the structure; \"paper\" (hip-x and knee, a + and a - neuron each) or a genome file: BP keeps its joints, neurons and operators and evolves the synapses alone");
  v.choice("parsimony", c.bp.parsimony, {"none", "lexicographic"},
           "none, or lexicographic: candidates whose fitness falls in the same bucket of width parsimony_epsilon rank by active neurons, fewer first");
  v.real("parsimony_epsilon", c.bp.parsimony_epsilon, 0.0, 1e6,
         "bucket width of bp.parsimony (fitness units; 0 = only equal fitness ranks by neurons)");
  v.choice("mutation", c.bp.mutation, {"redraw", "perturb"},
           "what bacterial mutation does to a neuron node: redraw (the paper's: its synapses drawn anew) or perturb (each of its synapse weights moved by a Gaussian step of mutation_sigma, the same synapses kept)");
  v.real("mutation_sigma", c.bp.mutation_sigma, 1e-6, 1.0,
         "sigma of bp.mutation = \"perturb\", as a fraction of the weight's range (p_max - p_min, or the sensory range)");

  v.section("ga", "the genetic algorithm, bp.algorithm = \"ga\"");
  v.integer("tournament", c.ga.tournament, 1, 1000, "tournament size of parent selection");
  v.integer("elite", c.ga.elite, 0, 100000, "best individuals kept unchanged into the next generation");
  v.real("crossover", c.ga.crossover, 0.0, 1.0, "chance a child gets a subtree of a second parent");
  v.real("mutation", c.ga.mutation, 0.0, 1.0, "chance a child has one node mutated");

  v.section("cmaes", "CMA-ES on a fixed structure, bp.algorithm = \"cmaes\" (pagmo2)");
  v.real("sigma0", c.cmaes.sigma0, 1e-6, 1.0, "initial step size, as a fraction of each weight's range");
  v.string("structure", c.cmaes.structure,
           "\"paper\" (hip-x and knee, a + and a - neuron each) or a genome file whose joints, neurons and operators are kept");

  v.section("genome", "the search space");
  v.integer("joints_min", c.limits.joints_min, 1, 4, "N_joint_min");
  v.integer("joints_max", c.limits.joints_max, 1, 4, "N_joint_max (4 evolves the ankle)");
  v.integer("neurons_min", c.limits.neurons_min, 1, 8, "N_neuron_min per joint");
  v.integer("neurons_max", c.limits.neurons_max, 1, 8, "N_neuron_max per joint");
  v.real("weight_min", c.limits.weight_min, -100.0, 100.0, "p_min, motor synapse weight");
  v.real("weight_max", c.limits.weight_max, -100.0, 100.0, "p_max, motor synapse weight");
  v.real("sensor_min", c.limits.sensor_min, -100.0, 100.0, "lowest sensory synapse weight");
  v.real("sensor_max", c.limits.sensor_max, -100.0, 100.0, "highest sensory synapse weight");
  v.real("motor_density", c.limits.motor_density, 0.0, 1.0, "chance a possible motor synapse exists in a random neuron");
  v.real("sensor_density", c.limits.sensor_density, 0.0, 1.0, "chance a sensory synapse exists in a random neuron");

  v.section("cpg", "Matsuoka oscillator, eqs. 1-4");
  v.real("tau", c.world.cpg.tau, 1e-4, 100.0, "time constant of u (s)");
  v.real("tau_adapt", c.world.cpg.tau_adapt, 1e-4, 100.0, "time constant of v, tau' (s)");
  v.real("b", c.world.cpg.b, 0.0, 100.0, "adaptation rate");
  v.real("u0", c.world.cpg.u0, 0.0, 100.0, "tonic input");
  v.real("tau_f", c.world.cpg.tau_f, 1e-3, 100.0, "frequency factor");
  v.integer("substeps", c.world.cpg.substeps, 1, 1000, "RK4 steps per control sample");
  v.named("coupling", c.world.cpg.coupling, parse_coupling_field, name_of<CouplingMode>,
             "J in eq. 1: paper (as written, w*J: a J=-1 source excites) or inhibitory (w alone; J only in eq. 4)");
  v.real("joint_gain", c.world.joint_map.gain, -10.0, 10.0, "joint angle per unit Theta (rad)");
  v.real("hip_y_fallback_gain", c.world.joint_map.hip_y_fallback_gain, -10.0, 10.0,
         "scale of eq. 5's left-right hip difference");

  v.section("world", "robot and ground");
  v.string("robot", c.robot_file, "robot description TOML; empty = built-in paper quadruped");
  v.string("terrain", c.terrain, "terrain spec, e.g. flat, rough+slope:14+friction=0.5");

  v.section("episode", "one evaluation, Section III-D");
  v.real("seconds", c.world.episode.seconds, 0.01, 3600.0, "episode length (s)");
  v.real("control_dt", c.world.episode.control_dt, 1e-4, 1.0, "control sample (s)");
  v.integer("physics_substeps", c.world.episode.physics_substeps, 1, 100, "physics steps per sample");
  v.real("fall_height", c.world.episode.fall_height, 0.0, 0.99, "fall below this fraction of the stance height");
  v.real("fall_tilt_deg", c.world.episode.fall_tilt_deg, 1.0, 90.0, "fall beyond this |pitch| or |roll| (deg)");
  v.u64("seed", c.world.episode.seed, "seed of the physics solver's randomness");
  v.named("engine", c.world.episode.engine, parse_engine_field, name_of<PhysicsEngine>, "physics engine: ode (the paper's) or mujoco (faster)");
  v.named("solver", c.world.episode.solver, parse_solver_field, name_of<PhysicsSolver>, "ODE's solver (ode only): quickstep (fast) or dantzig (direct LCP)");
  v.integer("quickstep_iterations", c.world.episode.quickstep_iterations, 1, 1000, "iterations of QuickStep");
  v.named("mujoco_servo", c.world.episode.mujoco_servo, parse_mujoco_servo_field, name_of<MujocoServo>,
          "MuJoCo's servo: rotor (a tendon to a driven rotor, as every run so far) or joint (the joint's own friction loss, 16 fewer dofs)");
  v.real("sensor_noise_deg", c.world.episode.sensor_noise_deg, 0.0, 90.0,
         "reality gap: sigma of Gaussian noise on the pitch and roll the controller reads (deg)");
  v.real("contact_error", c.world.episode.contact_error, 0.0, 1.0,
         "reality gap: chance a foot contact reading is flipped, per foot and sample");
  v.integer("control_delay_samples", c.world.episode.control_delay_samples, 0, 100,
            "reality gap: samples between computing targets and the servos getting them");
  v.named("aggregate", c.trials.aggregate, parse_aggregate_field, name_of<TrialAggregate>,
          "with [trials]: how a candidate's trials make its score: mean (of their f) or worst (the largest f)");
  v.boolean("racing", c.trials.racing,
            "with [trials] and aggregate = worst: a clone's trials stop once it cannot beat its original (exact: the same run)");

  v.section("trials", "score each candidate on perturbed copies of the world (docs/deploy.md#trials); none by default");
  TrialsParams& t = c.trials;
  v.strings("worlds", t.worlds,
            "explicit trial worlds, e.g. \"engine=mujoco,friction=0.5\" (keys engine, torso_mass, servo_torque, servo_gain, "
            "friction, delay, tilt_noise, contact_error, terrain_seed; \"nominal\" for the run's own)");
  v.integer("count", t.count, 0, 1000, "K worlds more, drawn from the ranges below (after the explicit ones)");
  v.real("torso_mass_min", t.torso_mass.min, 0.01, 100.0, "scale of the torso's mass, lowest drawn");
  v.real("torso_mass_max", t.torso_mass.max, 0.01, 100.0, "scale of the torso's mass, highest drawn");
  v.real("servo_torque_min", t.servo_torque.min, 0.01, 100.0, "scale of the servos' torque limit, lowest drawn");
  v.real("servo_torque_max", t.servo_torque.max, 0.01, 100.0, "scale of the servos' torque limit, highest drawn");
  v.real("servo_gain_min", t.servo_gain.min, 0.01, 100.0, "scale of the servos' gain, lowest drawn");
  v.real("servo_gain_max", t.servo_gain.max, 0.01, 100.0, "scale of the servos' gain, highest drawn");
  v.real("friction_min", t.friction.min, 0.01, 100.0, "scale of the ground's friction, lowest drawn");
  v.real("friction_max", t.friction.max, 0.01, 100.0, "scale of the ground's friction, highest drawn");
  v.integer("delay_min", t.delay_min, 0, 100, "control samples added to the delay, fewest drawn");
  v.integer("delay_max", t.delay_max, 0, 100, "control samples added to the delay, most drawn");
  v.real("tilt_noise_min", t.tilt_noise.min, 0.0, 90.0, "sigma added to the pitch and roll noise (deg), lowest drawn");
  v.real("tilt_noise_max", t.tilt_noise.max, 0.0, 90.0, "sigma added to the pitch and roll noise (deg), highest drawn");
  v.real("contact_error_min", t.contact_error.min, 0.0, 1.0, "chance added to a flipped contact reading, lowest drawn");
  v.real("contact_error_max", t.contact_error.max, 0.0, 1.0, "chance added to a flipped contact reading, highest drawn");
  v.strings("engines", t.engines, "drawn world k runs in engines[k % n] (ode, mujoco); empty = the run's engine");
  v.strings("terrain_seeds", t.terrain_seeds, "drawn world k's rough ground has terrain_seeds[k % n] (whole numbers as strings); empty = the run's");

  v.section("fitness", "eqs. 9-11, lower is better");
  v.real("alpha1", c.world.fitness.alpha1, 0.0, 1e6, "weight of the tilt (deg)");
  v.real("alpha2", c.world.fitness.alpha2, 0.0, 1e6, "weight of the remaining term (cm/s)");
  v.real("upsilon", c.world.fitness.upsilon, -1e6, 1e6, "Upsilon, desired speed (cm/s)");
  v.real("fall_penalty", c.world.fitness.fall_penalty, 1e-3, 1e12, "added to a fallen gait's score");
  v.named("tilt", c.world.fitness.tilt, parse_tilt_reading_field, name_of<TiltReading>,
                 "eq. 9's reading: angle (mean |pitch|+|roll|), oscillation (about their means) or rate (deg/s)");
  v.named("distance", c.world.fitness.distance, parse_distance_reading_field, name_of<DistanceReading>,
                     "eq. 10's l(t): x (forward) or resultant (of x and y, any direction)");

  v.section("adapt", "score each candidate as an entry of a controller library, in the adaptive loop (docs/adaptive.md#evolving-an-entry-in-the-loop)");
  AdaptEpisodeParams& a = c.adapt;
  v.string("library", a.library, "controller library JSON (quadevo library add); empty = plain episodes, the genome alone");
  v.string("entry", a.entry, "the candidate's label in the library, e.g. \"slope:20\" (replaces that entry, or is added)");
  v.strings("extra_terrains", a.extra_terrains,
            "more terrain specs the candidate also walks after world.terrain; it scores the mean of the episodes");
  v.choice("score", a.score, {"mean", "crossed"},
           "how the episodes score: mean (their mean fitness) or crossed (courses not crossed first, then the mean; every terrain a course)");
  visit_controller_settings(a.estimator, a.switching, v);  // config/controller_settings.hpp
  visit_removed_controller_keys(v, a.removed_keys_set);
}


void check_cross_fields(const RunConfig& c, const std::string& file) {
  if (!c.bp.seed_genome.empty() && c.bp.algorithm == "cmaes")
    throw_input_error(file, "bp.seed_genome", "empty with bp.algorithm = \"cmaes\" (CMA-ES starts from cmaes.structure)",
                      "\"" + c.bp.seed_genome + "\"");
  if (!c.bp.structure.empty() && c.bp.algorithm != "bacterial")
    throw_input_error(file, "bp.structure", "empty with bp.algorithm = \"" + c.bp.algorithm +
                      "\" (CMA-ES takes its structure from cmaes.structure)", "\"" + c.bp.structure + "\"");
  if (!c.bp.structure.empty() && !c.bp.seed_genome.empty())
    throw_input_error(file, "bp.structure", "empty with bp.seed_genome (a seed genome brings its own structure)",
                      "\"" + c.bp.structure + "\"");
  if (c.bp.parsimony != "none" && c.bp.algorithm != "bacterial")
    throw_input_error(file, "bp.parsimony", "\"none\" with bp.algorithm = \"" + c.bp.algorithm +
                      "\" (parsimony orders Bacterial Programming's candidates)", "\"" + c.bp.parsimony + "\"");
  if (c.bp.mutation != "redraw" && c.bp.algorithm != "bacterial")
    throw_input_error(file, "bp.mutation", "\"redraw\" with bp.algorithm = \"" + c.bp.algorithm +
                      "\" (it is bacterial mutation's)", "\"" + c.bp.mutation + "\"");
  if (c.bp.budget > 0 && c.bp.budget < c.bp.individuals)
    throw_input_error(file, "bp.budget", "0 (none) or at least bp.individuals (" + std::to_string(c.bp.individuals) +
                      "), the episodes of generation 0", std::to_string(c.bp.budget));
  if (c.limits.joints_min > c.limits.joints_max)
    throw_input_error(file, "genome.joints_max", "at least genome.joints_min (" + std::to_string(c.limits.joints_min) + ")",
                      std::to_string(c.limits.joints_max));
  if (c.limits.neurons_min > c.limits.neurons_max)
    throw_input_error(file, "genome.neurons_max", "at least genome.neurons_min (" + std::to_string(c.limits.neurons_min) + ")",
                      std::to_string(c.limits.neurons_max));
  if (c.limits.weight_min > c.limits.weight_max)
    throw_input_error(file, "genome.weight_max", "at least genome.weight_min", format_double(c.limits.weight_max));
  if (c.limits.sensor_min > c.limits.sensor_max)
    throw_input_error(file, "genome.sensor_max", "at least genome.sensor_min", format_double(c.limits.sensor_max));
  const TrialsParams& t = c.trials;
  const std::pair<const char*, TrialRange> ranges[] = {{"torso_mass", t.torso_mass}, {"servo_torque", t.servo_torque},
                                                       {"servo_gain", t.servo_gain}, {"friction", t.friction},
                                                       {"tilt_noise", t.tilt_noise}, {"contact_error", t.contact_error}};
  for (const auto& [name, r] : ranges)
    if (r.min > r.max)
      throw_input_error(file, std::string("trials.") + name + "_max",
                        std::string("at least trials.") + name + "_min (" + format_double(r.min) + "): a range upside down",
                        format_double(r.max));
  if (t.delay_min > t.delay_max)
    throw_input_error(file, "trials.delay_max",
                      "at least trials.delay_min (" + std::to_string(t.delay_min) + "): a range upside down",
                      std::to_string(t.delay_max));
  const bool ranges_set = !t.engines.empty() || !t.terrain_seeds.empty() || t.delay_max > 0 ||
                          std::any_of(std::begin(ranges), std::end(ranges), [](const auto& nr) {
                            const bool scale = nr.second.max != 1.0 || nr.second.min != 1.0;
                            const bool additive = nr.second.max != 0.0 || nr.second.min != 0.0;
                            return std::string(nr.first) == "tilt_noise" || std::string(nr.first) == "contact_error" ? additive : scale;
                          });
  if (ranges_set && t.count == 0)
    throw_input_error(file, "trials.count", "K >= 1, the worlds to draw from the trials ranges that are set", "0");
  if (t.active()) {
    trial_worlds(t, c.seed, file);  // every spec, engine and seed checked here
    if (!c.adapt.library.empty())
      throw_input_error(file, "trials", "no [trials] with adapt.library (an adaptive-loop episode already spans its terrains)",
                        std::to_string(t.worlds.size() + static_cast<std::size_t>(t.count)) + " trial worlds");
  }
  const AdaptEpisodeParams& a = c.adapt;
  if (!a.library.empty()) check_removed_adapt_keys(a, file);
  if (a.estimator.slope_exit_deg > a.estimator.slope_enter_deg)
    throw_input_error(file, "adapt.slope_exit_deg", "at most adapt.slope_enter_deg (" + format_double(a.estimator.slope_enter_deg) + ")",
                      format_double(a.estimator.slope_exit_deg));
  if (a.switching.crest_to_gentler_slope && !a.switching.hold_steeper_slope)
    throw_input_error(file, "adapt.crest_to_gentler_slope",
                      "false without adapt.hold_steeper_slope (it changes where the hold gives way)", "true");
  if (a.switching.crest_hold_seconds > 0.0 && !a.switching.hold_steeper_slope)
    throw_input_error(file, "adapt.crest_hold_seconds", "0 without adapt.hold_steeper_slope (the hold it ends)",
                      format_double(a.switching.crest_hold_seconds));
  if (a.switching.stand_on_pitch_deg > 0.0 && !(a.switching.stand_before_steeper_seconds > 0.0))
    throw_input_error(file, "adapt.stand_on_pitch_deg",
                      "0 without adapt.stand_before_steeper_seconds (the stance it starts)",
                      format_double(a.switching.stand_on_pitch_deg));
  if (a.estimator.rough_exit_factor > a.estimator.rough_enter_factor)
    throw_input_error(file, "adapt.rough_exit_factor",
                      "at most adapt.rough_enter_factor (" + format_double(a.estimator.rough_enter_factor) + ")",
                      format_double(a.estimator.rough_exit_factor));
  if (!a.library.empty()) {
    if (a.entry.empty())
      throw_input_error(file, "adapt.entry", "the candidate's label with adapt.library, e.g. \"slope:20\"", "\"\"");
    if (is_course(parse_terrain(a.entry, file + ": adapt.entry")))
      throw_input_error(file, "adapt.entry", "a terrain spec without a course (a library label)", "\"" + a.entry + "\"");
  }
  if (!a.extra_terrains.empty() && a.library.empty())
    throw_input_error(file, "adapt.extra_terrains", "empty without adapt.library (they are worlds of the adaptive loop)",
                      std::to_string(a.extra_terrains.size()) + " terrains");
  const bool crossed = a.score == "crossed";
  for (std::size_t i = 0; i < a.extra_terrains.size(); ++i) {
    const std::string key = "adapt.extra_terrains[" + std::to_string(i) + "]";
    if (parse_terrain(a.extra_terrains[i], file + ": " + key).course.size() < 2 && crossed)
      throw_input_error(file, key, "a course of at least two segments with adapt.score = \"crossed\"",
                        "\"" + a.extra_terrains[i] + "\"");
  }
  if (crossed) {
    if (a.library.empty())
      throw_input_error(file, "adapt.score", "\"mean\" without adapt.library (\"crossed\" scores the adaptive loop's courses)",
                        "\"crossed\"");
    if (parse_terrain(c.terrain, file + ": world.terrain").course.size() < 2)
      throw_input_error(file, "adapt.score",
                        "\"mean\" unless world.terrain is a course of at least two segments (\"crossed\" needs a last segment to reach)",
                        "\"crossed\" with world.terrain \"" + c.terrain + "\"");
    const double worst = crossed_score_ceiling(c.world.fitness, c.world.episode.fall_tilt_deg, 1 + a.extra_terrains.size());
    if (!(c.world.fitness.diverged_fitness > worst))
      throw_input_error(file, "adapt.score",
                        "\"mean\", or fewer terrains: with \"crossed\" a kept score can reach " + format_double(worst) +
                            ", not below the diverged score",
                        "\"crossed\"");
  }
  if (c.world.episode.seconds < c.world.episode.control_dt)
    throw_input_error(file, "episode.seconds", "at least one control sample (episode.control_dt)",
                      format_double(c.world.episode.seconds));
}

}  // namespace

void resolve_robot_and_terrain(RunConfig& c, const std::string& source_name) {
  std::error_code ec;
  if (!c.embedded_robot && !c.robot_file.empty() && !std::filesystem::is_regular_file(c.robot_file, ec))
    throw_input_error(source_name, "world.robot", "a robot file (docs/robot.md)", "\"" + c.robot_file + "\" (no such file)");
  c.world.robot = c.embedded_robot ? *c.embedded_robot
                                   : c.robot_file.empty() ? default_robot() : load_robot_file(c.robot_file);
  c.world.terrain = parse_terrain(c.terrain, source_name + ": world.terrain");
}

RunConfig parse_config(const std::string& text, const std::string& source_name) {
  toml::table root = parse_toml(text, source_name);
  RunConfig c;
  // [robot]: an embedded robot (a run's config.toml). Its keys are the robot
  // file's (docs/robot.md), checked by the robot's own reader.
  if (const toml::node* robot = root.get("robot")) {
    if (!robot->is_table())
      throw_input_error(source_name, "robot", "a table [robot] (an embedded robot, docs/robot.md)", describe_toml_node(*robot));
    std::ostringstream robot_text;
    robot_text << *robot->as_table();
    c.embedded_robot = parse_robot_toml(robot_text.str(), source_name + ": robot");
    root.erase("robot");
  }
  TomlFieldReader reader(root, source_name, "docs/config.md");
  visit_config(c, reader);
  reader.finish();
  check_cross_fields(c, source_name);
  resolve_robot_and_terrain(c, source_name);
  validate_world(c.world, source_name);
  return c;
}

RunConfig load_config_file(const std::string& path) { return parse_config(read_file(path), path); }

void apply_config_overrides(RunConfig& c, const toml::table& overrides, const std::string& source_name) {
  if (overrides.contains("robot"))
    throw_input_error(source_name, "robot", "config keys to override (a robot goes in world.robot)", "a [robot] table");
  TomlFieldReader reader(overrides, source_name, "docs/config.md");
  visit_config(c, reader);
  reader.finish();
  check_cross_fields(c, source_name);
  resolve_robot_and_terrain(c, source_name);
  validate_world(c.world, source_name);
}

std::string config_to_toml(const RunConfig& config) {
  RunConfig copy = config;
  TomlFieldWriter w(true);
  visit_config(copy, w);
  std::string out = "# quadevo run configuration (docs/config.md)\n" + w.str();
  if (config.embedded_robot) {
    // The robot file's text with its tables moved under [robot].
    out += "\n[robot]  # the robot this run was made with (docs/robot.md); it overrides world.robot\n";
    std::istringstream in(robot_to_toml(*config.embedded_robot));
    for (std::string line; std::getline(in, line);) {
      if (!line.empty() && line[0] == '[') line = "[robot." + line.substr(1);
      out += line + "\n";
    }
  }
  return out;
}

std::vector<std::string> preset_names() {
  return {"paper-flat", "paper-rough", "paper-slope-5", "paper-slope-14", "paper-slope-20", "quick"};
}

RunConfig preset_config(const std::string& name) {
  RunConfig c;  // Table II defaults
  if (name == "paper-flat") {
    c.terrain = "flat";
  } else if (name == "paper-rough") {
    c.terrain = "rough";
  } else if (name == "paper-slope-5") {
    c.terrain = "rough+slope:5";
  } else if (name == "paper-slope-14") {
    c.terrain = "rough+slope:14";
  } else if (name == "paper-slope-20") {
    c.terrain = "rough+slope:20";
  } else if (name == "quick") {
    // Small enough for about 3 minutes on 2 cores (docs/results.md).
    c.terrain = "flat";
    c.bp.individuals = 10;
    c.bp.generations = 8;
    c.bp.clones = 5;
    c.bp.infections = 5;
    c.limits.joints_max = 2;
    c.limits.neurons_max = 2;
  } else {
    std::string names;
    for (const auto& n : preset_names()) names += (names.empty() ? "" : ", ") + n;
    throw_input_error("--preset", "", "one of " + names, name);
  }
  resolve_robot_and_terrain(c, "preset " + name);
  return c;
}

}  // namespace quadevo
