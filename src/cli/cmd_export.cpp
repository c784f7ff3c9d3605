// `quadevo export GENOME --out FILE.h`: the evolved controller as one
// self-contained C99 header for a robot's own computer (docs/deploy.md).
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>

#include <nlohmann/json.hpp>

#include "cli/commands.hpp"
#include "cli/world_options.hpp"
#include "config/world_flags.hpp"
#include "core/files.hpp"
#include "deploy/export_c.hpp"
#include "genome/expand.hpp"
#include "genome/json.hpp"

namespace quadevo::cli {

namespace {

struct ExportCliOptions {
  std::string genome_file;
  std::string out;
  std::string config_file;
  std::string preset;
  std::string robot_file;
  std::string coupling;
  std::string name = "quadevo_gait";
};

}  // namespace

void add_export_command(CLI::App& app, int& status) {
  auto o = std::make_shared<ExportCliOptions>();
  CLI::App* cmd = app.add_subcommand(
      "export",
      "Write a genome's controller (oscillator, joint signals, joint mapping) as one self-contained C99 header\n"
      "for the robot's own computer: no allocation, no library; it gives the simulator's joint targets bit for bit\n"
      "(docs/deploy.md). Prints a JSON summary");
  cmd->add_option("genome", o->genome_file, "Genome JSON file (e.g. DIR/best.json)")->required();
  cmd->add_option("--out", o->out, "Output header, e.g. gait.h")->required();
  auto* config_opt = cmd->add_option("--config", o->config_file,
                                     "Run configuration TOML (e.g. DIR/config.toml): its oscillator constants and robot");
  cmd->add_option("--preset", o->preset, "Built-in configuration whose constants and robot to use")->excludes(config_opt);
  cmd->add_option("--robot", o->robot_file, "Robot TOML file for the stance and joint limits (default: the config's)");
  cmd->add_option("--coupling", o->coupling, "paper or inhibitory (default: the config's, else paper)");
  cmd->add_option("--name", o->name, "C identifier prefix of the header's functions and constants")->capture_default_str();
  cmd->callback([o, cmd, &status] {
    WorldFlags flags;
    flags.config_file = o->config_file;
    flags.preset = o->preset;
    flags.robot_file = given(cmd, "--robot", o->robot_file);
    flags.coupling = given(cmd, "--coupling", o->coupling);
    const ResolvedWorld resolved = resolve_world(flags, "export");
    const World& w = resolved.world;
    const std::string& world_source = resolved.source;
    const Network net = expand(load_genome_file(o->genome_file, resolved.limits));
    ExportOptions eo;
    eo.name = o->name;
    eo.provenance = "genome " + std::filesystem::path(o->genome_file).filename().string() + ", constants and robot from " +
                    world_source + " (robot \"" + w.robot.name + "\")";
    write_file_atomic(o->out, export_c_controller(net, w, eo));
    const NetworkCost cost = network_cost(net, w.cpg.substeps);
    nlohmann::ordered_json j;
    j["header"] = o->out;
    j["name"] = o->name;
    j["coupling"] = to_string(w.cpg.coupling);
    j["neurons"] = net.neuron_count();
    j["evolved_joints"] = net.evolved_joints;
    j["motor_synapses"] = net.motor_synapse_count();
    j["sensory_synapses"] = net.sensor_synapse_count();
    j["multiply_adds_per_step"] = cost.multiply_adds;
    j["control_dt"] = w.episode.control_dt;
    std::cout << j.dump() << "\n";
    status = 0;
  });
}

}  // namespace quadevo::cli
