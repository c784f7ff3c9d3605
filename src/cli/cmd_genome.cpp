// quadevo genome random|check: create a random genome, or validate a genome
// file (against a run's limits with --config) and report its size and cost
// (docs/formats.md, docs/model.md).
#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <iostream>
#include <memory>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "cli/commands.hpp"
#include "config/world_flags.hpp"
#include "core/error.hpp"
#include "core/version.hpp"
#include "cpg/network.hpp"
#include "cpg/params.hpp"
#include "genome/expand.hpp"
#include "genome/json.hpp"
#include "genome/ops.hpp"

namespace quadevo::cli {

namespace {

struct GenomeRandomConfig {
  std::uint64_t seed = 0;
  int joints = 0;             // 0: drawn within the limits
  int neurons_per_joint = 0;  // 0: drawn per joint within the limits
};

struct GenomeCheckConfig {
  std::string file;
  std::string config_file;  // a run's config.toml: its genome limits and oscillator substeps
};

void check_flag_range(const char* flag, int value, int lo, int hi) {
  if (value < lo || value > hi)
    throw_input_error("command line", flag, std::to_string(lo) + ".." + std::to_string(hi), std::to_string(value));
}

nlohmann::json limits_to_json(const GenomeLimits& l) {
  return {{"joints_min", l.joints_min},         {"joints_max", l.joints_max},
          {"neurons_min", l.neurons_min},       {"neurons_max", l.neurons_max},
          {"weight_min", l.weight_min},         {"weight_max", l.weight_max},
          {"sensor_min", l.sensor_min},         {"sensor_max", l.sensor_max},
          {"motor_density", l.motor_density}, {"sensor_density", l.sensor_density}};
}

// Default (Table II) limits; --joints may ask for up to 4, widening joints_max.
void run_random(const GenomeRandomConfig& cfg, bool joints_given, bool neurons_given) {
  GenomeLimits limits;
  std::optional<int> joints, neurons;
  if (joints_given) {
    check_flag_range("--joints", cfg.joints, limits.joints_min, kMaxEvolvedJoints);
    limits.joints_max = std::max(limits.joints_max, cfg.joints);
    joints = cfg.joints;
  }
  if (neurons_given) {
    check_flag_range("--neurons-per-joint", cfg.neurons_per_joint, limits.neurons_min, limits.neurons_max);
    neurons = cfg.neurons_per_joint;
  }
  Rng rng(cfg.seed);
  const Genome g = random_genome(rng, limits, joints, neurons);
  const nlohmann::json meta = {{"created_by", std::string("quadevo ") + kVersion + " genome random"},
                               {"seed", cfg.seed},
                               {"joints", joints ? nlohmann::json(*joints) : nlohmann::json()},
                               {"neurons_per_joint", neurons ? nlohmann::json(*neurons) : nlohmann::json()},
                               {"limits", limits_to_json(limits)}};
  std::cout << genome_to_text(g, meta);
}

void run_check(const GenomeCheckConfig& cfg) {
  WorldFlags flags;
  flags.config_file = cfg.config_file;
  const ResolvedWorld resolved = resolve_world(flags, "genome check");
  const Genome g = load_genome_file(cfg.file, resolved.limits);
  const Network net = expand(g);
  const int substeps = resolved.world.cpg.substeps;
  const NetworkCost cost = network_cost(net, substeps);
  const NetworkCost conventional = conventional_cost(substeps);

  std::string joint_names;
  for (int j = 0; j < g.joint_count(); ++j) {
    if (j) joint_names += ", ";
    joint_names += phys_joint_name(kEvolvedToPhys[static_cast<std::size_t>(j)]);
  }
  const double ratio = static_cast<double>(cost.multiply_adds) / static_cast<double>(conventional.multiply_adds);
  char ratio_text[64];
  std::snprintf(ratio_text, sizeof ratio_text, "%.3f (%.1f %% of the conventional CPG)", ratio, 100.0 * ratio);

  std::cout << cfg.file << ": valid genome\n"
            << "joints per leg:        " << g.joint_count() << " (" << joint_names << ")\n"
            << "neurons per joint:     " << g.neurons_per_joint_text() << "\n"
            << "neurons per leg:       " << g.neurons_per_leg() << "\n"
            << "total neurons:         " << net.neuron_count() << " (4 legs)\n"
            << "motor synapses:        " << net.motor_synapse_count() / kLegs << " per leg, "
            << net.motor_synapse_count() << " in all\n"
            << "sensory synapses:      " << net.sensor_synapse_count() / kLegs << " per leg, "
            << net.sensor_synapse_count() << " in all\n"
            << "multiply-adds/step:    " << cost.multiply_adds << " (RK4, " << substeps
            << " substeps per 0.01 s control step)\n"
            << "conventional CPG:      " << conventional.multiply_adds << " multiply-adds/step ("
            << conventional.neurons << " neurons, 2 per joint on all 16 joints)\n"
            << "cost ratio:            " << ratio_text << "\n";
}

}  // namespace

void add_genome_command(CLI::App& app, int& status) {
  CLI::App* genome = app.add_subcommand("genome", "Create or check genome files (format: docs/formats.md)");
  genome->require_subcommand(1);

  auto random_cfg = std::make_shared<GenomeRandomConfig>();
  CLI::App* random = genome->add_subcommand(
      "random", "Write a random valid genome (JSON) to stdout, drawn under the Table II limits");
  random->add_option("--seed", random_cfg->seed, "Seed of the random generator (same seed, same genome)")->required();
  CLI::Option* joints =
      random->add_option("--joints", random_cfg->joints, "Evolved joints per leg, 1..4 (default: drawn from 1..3)");
  CLI::Option* neurons = random->add_option("--neurons-per-joint", random_cfg->neurons_per_joint,
                                            "Neurons in every joint, 1..4 (default: drawn per joint)");
  random->callback([random_cfg, joints, neurons, &status] {
    run_random(*random_cfg, joints->count() > 0, neurons->count() > 0);
    status = 0;
  });

  auto check_cfg = std::make_shared<GenomeCheckConfig>();
  CLI::App* check = genome->add_subcommand(
      "check", "Validate a genome file; print its joints, neurons, synapses and cost per control step");
  check->add_option("file", check_cfg->file, "Genome JSON file")->required();
  check->add_option("--config", check_cfg->config_file,
                    "Run configuration TOML (e.g. DIR/config.toml): check against that run's genome limits");
  check->callback([check_cfg, &status] {
    run_check(*check_cfg);
    status = 0;
  });
}

}  // namespace quadevo::cli
