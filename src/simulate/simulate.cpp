#include "simulate/simulate.hpp"

#include <cstddef>
#include <filesystem>
#include <span>
#include <vector>

#include "adapt/entry_episode.hpp"
#include "bp/run.hpp"
#include "core/error.hpp"
#include "eval/diagnostics.hpp"
#include "eval/fitness.hpp"
#include "eval/gait_measures.hpp"
#include "eval/result_json.hpp"
#include "eval/trials.hpp"
#include "genome/expand.hpp"
#include "rundir/run_directory.hpp"

namespace quadevo {

namespace {

// A run evolved in the adaptive loop replays there, as it was scored.
nlohmann::ordered_json simulate_entry(const ResolvedWorld& resolved, const Genome& genome, const SimulateRequest& request) {
  if (request.diagnose)
    throw_input_error("--diagnose", "", "no --diagnose with a config of adapt.library (the adaptive loop)", "");
  const World& world = resolved.world;
  RunConfig c = resolved.config;
  const std::filesystem::path folder = std::filesystem::path(request.config_file).parent_path();
  if (!request.config_file.empty() && is_run_directory(folder)) c = with_run_inputs(c, folder);
  std::vector<EpisodeResult> per_terrain;
  const EntryEpisodeSpec spec = entry_episode_spec(c, request.config_file);
  // The gait measures of the first terrain's episode, the one the trace records.
  GaitMeasures gait;
  GaitMeasuresRecorder gait_recorder(world, gait);
  EpisodeObserver* observers[] = {&gait_recorder};
  const AdaptResult r = run_entry_episode(world, spec, genome, request.trace, nullptr, &per_terrain, observers);
  nlohmann::ordered_json out = episode_result_json(r.episode);
  out["gait"] = gait_measures_json(gait);
  out["adapt_entry"] = c.adapt.entry;
  out["switches"] = static_cast<int>(r.switches.size());
  if (!c.adapt.extra_terrains.empty() || c.adapt.score == "crossed") {  // the score is theirs; the trace and switches are the first's
    nlohmann::ordered_json terrains = nlohmann::ordered_json::array();
    for (std::size_t i = 0; i < per_terrain.size(); ++i) {
      nlohmann::ordered_json t = episode_result_json(per_terrain[i]);
      t["terrain"] = i == 0 ? to_string(world.terrain) : c.adapt.extra_terrains[i - 1];
      const TerrainSpec& terrain = i == 0 ? world.terrain : spec.extra_terrains[i - 1];
      if (is_course(terrain)) t["crossed"] = crossed_course(terrain, per_terrain[i]);
      terrains.push_back(t);
    }
    out["terrains"] = terrains;
  }
  return out;
}

}  // namespace

nlohmann::ordered_json simulate_genome(const ResolvedWorld& resolved, const Genome& genome, const SimulateRequest& request) {
  if (!resolved.config.adapt.library.empty()) return simulate_entry(resolved, genome, request);
  const World& world = resolved.world;
  const Network net = expand(genome);
  EpisodeRunner runner(world);
  GaitDiagnostics diagnostics;
  DiagnosticsRecorder recorder(world, diagnostics);
  GaitMeasures gait;  // always measured (docs/model.md#gait-measures)
  GaitMeasuresRecorder gait_recorder(world, gait);
  EpisodeObserver* observers[] = {&gait_recorder, &recorder};
  const EpisodeResult result =
      runner.run_observed(net, request.trace, std::span<EpisodeObserver* const>(observers, request.diagnose ? 2 : 1));
  nlohmann::ordered_json out = episode_result_json(result);
  if (request.diagnose) out["diagnostics"] = diagnostics_json(diagnostics);
  out["gait"] = gait_measures_json(gait);
  if (resolved.config.trials.active()) {
    // A run with [trials] scored the genome by their aggregate: that is the
    // score, every trial is listed, and the run's own world is "nominal"
    // (the trace and diagnostics are its).
    // Each trial is the episode TrialsEpisode runs (a fresh runner on its
    // world), here with its gait measures recorded too.
    const TrialSet set = make_trial_set(world, resolved.config.trials, resolved.config.seed, "simulate --config");
    std::vector<EpisodeResult> each;
    nlohmann::ordered_json listed = nlohmann::ordered_json::array();
    for (std::size_t i = 0; i < set.worlds.size(); ++i) {
      EpisodeRunner trial_runner(set.worlds[i]);
      GaitMeasures trial_gait;
      GaitMeasuresRecorder trial_recorder(set.worlds[i], trial_gait);
      EpisodeObserver* trial_observers[] = {&trial_recorder};
      each.push_back(trial_runner.run_observed(net, nullptr, trial_observers));
      nlohmann::ordered_json t = episode_result_json(each.back());
      t["world"] = to_string(set.specs[i]);
      t["gait"] = gait_measures_json(trial_gait);
      listed.push_back(t);
    }
    nlohmann::ordered_json scored = episode_result_json(aggregate_trials(each, set.aggregate));
    scored["aggregate"] = to_string(set.aggregate);
    scored["trials"] = listed;
    scored["nominal"] = out;
    out = scored;
  }
  return out;
}

}  // namespace quadevo
