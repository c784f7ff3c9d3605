// `quadevo simulate GENOME [--config FILE | --preset NAME] [--terrain SPEC]
//  [--robot FILE] [--seconds T] [--seed S] [--engine ode|mujoco] [--solver NAME]
//  [--coupling MODE] [--trace OUT.csv] [--diagnose]`: run one episode of the genome in ODE
// (or MuJoCo) and print its score as one JSON object
// (docs/model.md#episode-and-fitness). The world flags mean what they mean for
// every command (config/world_flags.hpp). The episode is simulate/simulate.hpp's,
// which the Python package's quadevo.simulate calls too.
#include <cstdint>
#include <iostream>
#include <memory>
#include <string>

#include <nlohmann/json.hpp>

#include "cli/commands.hpp"
#include "cli/world_options.hpp"
#include "config/world_flags.hpp"
#include "core/files.hpp"
#include "eval/episode.hpp"
#include "genome/json.hpp"
#include "simulate/simulate.hpp"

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
  bool diagnose = false;
  std::string config_file;  // a run's config.toml: replay in that run's world
  std::string preset;
};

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
  cmd->add_flag("--diagnose", opts->diagnose,
                "Add \"diagnostics\": per joint the share of samples at the torque and speed limits and near the "
                "stops, foot slip, and the tilt margin before a fall (docs/robot.md#slopes-can-this-robot-climb)");
  cmd->callback([opts, &status, cmd] {
    const SimulateOptions& o = *opts;
    WorldFlags flags;
    flags.config_file = o.config_file;
    flags.preset = o.preset;
    flags.terrain = given(cmd, "--terrain", o.terrain);
    flags.robot_file = given(cmd, "--robot", o.robot_file);
    flags.seconds = given(cmd, "--seconds", o.seconds);
    flags.seed = given(cmd, "--seed", o.seed);
    flags.solver = given(cmd, "--solver", o.solver);
    flags.coupling = given(cmd, "--coupling", o.coupling);
    flags.engine = given(cmd, "--engine", o.engine);
    const ResolvedWorld resolved = resolve_world(flags, "simulate");
    const Genome genome = load_genome_file(o.genome_file, resolved.limits);
    Trace trace;
    SimulateRequest request;
    request.config_file = o.config_file;
    request.diagnose = o.diagnose;
    request.trace = o.trace_file.empty() ? nullptr : &trace;
    const nlohmann::ordered_json out = simulate_genome(resolved, genome, request);
    if (!o.trace_file.empty()) write_file_atomic(o.trace_file, trace.to_csv());
    std::cout << out.dump() << "\n";
    status = 0;
  });
}

}  // namespace quadevo::cli
