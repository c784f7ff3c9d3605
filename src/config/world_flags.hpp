#pragma once
// The world flags every command shares: --config FILE | --preset NAME, then
// --terrain, --robot, --engine, --solver, --coupling, --seconds and --seed
// override that configuration's world. resolve_world() is the one place they
// become a validated World, so simulate, replay, export, robustness, adapt and
// bench give them the same meaning. A command fills only the flags it has.
#include <cstdint>
#include <optional>
#include <string>

#include "config/run_config.hpp"
#include "eval/world.hpp"
#include "genome/genome.hpp"

namespace quadevo {

struct WorldFlags {
  std::string config_file;  // --config: a run configuration, e.g. a run's config.toml
  std::string preset;       // --preset: a built-in configuration (excludes --config)
  // A configuration already made, used instead of reading config_file or
  // preset again, which then only name where it came from (the Python
  // package's quadevo.Config, which may have changed keys since).
  std::optional<RunConfig> config;
  // The overrides; unset = the configuration's value (or the built-in default).
  std::optional<std::string> terrain;     // --terrain SPEC
  std::optional<std::string> robot_file;  // --robot FILE (replaces an embedded robot)
  std::optional<std::string> engine;      // --engine ode|mujoco
  std::optional<std::string> solver;      // --solver dantzig|quickstep
  std::optional<std::string> coupling;    // --coupling paper|inhibitory
  std::optional<double> seconds;          // --seconds T, in (0, 3600]
  std::optional<std::uint64_t> seed;      // --seed S
};

struct ResolvedWorld {
  World world;
  RunConfig config;  // the whole configuration, its world = `world` (bench measures its algorithm too)
  // What a genome file is read with: a --config file's [genome] limits (that
  // run's search space), else file_limits() (genome/json.hpp).
  GenomeLimits limits;
  std::string source;  // "FILE", "preset NAME" or "the built-in defaults", for messages and provenance
};

// Throws InputError naming the flag (or the file and key) on a bad value, and
// validates the world (validate_world, "<command>: ...").
ResolvedWorld resolve_world(const WorldFlags& flags, const std::string& command);

}  // namespace quadevo
