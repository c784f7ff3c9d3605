#include "report/report.hpp"

#include <array>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <optional>
#include <span>
#include <stdexcept>
#include <tuple>
#include <utility>

#include <nlohmann/json.hpp>

#include "adapt/entry_episode.hpp"
#include "core/error.hpp"
#include "core/files.hpp"
#include "eval/gait_measures.hpp"
#include "eval/trials.hpp"
#include "eval/result_json.hpp"
#include "cpg/network.hpp"
#include "genome/expand.hpp"
#include "report/figures.hpp"
#include "report/page.hpp"
#include "report/replay.hpp"
#include "report/run_data.hpp"
#include "report/tools.hpp"

namespace quadevo::report {

namespace fs = std::filesystem;
using nlohmann::json;
using ojson = nlohmann::ordered_json;

using html::esc;
using html::figure_html;
using html::fmt;
using html::table;

namespace {

json number(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }

// One recorded episode of `net` in world `w`, and its gait measures if `gait` is given.
Episode record(const World& w, const Network& net, const std::string& label, BodyTrajectory* trajectory,
               TerrainMesh* mesh, GaitMeasures* gait = nullptr) {
  EpisodeRunner runner(w);
  Episode ep;
  ep.label = label;
  ep.terrain = to_string(w.terrain);
  ep.dt = w.episode.control_dt;
  // The observers in run(net, trace, bodies)'s order: the trace's, the bodies', then the gait's.
  std::optional<BodyRecorder> bodies;
  std::optional<GaitMeasuresRecorder> measures;
  std::array<EpisodeObserver*, 2> observers{};
  std::size_t n = 0;
  if (trajectory) observers[n++] = &bodies.emplace(*trajectory);
  if (gait) observers[n++] = &measures.emplace(w, *gait);
  ep.result = runner.run_observed(net, &ep.trace, std::span<EpisodeObserver* const>(observers.data(), n));
  if (trajectory && mesh) *mesh = sample_terrain(runner.engine(), w.terrain, *trajectory);
  return ep;
}


std::string result_summary(const EpisodeResult& r) {
  return "fitness " + fmt("%.4g", r.fitness) + ", tilt " + fmt("%.3g", r.tilt) + "°, distance " + fmt("%.3g", r.distance) +
         " m" + (r.fell ? ", fell" : "") + (r.diverged ? ", diverged" : "");
}


// A figure and the HTML that goes after its caption (tables), in page order.
struct Item {
  Figure fig;
  std::string extra;
};

ojson summary_head(const ReportOptions& o, const RunData& run) {
  ojson summary;
  summary["format"] = "quadevo-report";
  summary["version"] = 1;
  summary["run_dir"] = fs::absolute(o.run_dir).lexically_normal().string();
  summary["terrain"] = run.config.terrain;
  summary["seed"] = run.config.seed;
  summary["generations_done"] = run.generations.empty() ? -1 : run.generations.back().generation;
  summary["generations_planned"] = run.config.bp.generations;
  summary["evaluations"] = run.total_evaluations;
  summary["simulated"] = run.total_simulated;
  summary["wall_seconds"] = number(run.wall_seconds);
  return summary;
}

// The best genome's episodes: in the run's world (with its body poses and
// ground, for the replay), on flat and rough ground for Figs. 7-11, and on
// rough ground with the sensory synapses off.
struct BestEpisodes {
  BodyTrajectory trajectory;
  TerrainMesh mesh;
  Episode run, flat, rough, off;
  GaitMeasures gait;  // of `run` (in the adaptive loop: of its first terrain's episode)
};

// The run's own episode with adapt.library: the genome as its library entry,
// inside the adaptive loop, as evolve scored it (adapt/entry_episode.hpp).
Episode record_in_loop(const RunConfig& config, const Genome& genome, BodyTrajectory* trajectory, TerrainMesh* mesh,
                       GaitMeasures& gait) {
  const World& w = config.world;
  const EntryEpisodeSpec spec = entry_episode_spec(config, "config.toml");
  Episode ep;
  ep.label = "the run's terrain, in the adaptive loop";
  if (!spec.extra_terrains.empty())  // the trace is world.terrain's, the result the score over every terrain
    ep.label += " (result: the mean over it and " + std::to_string(spec.extra_terrains.size()) + " more terrains)";
  ep.terrain = to_string(w.terrain);
  ep.dt = w.episode.control_dt;
  GaitMeasuresRecorder recorder(w, gait);
  EpisodeObserver* observers[] = {&recorder};
  ep.result = run_entry_episode(w, spec, genome, &ep.trace, trajectory, nullptr, observers).episode;
  if (trajectory && mesh) *mesh = sample_terrain(EpisodeRunner(w).engine(), w.terrain, *trajectory);
  return ep;
}

BestEpisodes record_best(const RunConfig& config, const Genome& genome, const Network& net, const std::string& rough_terrain) {
  const World& world = config.world;
  World flat_w = world;
  flat_w.terrain = TerrainSpec{};
  flat_w.terrain.friction = world.terrain.friction;
  World rough_w = world;
  if (!rough_terrain.empty()) {
    rough_w.terrain = parse_terrain(rough_terrain, "--rough");
  } else if (!world.terrain.rough) {
    rough_w.terrain = TerrainSpec{};
    rough_w.terrain.rough = true;
    rough_w.terrain.friction = world.terrain.friction;
  }
  BestEpisodes e;
  // With adapt.library the run's episode is the adaptive loop's; flat and rough are the entry alone.
  const bool alone = config.adapt.library.empty();
  if (alone) e.run = record(world, net, "the run's terrain", &e.trajectory, &e.mesh, &e.gait);
  else e.run = record_in_loop(config, genome, &e.trajectory, &e.mesh, e.gait);
  e.flat = alone && flat_w.terrain == world.terrain ? e.run : record(flat_w, net, "flat", nullptr, nullptr);
  e.rough = alone && rough_w.terrain == world.terrain ? e.run : record(rough_w, net, "rough", nullptr, nullptr);
  e.off = record(rough_w, without_sensory(net), "rough, sensory synapses off", nullptr, nullptr);
  return e;
}

// A run with [trials] scored the best by the aggregate of its trials: each
// trial replayed (a fresh runner on its world, as a worker runs it).
struct TrialsReplay {
  TrialSet set;
  std::vector<EpisodeResult> each;  // as listed
  EpisodeResult aggregate;
};
std::optional<TrialsReplay> replay_trials(const RunConfig& config, const Network& net) {
  if (!config.trials.active()) return std::nullopt;
  TrialsReplay t{make_trial_set(config.world, config.trials, config.seed, "report"), {}, {}};
  for (const World& w : t.set.worlds) t.each.push_back(EpisodeRunner(w).run(net));
  t.aggregate = aggregate_trials(t.each, t.set.aggregate);
  return t;
}

std::string trials_html(const TrialsReplay& t, ojson& summary) {
  std::vector<std::vector<std::string>> rows;
  ojson listed = ojson::array();
  for (std::size_t i = 0; i < t.each.size(); ++i) {
    const EpisodeResult& r = t.each[i];
    rows.push_back({to_string(t.set.specs[i]), fmt("%.6g", r.fitness), fmt("%.3g", r.distance), fmt("%.3g", r.tilt),
                    r.fell || r.diverged ? "yes" : "no"});
    listed.push_back({{"world", to_string(t.set.specs[i])}, {"result", episode_result_json(r)}});
  }
  summary["aggregate"] = to_string(t.set.aggregate);
  summary["trials"] = listed;
  return "<h3>Trials</h3>\n<p>The run scored every candidate by the " + esc(to_string(t.set.aggregate)) +
         " fitness of these " + std::to_string(t.each.size()) +
         " trial worlds (docs/deploy.md); the best's score above is that aggregate, replayed here.</p>\n" +
         table({"trial world", "fitness f", "distance (m)", "tilt (deg)", "fell"}, rows);
}

// Best fitness: as evolve scored it, and as re-simulated here (`now`: the
// replay's score, the trials' aggregate for a run with [trials]).
std::string best_html(const RunData& run, const Episode& run_ep, const EpisodeResult& now, ReportResult& res,
                      ojson& summary) {
  const World& world = run.config.world;
  const std::optional<EpisodeResult>& then = run.best_result;
  const bool same = then && std::memcmp(&then->fitness, &now.fitness, sizeof(double)) == 0;
  std::vector<std::vector<std::string>> rows;
  auto row = [&](const std::string& name, double a, double b, const char* f) {
    rows.push_back({name, then ? fmt(f, a) : "–", fmt(f, b)});
  };
  row("fitness f (eq. 11, lower is better)", then ? then->fitness : NAN, now.fitness, "%.6g");
  row("tilt β̄ (deg, eq. 9)", then ? then->tilt : NAN, now.tilt, "%.4g");
  row("remaining ῡ (cm/s, eq. 10)", then ? then->remaining : NAN, now.remaining, "%.4g");
  row("distance walked (m)", then ? then->distance : NAN, now.distance, "%.4g");
  rows.push_back({"fell / diverged", then ? std::string(then->fell ? "fell" : "no") + " / " + (then->diverged ? "yes" : "no") : "–",
                  std::string(now.fell ? "fell" : "no") + " / " + (now.diverged ? "yes" : "no")});
  row("samples", then ? static_cast<double>(then->samples) : NAN, static_cast<double>(now.samples), "%.0f");
  res.highlights.push_back("best (" + run.best_source + ") on " + run_ep.terrain + ": " + result_summary(now) +
                           (then ? (same ? ", reproduced bit for bit" : ", NOT the recorded fitness " + fmt("%.6g", then->fitness)) : ""));
  summary["best"] = {{"source", run.best_source},
                     {"generation", run.best_generation},
                     {"recorded", then ? json(episode_result_json(*then)) : json(nullptr)},
                     {"replayed", episode_result_json(now)},
                     {"reproduced", same}};
  return "<h3>Best bacterium</h3>\n<p>From <code>" + esc(run.best_source) + "</code>" +
         (run.best_generation >= 0 ? ", found in generation " + std::to_string(run.best_generation) : "") +
         ", on <code>" + esc(to_string(world.terrain)) + "</code>. " +
         (then ? (same ? "<span class=\"qe-ok\">The replayed episode reproduces the recorded fitness bit for bit.</span>"
                       : "<span class=\"qe-warn\">The replayed episode's fitness differs from the recorded one (a changed simulator or configuration).</span>")
               : "The genome file records no fitness.") +
         "</p>\n" + table({"", "recorded by evolve", "replayed for this report"}, rows);
}

// The best gait's measures in the run's world (docs/model.md#gait-measures), one small table.
std::string gait_html(const GaitMeasures& gait, ojson& summary) {
  summary["gait"] = gait_measures_json(gait);
  const double cot = gait.cost_of_transport;
  return "<h3>Gait measures</h3>\n" +
         table({"stride frequency (Hz)", "duty factor", "cost of transport", "slip share"},
               {{fmt("%.2f", gait.stride_hz), fmt("%.2f", gait.duty_factor),
                 std::isfinite(cot) ? fmt("%.2f", cot) : "– (distance ≤ 1 cm)", fmt("%.2f", gait.slip_share)}}) +
         "<p>In the run's world, from the foot contacts (debounced touchdowns), the servos' work "
         "∫ Σ τ|ω| dt / (m g d), and the stance samples whose foot slides faster than 5 cm/s (docs/model.md).</p>\n";
}

std::string structure_html(const Genome& genome, const Network& net, ojson& summary) {
  std::string names;
  for (int j = 0; j < genome.joint_count(); ++j) {
    if (j) names += ", ";
    names += evolved_joint_label(j);
  }
  summary["structure"] = {{"joints", genome.joint_count()},
                          {"neurons_per_joint", genome.neurons_per_joint_text()},
                          {"neurons", net.neuron_count()},
                          {"motor_synapses", net.motor_synapse_count()},
                          {"sensory_synapses", net.sensor_synapse_count()}};
  return "<h3>Structure found</h3>\n" +
         table({"", ""}, {{"evolved joints per leg", std::to_string(genome.joint_count()) + " (" + names + ")"},
                          {"neurons per joint", genome.neurons_per_joint_text()},
                          {"neurons (4 legs)", std::to_string(net.neuron_count())},
                          {"motor synapses", std::to_string(net.motor_synapse_count())},
                          {"sensory synapses", std::to_string(net.sensor_synapse_count())}});
}

std::string cost_html(const Network& net, int substeps, ojson& summary) {
  const NetworkCost cost = network_cost(net, substeps);
  const NetworkCost conv = conventional_cost(substeps);
  const double ratio = conv.multiply_adds ? 100.0 * static_cast<double>(cost.multiply_adds) / static_cast<double>(conv.multiply_adds) : NAN;
  summary["cost"] = {{"neurons", cost.neurons}, {"synapses", cost.synapses}, {"multiply_adds", cost.multiply_adds},
                     {"conventional_neurons", conv.neurons}, {"conventional_synapses", conv.synapses},
                     {"conventional_multiply_adds", conv.multiply_adds}, {"ratio_percent", number(ratio)}};
  return "<h3>Cost against the conventional CPG</h3>\n" +
         table({"per control step", "this network", "conventional (2 neurons per joint, 16 joints)", "ratio"},
               {{"neurons", std::to_string(cost.neurons), std::to_string(conv.neurons),
                 fmt("%.0f %%", 100.0 * cost.neurons / conv.neurons)},
                {"synapses", std::to_string(cost.synapses), std::to_string(conv.synapses),
                 fmt("%.0f %%", 100.0 * cost.synapses / conv.synapses)},
                {"multiply-adds (RK4, " + std::to_string(substeps) + " substeps)", std::to_string(cost.multiply_adds),
                 std::to_string(conv.multiply_adds), fmt("%.0f %%", ratio)}}) +
         "<p>The paper reports 67 % of the conventional model's cost (Section V). Multiply-adds count one per "
         "synapse and four per neuron for each derivative evaluation (src/cpg/network.cpp).</p>\n";
}

// Fig. 7 and the legs' relative phases on flat ground.
Item phases_item(const fs::path& out, const Network& net, const Episode& flat_ep, ReportResult& res, ojson& summary) {
  const LegPhases phases = leg_phases(net, flat_ep);
  std::vector<std::vector<std::string>> prow;
  json jp = json::array();
  for (int leg = 0; leg < kLegs; ++leg) {
    const auto& p = phases.legs[static_cast<std::size_t>(leg)];
    prow.push_back({leg_label(leg), p ? fmt("%.3f", p->cycles) : "–", p ? fmt("%.3f", p->lag_seconds) : "–",
                    p ? fmt("%.2f", p->correlation) : "–"});
    jp.push_back(p ? json{{"leg", leg + 1}, {"phase", p->cycles}, {"lag_seconds", p->lag_seconds}, {"correlation", p->correlation}}
                   : json{{"leg", leg + 1}, {"phase", nullptr}});
  }
  std::string extra;
  if (phases.period) {
    auto diff = [&](int a, int b) -> std::string {
      const auto& pa = phases.legs[static_cast<std::size_t>(a)];
      const auto& pb = phases.legs[static_cast<std::size_t>(b)];
      if (!pa || !pb) return "–";
      double d = std::fmod(pb->cycles - pa->cycles + 1.0, 1.0);
      if (d > 0.5) d -= 1.0;
      return fmt("%+.3f", d);
    };
    std::string line = "phases on flat ground (" + evolved_joint_label(phases.joint) + ", period " +
                       fmt("%.3f", *phases.period) + " s), cycles after P1:";
    for (int leg = 1; leg < kLegs; ++leg) {
      const auto& p = phases.legs[static_cast<std::size_t>(leg)];
      line += " P" + std::to_string(leg + 1) + " " + (p ? fmt("%.2f", p->cycles) : std::string("–"));
    }
    res.highlights.push_back(line);
    extra = "<p>Relative phases of Θ " + evolved_joint_label(phases.joint) + " on flat ground (period " +
            fmt("%.3f", *phases.period) + " s, " + fmt("%.2f", 1.0 / *phases.period) +
            " Hz; the paper: P1 and P3 in phase, P2 and P4 almost in phase). P3 − P1 = " + diff(0, 2) +
            " cycles, P4 − P2 = " + diff(1, 3) + " cycles.</p>\n" +
            table({"leg", "phase after P1 (cycles)", "lag (s)", "cross-correlation"}, prow);
  } else {
    extra = "<p>No relative phases: the joint signals do not oscillate after the start-up transient.</p>\n";
  }
  summary["phases"] = {{"joint", phases.joint >= 0 ? json(evolved_joint_label(phases.joint)) : json(nullptr)},
                       {"period_seconds", phases.period ? json(*phases.period) : json(nullptr)},
                       {"from_seconds", phases.from_seconds},
                       {"legs", jp}};
  return {write_fig7(out, net, flat_ep, phases), extra};
}

// Fig. 9: what the sensory synapses change on rough ground.
Item sensory_item(const fs::path& out, const Network& net, const Episode& rough_ep, const Episode& off_ep, ojson& summary) {
  SensoryEffect eff;
  Figure f = write_fig9(out, net, rough_ep, off_ep, eff);
  std::vector<std::vector<std::string>> erow;
  json je = json::array();
  for (int leg = 0; leg < kLegs; ++leg) {
    erow.push_back({leg_label(leg), fmt("%.1f %%", 100.0 * eff.differing_fraction[static_cast<std::size_t>(leg)]),
                    fmt("%.3g", eff.rms_difference[static_cast<std::size_t>(leg)])});
    je.push_back({{"leg", leg + 1}, {"differing_fraction", eff.differing_fraction[static_cast<std::size_t>(leg)]},
                  {"rms_difference", eff.rms_difference[static_cast<std::size_t>(leg)]}});
  }
  const std::string extra =
      "<p>On <code>" + esc(rough_ep.terrain) + "</code>: with sensory synapses " + esc(result_summary(rough_ep.result)) +
      "; without " + esc(result_summary(off_ep.result)) + ".</p>\n" +
      table({"leg", "time highlighted", "RMS difference of y"}, erow);
  summary["sensory_effect"] = {{"terrain", rough_ep.terrain}, {"sensory_synapses", eff.sensory_synapses},
                               {"threshold", number(eff.threshold)}, {"legs", je},
                               {"with", episode_result_json(rough_ep.result)}, {"without", episode_result_json(off_ep.result)}};
  return {f, extra};
}

// Fig. 11: the return maps of the tilt maxima.
Item stability_item(const fs::path& out, const Episode& flat_ep, const Episode& rough_ep, ojson& summary) {
  std::vector<StabilityStats> stats;
  Figure f = write_fig11(out, flat_ep, rough_ep, stats);
  std::vector<std::vector<std::string>> srow;
  json js = json::array();
  for (const StabilityStats& s : stats) {
    const bool fit = s.fit.has_value();
    srow.push_back({s.label, std::to_string(s.maxima), fit ? fmt("%.3g", s.fit->mean) + " ± " + fmt("%.2g", s.fit->spread) : "–",
                    fit ? fmt("%.2f", s.fit->slope) : "–", fit ? fmt("%.3g", s.fit->fixed_point) : "–",
                    fit ? (std::fabs(s.fit->slope) < 1.0 ? "contracting" : "not contracting") : "–"});
    js.push_back({{"signal", s.label}, {"maxima", s.maxima},
                  {"mean_deg", fit ? number(s.fit->mean) : json(nullptr)},
                  {"spread_deg", fit ? number(s.fit->spread) : json(nullptr)},
                  {"slope", fit ? number(s.fit->slope) : json(nullptr)},
                  {"fixed_point_deg", fit ? number(s.fit->fixed_point) : json(nullptr)}});
  }
  const std::string extra =
      "<p>A least-squares line p<sub>k+1</sub> = a p<sub>k</sub> + b through the map: |a| &lt; 1 draws successive "
      "maxima to the fixed point b / (1 − a); a small spread means a regular oscillation.</p>\n" +
      table({"tilt signal", "maxima", "mean ± sd (deg)", "slope a", "fixed point (deg)", "return map"}, srow);
  summary["stability"] = js;
  return {f, extra};
}

// The HTML of the sections about the best genome, and its replay's data.
struct BestSections {
  std::string best, structure, cost;
  std::optional<json> replay;
};

BestSections best_sections(const ReportOptions& o, const RunData& run, const fs::path& out, std::vector<Item>& items,
                           ReportResult& res, ojson& summary) {
  BestSections b;
  if (!run.best) return b;
  const World& world = run.config.world;
  const Genome& genome = run.best->genome;
  const Network net = expand(genome);
  const BestEpisodes ep = record_best(run.config, genome, net, o.rough_terrain);
  const std::optional<TrialsReplay> trials = replay_trials(run.config, net);
  b.best = best_html(run, ep.run, trials ? trials->aggregate : ep.run.result, res, summary) +
           (trials ? trials_html(*trials, summary) : std::string()) + gait_html(ep.gait, summary);
  b.structure = structure_html(genome, net, summary);
  b.cost = cost_html(net, world.cpg.substeps, summary);
  items.push_back(phases_item(out, net, ep.flat, res, summary));
  for (Figure& f : write_fig8(out, genome, net, world.cpg.coupling)) items.push_back({f, ""});
  items.push_back(sensory_item(out, net, ep.rough, ep.off, summary));
  items.push_back({write_fig10(out, ep.flat, ep.rough), ""});
  items.push_back(stability_item(out, ep.flat, ep.rough, summary));
  // The replay of the run's own episode (the one whose fitness is above).
  write_file_atomic(out / "replay_bodies.csv", trajectory_csv(ep.trajectory));
  json info = {{"summary", "best genome on " + ep.run.terrain + ": " + result_summary(ep.run.result)}};
  b.replay = replay_data(ep.trajectory, ep.mesh, info);
  return b;
}

// The 3D replay block and its scripts; a missing viewer is reported, not fatal.
std::pair<std::string, std::string> replay_html_and_scripts(const std::optional<json>& replay, const std::string& viewer_dir,
                                                            ReportResult& res) {
  if (!replay) return {"<p class=\"qe-missing\">No 3D replay: the run has no genome yet.</p>\n", ""};
  try {
    if (viewer_dir.empty()) throw InputError("no viewer directory given");
    const ViewerAssets assets = load_viewer_assets(viewer_dir);
    std::pair<std::string, std::string> html{replay_block_html(*replay), replay_scripts_html(assets)};
    res.replay = true;
    return html;
  } catch (const InputError& e) {
    res.missing.push_back(std::string("the 3D replay could not be made: ") + e.what());
    return {"<p class=\"qe-missing\">The 3D replay could not be made: " + esc(e.what()) + "</p>\n", ""};
  }
}

// Render every figure; one that fails is reported, not fatal.
std::string render_figures(const fs::path& out, const std::vector<Item>& items, ReportResult& res, ojson& summary) {
  std::string figures_html;
  json figs_json = json::array();
  for (const Item& it : items) {
    bool ok = true;
    try {
      if (it.fig.graph) render_dot(out, it.fig.stem);
      else render_gnuplot(out, it.fig.stem, it.fig.width, it.fig.height);
    } catch (const std::runtime_error& e) {
      ok = false;
      res.missing.push_back(it.fig.stem + " could not be rendered: " + e.what());
    }
    if (ok) res.figures.push_back(it.fig.stem);
    figures_html += figure_html(out, it.fig, ok, it.extra);
    figs_json.push_back({{"stem", it.fig.stem}, {"title", it.fig.title}, {"rendered", ok}, {"data", it.fig.data_files}});
  }
  summary["figures"] = figs_json;
  return figures_html;
}

}  // namespace

ReportResult write_report(const ReportOptions& o) {
  RunData run = load_run(o.run_dir);
  require_programs({"gnuplot", "dot"});
  const fs::path out = o.out_dir.empty() ? o.run_dir / "report" : o.out_dir;
  fs::create_directories(out);

  ReportResult res;
  res.missing = run.missing;
  ojson summary = summary_head(o, run);
  std::vector<Item> items;
  for (Figure& f : write_fig6(out, run)) items.push_back({f, ""});
  const BestSections best = best_sections(o, run, out, items, res, summary);
  html::PageParts page;
  page.best = best.best;
  page.structure = best.structure;
  page.cost = best.cost;
  std::tie(page.replay, page.scripts) = replay_html_and_scripts(best.replay, o.viewer_dir, res);
  page.figures = render_figures(out, items, res, summary);
  page.no_figures = items.empty();
  summary["replay"] = res.replay;
  summary["missing"] = res.missing;
  summary["notes"] = run.notes;

  page.title = "quadevo run report: " + fs::absolute(o.run_dir).lexically_normal().filename().string();
  page.run_dir = summary["run_dir"].get<std::string>();
  res.index_html = out / "index.html";
  write_file_atomic(res.index_html, html::page(page, run, res));
  write_file_atomic(out / "summary.json", summary.dump(1) + "\n");
  return res;
}

EpisodeResult write_replay(const ReplayOptions& o) {
  const ViewerAssets assets = load_viewer_assets(o.viewer_dir);
  const Network net = expand(o.genome);
  BodyTrajectory trajectory;
  TerrainMesh mesh;
  const Episode ep = record(o.world, net, "replay", &trajectory, &mesh);
  const std::string sum = result_summary(ep.result);
  json info = {{"summary", o.genome_name + " on " + ep.terrain + ": " + sum}};
  const std::string title = "quadevo replay: " + o.genome_name + " on " + ep.terrain;
  const std::string summary_html = "<p>" + esc(sum) + " (" + std::to_string(ep.result.samples) + " samples of " +
                                   fmt("%.3g", o.world.episode.control_dt) + " s; " + std::to_string(trajectory.bodies.size()) +
                                   " bodies).</p>\n";
  write_file_atomic(o.html, replay_page_html(title, summary_html, replay_data(trajectory, mesh, info), assets));
  return ep.result;
}

}  // namespace quadevo::report
