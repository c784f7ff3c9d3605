// `quadevo simulate GENOME --terrain SPEC [--robot FILE] [--seconds T]
//  [--seed S] [--engine ode|mujoco] [--solver NAME] [--trace OUT.csv]`: run one
// episode of the genome in ODE (or MuJoCo) and print its score as one JSON object (docs/model.md#episode-and-fitness).
#include <cmath>
#include <cstdint>
#include <iostream>
#include <memory>
#include <string>

#include <nlohmann/json.hpp>

#include "bp/config.hpp"
#include "cli/commands.hpp"
#include "cli/genome_limits.hpp"
#include "core/error.hpp"
#include "core/files.hpp"
#include "eval/episode.hpp"
#include "eval/result_json.hpp"
#include "eval/world.hpp"
#include "genome/expand.hpp"
#include "genome/json.hpp"

namespace quadevo::cli {

namespace {

struct SimulateOptions {
  std::string genome_file;
  std::string terrain = "flat";
  std::string robot_file;  // empty = the built-in paper quadruped
  double seconds = 10.0;
  std::uint64_t seed = 0;
  std::string solver = "dantzig";
  std::string coupling = "paper";
  std::string engine = "ode";
  std::string trace_file;
  std::string config_file;  // a run's config.toml: replay in that run's world
  std::string preset;
  // Which flags were given, so they override a config's values.
  bool terrain_given = false, robot_given = false, seconds_given = false, seed_given = false, solver_given = false,
       coupling_given = false, engine_given = false;
};

// The one place where simulate's options become a World (a config file or
// preset, when added, starts from its World here instead of the default).
World simulate_world(const SimulateOptions& o) {
  const bool from_config = !o.config_file.empty() || !o.preset.empty();
  World w;
  if (from_config) {
    RunConfig c = o.config_file.empty() ? preset_config(o.preset) : load_config_file(o.config_file);
    if (o.terrain_given) c.terrain = o.terrain;
    if (o.robot_given) {
      c.robot_file = o.robot_file;
      c.embedded_robot.reset();
    }
    if (o.terrain_given || o.robot_given) resolve_world(c, "simulate");
    w = c.world;
  } else {
    w = default_world(parse_terrain(o.terrain, "--terrain"));
    if (!o.robot_file.empty()) w.robot = load_robot_file(o.robot_file);
  }
  if (!from_config || o.seconds_given) {
    if (!(o.seconds > 0.0 && o.seconds <= 3600.0)) {
      throw_input_error("--seconds", "", "a number of seconds in (0, 3600]", format_double(o.seconds));
    }
    w.episode.seconds = o.seconds;
  }
  if (!from_config || o.seed_given) w.episode.seed = o.seed;
  if (!from_config || o.solver_given) w.episode.solver = parse_solver(o.solver, "--solver");
  if (!from_config || o.coupling_given) w.cpg.coupling = parse_coupling(o.coupling, "--coupling");
  if (!from_config || o.engine_given) w.episode.engine = parse_engine(o.engine, "--engine");
  validate_world(w, "simulate");
  return w;
}

}  // namespace

void add_simulate_command(CLI::App& app, int& status) {
  auto opts = std::make_shared<SimulateOptions>();
  CLI::App* cmd = app.add_subcommand(
      "simulate",
      "Run one episode of a genome on the simulated quadruped (ODE or MuJoCo) and print its score as JSON:\n"
      "fitness, tilt (deg), remaining (cm/s), distance (m), fell, diverged, samples, sim_seconds");
  cmd->add_option("genome", opts->genome_file, "Genome JSON file")->required();
  auto* config_opt = cmd->add_option("--config", opts->config_file,
                                     "Run configuration TOML (e.g. DIR/config.toml): replay in that run's world");
  cmd->add_option("--preset", opts->preset, "Built-in configuration whose world to use")->excludes(config_opt);
  cmd->add_option("--terrain", opts->terrain,
                  "Terrain: '+'-joined flat, slope:DEG, rough[:height=M,spacing=M,seed=N], friction=MU")
      ->capture_default_str();
  cmd->add_option("--robot", opts->robot_file, "Robot TOML file (default: the built-in paper quadruped)");
  cmd->add_option("--seconds", opts->seconds, "Episode length (s)")->capture_default_str();
  cmd->add_option("--seed", opts->seed, "Seed of the physics solver's randomness")->capture_default_str();
  cmd->add_option("--engine", opts->engine, "Physics engine: ode (the paper's) or mujoco")->capture_default_str();
  cmd->add_option("--solver", opts->solver, "ODE's solver: quickstep or dantzig (ode only)")->capture_default_str();
  cmd->add_option("--coupling", opts->coupling,
                  "J in eq. 1: paper (w*J) or inhibitory (w; J only in eq. 4), as the genome was evolved with")
      ->capture_default_str();
  cmd->add_option("--trace", opts->trace_file, "Write a per-sample CSV trace to this file");
  cmd->callback([opts, &status, cmd] {
    opts->coupling_given = cmd->count("--coupling") > 0;
    opts->terrain_given = cmd->count("--terrain") > 0;
    opts->robot_given = cmd->count("--robot") > 0;
    opts->seconds_given = cmd->count("--seconds") > 0;
    opts->seed_given = cmd->count("--seed") > 0;
    opts->solver_given = cmd->count("--solver") > 0;
    opts->engine_given = cmd->count("--engine") > 0;
    const World world = simulate_world(*opts);
    const Network net = expand(load_genome_file(opts->genome_file, genome_limits_for(opts->config_file)));
    EpisodeRunner runner(world);
    Trace trace;
    const EpisodeResult result = runner.run(net, opts->trace_file.empty() ? nullptr : &trace);
    if (!opts->trace_file.empty()) write_file_atomic(opts->trace_file, trace.to_csv());
    std::cout << episode_result_json(result).dump() << "\n";
    status = 0;
  });
}

}  // namespace quadevo::cli
