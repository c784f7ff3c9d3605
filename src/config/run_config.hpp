#pragma once
// The run configuration: one TOML file holds every parameter (docs/config.md).
// RunConfig is a plain struct with defaults (Table II); presets are named
// overrides of it. The CLI only fills this struct.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <toml++/toml.h>

#include "config/adapt_params.hpp"
#include "eval/trials.hpp"
#include "eval/world.hpp"
#include "genome/genome.hpp"

namespace quadevo {

struct BpParams {
  int individuals = 100;  // N_ind
  int generations = 50;   // N_gen
  int clones = 10;        // N_clones
  int infections = 30;    // N_inf
  bool phenotype_cache = true;  // docs/performance.md#phenotype-cache
  std::string algorithm = "bacterial";  // the optimiser: bacterial, cmaes, ga or random (docs/optimisers.md)
  int budget = 0;  // episodes requested; the run ends at the last whole generation within it (0 = none)
  // A genome file generation 0 starts from ("" = random; docs/optimisers.md#seed-genome).
  std::string seed_genome;
  // A fixed structure ("" = evolve it, the paper's BP; "paper" or a genome
  // file, docs/optimisers.md#a-fixed-structure): BP keeps its joints, neurons
  // per joint and operators, and evolves the synapses alone.
  std::string structure;
  // Parsimony pressure (docs/model.md#parsimony): "none", or "lexicographic":
  // candidates in the same fitness bucket of width parsimony_epsilon rank by
  // active neurons, fewer first.
  std::string parsimony = "none";
  double parsimony_epsilon = 0.1;  // bucket width, fitness units (eq. 11)
  // What bacterial mutation does to a neuron node (docs/model.md#neuron-mutation):
  // "redraw" (the paper's: its synapses drawn anew) or "perturb" (each of its
  // synapse weights moved by a Gaussian step, the same synapses kept).
  std::string mutation = "redraw";
  double mutation_sigma = 0.1;  // perturb's step sigma, a fraction of the weight's range
};

// The genetic algorithm (bp.algorithm = "ga"; docs/optimisers.md#ga).
struct GaParams {
  int tournament = 3;      // tournament size
  int elite = 2;           // best kept unchanged
  double crossover = 0.8;  // chance of a subtree crossover per child
  double mutation = 1.0;   // chance of one node mutation per child
};

// CMA-ES on a fixed structure (bp.algorithm = "cmaes"; docs/optimisers.md#cma-es).
struct CmaesParams {
  double sigma0 = 0.3;             // initial step size in the unit box of the weights
  std::string structure = "paper";  // or a genome file: its joints, neurons and operators
};

struct RunConfig {
  std::uint64_t seed = 1;
  int workers = 0;           // 0 = one per core
  BpParams bp;
  GaParams ga;
  CmaesParams cmaes;
  GenomeLimits limits;
  std::string robot_file;    // empty = the built-in paper quadruped
  // The robot itself, from a [robot] table: a run's config.toml embeds the
  // robot it was evolved with, so that it replays the same after robot_file
  // or the built-in robot changed. When set, it is the robot and robot_file
  // only says where it came from. Clear it to load robot_file again.
  std::optional<Robot> embedded_robot;
  std::string terrain = "flat";
  World world;               // robot and terrain are resolved from the fields above
  // [adapt]: with a library, each candidate is scored as one entry of it,
  // inside the adaptive loop (docs/adaptive.md#evolving-an-entry-in-the-loop).
  AdaptEpisodeParams adapt;
  // [trials] (with episode.aggregate and episode.racing): each candidate
  // scored on K perturbed copies of `world` (eval/trials.hpp, docs/deploy.md#trials).
  TrialsParams trials;
};

// Defaults, then the TOML file's values; every key is checked. Throws
// InputError "<file>: <section.key>: expected ..., got ..." on an unknown key,
// a wrong type or an out-of-range value. Resolves robot and terrain.
RunConfig load_config_file(const std::string& path);
RunConfig parse_config(const std::string& toml_text, const std::string& source_name);


// Set the keys of `overrides` (a table of the config file's form, e.g.
// {bp = {individuals = 20}}) on top of `c`, with the same checks as a config
// file, then resolve and validate the world. Throws InputError naming
// `source_name` and the key.
void apply_config_overrides(RunConfig& c, const toml::table& overrides, const std::string& source_name);

// The named presets: paper-flat, paper-rough, paper-slope-5, paper-slope-14,
// paper-slope-20, quick. Throws InputError for an unknown name.
RunConfig preset_config(const std::string& name);
std::vector<std::string> preset_names();

// Re-load robot and terrain after robot_file / embedded_robot / terrain changed.
void resolve_robot_and_terrain(RunConfig& config, const std::string& source_name);

// The resolved configuration as TOML, every key present (and a [robot] table
// when embedded_robot is set); parse_config of the result gives back the same config.
std::string config_to_toml(const RunConfig& config);

}  // namespace quadevo
