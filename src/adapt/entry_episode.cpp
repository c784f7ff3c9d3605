#include "adapt/entry_episode.hpp"

#include "core/error.hpp"
#include "eval/fitness.hpp"

namespace quadevo {

namespace {

class EntryEpisode final : public GenomeEpisode {
 public:
  EntryEpisode(const World& world, std::shared_ptr<const EntryEpisodeSpec> spec) : world_(world), spec_(std::move(spec)) {}
  EpisodeResult run(const Genome& genome) override { return run_entry_episode(world_, *spec_, genome).episode; }

 private:
  World world_;
  std::shared_ptr<const EntryEpisodeSpec> spec_;
};

}  // namespace

EntryEpisodeSpec entry_episode_spec(const RunConfig& config, const std::string& where) {
  const AdaptEpisodeParams& a = config.adapt;
  if (a.library.empty()) throw_input_error(where, "adapt.library", "a controller library file", "\"\"");
  ControllerLibrary lib;
  try {
    lib = load_library_file(a.library);
  } catch (const InputError& e) {
    throw InputError(where + ": adapt.library: " + e.what());
  }
  for (std::size_t i = 0; i < lib.entries.size(); ++i)
    if (!lib.entries[i].genome_file.empty())
      throw_input_error(where + ": adapt.library: " + a.library, "entries[" + std::to_string(i) + "].genome_file",
                        "an embedded genome (the run keeps a copy of the library file alone; quadevo library add embeds)",
                        "\"" + lib.entries[i].genome_file + "\"");
  EntryEpisodeSpec spec;
  spec.options.estimator = a.estimator;
  spec.options.switching = a.switching;
  // Every other entry's baseline, once, as `quadevo adapt` calibrates them;
  // the slot's is recalibrated for every candidate (run_entry_episode).
  spec.options.rough_baselines = lib.entries.empty() ? std::vector<double>{}
                                                     : calibrate_flat_roughness(config.world, lib, spec.options);
  spec.slot = lib.find(a.entry);
  if (spec.slot < 0) {
    LibraryEntry e;
    e.label = a.entry;
    e.condition = parse_label(a.entry, where + ": adapt.entry");
    lib.entries.push_back(e);
    spec.slot = static_cast<int>(lib.entries.size()) - 1;
    spec.options.rough_baselines.push_back(kUncalibratedRoughBaselineDeg);
  }
  spec.library = std::move(lib);
  for (std::size_t i = 0; i < a.extra_terrains.size(); ++i)
    spec.extra_terrains.push_back(
        parse_terrain(a.extra_terrains[i], where + ": adapt.extra_terrains[" + std::to_string(i) + "]"));
  spec.score_crossings = a.score == "crossed";
  if (spec.score_crossings && config.world.terrain.course.size() < 2)  // a flag may have replaced the config's terrain
    throw_input_error(where, "adapt.score", "\"mean\" unless the terrain is a course of at least two segments",
                      "\"crossed\" with terrain \"" + to_string(config.world.terrain) + "\"");
  return spec;
}

ControllerLibrary library_with_candidate(const EntryEpisodeSpec& spec, const World& world, const Genome& genome) {
  ControllerLibrary lib = spec.library;
  LibraryEntry& e = lib.entries[static_cast<std::size_t>(spec.slot)];
  e.genome = genome;
  e.genome_meta = nullptr;
  e.cpg = world.cpg;
  e.joint_map = world.joint_map;
  e.source = nullptr;
  return lib;
}

EpisodeResult mean_episode(const std::vector<EpisodeResult>& episodes, const FitnessParams& fitness) {
  if (episodes.empty()) return {};
  if (episodes.size() == 1) return episodes.front();
  EpisodeResult m;
  for (const EpisodeResult& e : episodes) {
    m.fitness += e.fitness;
    m.tilt += e.tilt;
    m.remaining += e.remaining;
    m.distance += e.distance;
    m.fell = m.fell || e.fell;
    m.diverged = m.diverged || e.diverged;
    m.samples += e.samples;
    m.sim_seconds += e.sim_seconds;
    m.network_bounded = m.network_bounded && e.network_bounded;
  }
  const double n = static_cast<double>(episodes.size());
  m.fitness /= n;
  m.tilt /= n;
  m.remaining /= n;
  m.distance /= n;
  if (m.diverged) m.fitness = fitness.diverged_fitness;  // a blow-up anywhere is the worst score
  return m;
}

EpisodeResult score_terrains(const std::vector<EpisodeResult>& episodes, const std::vector<TerrainSpec>& terrains,
                             const World& world, bool crossings) {
  EpisodeResult m = mean_episode(episodes, world.fitness);
  if (!crossings || m.diverged) return m;
  int uncrossed = 0;
  for (std::size_t i = 0; i < episodes.size(); ++i) uncrossed += crossed_course(terrains[i], episodes[i]) ? 0 : 1;
  m.fitness += uncrossed * uncrossed_penalty(world.fitness, world.episode.fall_tilt_deg);
  return m;
}

AdaptResult run_entry_episode(const World& world, const EntryEpisodeSpec& spec, const Genome& genome, Trace* trace,
                              BodyTrajectory* bodies, std::vector<EpisodeResult>* per_terrain,
                              std::span<EpisodeObserver* const> observers) {
  const ControllerLibrary lib = library_with_candidate(spec, world, genome);
  AdaptOptions options = spec.options;
  options.rough_baselines[static_cast<std::size_t>(spec.slot)] =
      calibrate_entry_roughness(world, lib, options, spec.slot);
  AdaptResult first = AdaptRunner(world, lib, options).run(trace, bodies, observers);
  if (per_terrain) per_terrain->assign(1, first.episode);
  if (spec.extra_terrains.empty() && !spec.score_crossings) return first;
  std::vector<EpisodeResult> episodes{first.episode};
  std::vector<TerrainSpec> terrains{world.terrain};
  World other = world;
  for (const TerrainSpec& terrain : spec.extra_terrains) {
    other.terrain = terrain;
    episodes.push_back(AdaptRunner(other, lib, options).run().episode);
    terrains.push_back(terrain);
  }
  if (per_terrain) *per_terrain = episodes;
  first.episode = score_terrains(episodes, terrains, world, spec.score_crossings);
  return first;
}

GenomeEpisodeFactory episode_factory(const RunConfig& config, const std::string& where) {
  if (config.adapt.library.empty()) return {};
  auto spec = std::make_shared<const EntryEpisodeSpec>(entry_episode_spec(config, where));
  return [spec](const World& world) -> std::unique_ptr<GenomeEpisode> { return std::make_unique<EntryEpisode>(world, spec); };
}

}  // namespace quadevo
