#include "study/summary.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>

#include "adapt/entry_episode.hpp"
#include "core/error.hpp"
#include "core/files.hpp"
#include "core/json_text.hpp"
#include "cpg/oscillator.hpp"
#include "deploy/robustness.hpp"
#include "eval/gait_measures.hpp"
#include "genome/expand.hpp"
#include "report/analysis.hpp"
#include "report/figures.hpp"
#include "report/replay.hpp"
#include "report/run_data.hpp"
#include "rundir/run_directory.hpp"
#include "report/tools.hpp"
#include "sim/terrain.hpp"
#include "study/study.hpp"
#include "study/summary_figures.hpp"
#include "study/summary_tables.hpp"

namespace quadevo {

namespace fs = std::filesystem;
using summary::claims_table;
using summary::compares_optimisers;
using summary::optimiser_table;
using summary::groups_table;
using summary::html_table;
using summary::markdown_table;
using summary::num;
using summary::runs_table;
using summary::write_figures;
using summary::has_battery;
using summary::has_pools;
using summary::transfer_pool_table;
using summary::transfer_table;

namespace {

const std::string kTransferNote =
    "Each best replayed in its run's own (nominal) world and in six transfer cases: 2 control samples (20 ms) of "
    "delay, servo torque -30 %, ground friction x 0.5, torso +25 %, tilt noise of 3 deg (episode seed 1) and the "
    "other physics engine. Walk: at least 0.2 m/s without a fall. Keep walking: walk in the own world and in the "
    "case, over at least 70 % of the own-world distance. Counts are of the finished runs with these replays: an unfinished run is left out.";
const std::string kPoolNote =
    "The same counts with the groups of each pool (the study file's `pool` key) together: one protocol over its "
    "terrains.";
const std::string kOptimiserNote =
    "Best fitness is each run's best within its budget (lower is better). A search run in MuJoCo has its best also "
    "replayed in ODE, the paper's engine: a gait that only one engine carries is not a gait to trust. "
    "A walking gait goes at least 0.2 m/s "
    "(2 m in 10 s) without a fall; its episodes are those requested until the best of a generation first walked. "
    "U counts the pairs of runs in which the bacterial run has the lower fitness (ties 1/2); p is the two-sided "
    "Mann–Whitney p: exact (every split of the pooled values) or normal, as its cell says.";

// ---- measuring one run -------------------------------------------------------

// Θ of P1 with every sensor at 0 for 10 s: does the network oscillate by itself?
void open_loop(const Network& net, const CpgParams& cpg, double dt, SummaryRow& row) {
  OscillatorState st;
  st.reset(net, cpg);
  const SensorInputs zero{};
  JointSignals theta{};
  const int samples = static_cast<int>(std::lround(10.0 / dt));
  const int skip = static_cast<int>(std::lround(2.0 / dt));
  std::vector<std::vector<double>> series(static_cast<std::size_t>(net.evolved_joints));
  for (int k = 0; k < samples; ++k) {
    oscillator_step(net, cpg, zero, dt, st);
    joint_signals(net, st, theta);
    if (k < skip) continue;
    for (int j = 0; j < net.evolved_joints; ++j) series[static_cast<std::size_t>(j)].push_back(theta[0][static_cast<std::size_t>(j)]);
  }
  for (const auto& s : series) {
    if (s.empty()) continue;
    const auto [lo, hi] = std::minmax_element(s.begin(), s.end());
    if (std::isfinite(*hi - *lo)) row.open_loop_swing = std::max(row.open_loop_swing, *hi - *lo);
    if (report::dominant_period(s, dt)) row.open_loop_oscillates = true;
  }
}

void measure_best(const report::RunData& run, bool battery, SummaryRow& row, BestTilt* tilt) {
  const Genome& genome = run.best->genome;
  const Network net = expand(genome);
  const World& world = run.config.world;
  row.joints = genome.joint_count();
  row.neurons_per_joint = genome.neurons_per_joint_text();
  row.total_neurons = net.neuron_count();
  const NetworkCost cost = network_cost(net, world.cpg.substeps), conv = conventional_cost(world.cpg.substeps);
  row.cost_multiply_adds = static_cast<double>(cost.multiply_adds) / static_cast<double>(conv.multiply_adds);
  row.cost_neurons = net.neuron_count() / 24.0;

  report::Episode ep;
  ep.label = "the run's terrain";
  ep.terrain = to_string(world.terrain);
  ep.dt = world.episode.control_dt;
  // With adapt.library, the genome as its library entry in the adaptive loop (as evolve scored it).
  std::optional<EntryEpisodeSpec> in_loop;
  if (!run.config.adapt.library.empty()) in_loop = entry_episode_spec(run.config, RunDirectory(run.dir).config().string());
  // The gait measures of that episode (in the adaptive loop: of its first
  // terrain's episode, the one the trace records).
  GaitMeasures gait;
  GaitMeasuresRecorder recorder(world, gait);
  EpisodeObserver* observers[] = {&recorder};
  if (in_loop) {
    ep.result = run_entry_episode(world, *in_loop, genome, &ep.trace, nullptr, nullptr, observers).episode;
  } else {
    EpisodeRunner runner(world);
    ep.result = runner.run_observed(net, &ep.trace, observers);
  }
  row.stride_hz = gait.stride_hz;
  row.duty_factor = gait.duty_factor;
  if (std::isfinite(gait.cost_of_transport)) row.cost_of_transport = gait.cost_of_transport;
  row.slip_share = gait.slip_share;
  row.best_fitness = ep.result.fitness;
  row.distance = ep.result.distance;
  row.tilt = ep.result.tilt;
  row.fell = ep.result.fell || ep.result.diverged;
  const report::LegPhases phases = report::leg_phases(net, ep);
  row.period = phases.period;
  auto cycles = [&](int leg) -> std::optional<double> {
    const auto& p = phases.legs[static_cast<std::size_t>(leg)];
    if (!p) return std::nullopt;
    return p->cycles;
  };
  row.phase_p1_p2 = cycles(1);
  row.phase_p1_p3 = cycles(2);
  if (cycles(1) && cycles(3)) {
    double d = *cycles(3) - *cycles(1);
    d -= std::floor(d);
    row.phase_p2_p4 = d;
  }
  const double transient = report::transient_seconds(ep);
  const std::vector<double> pitch = ep.column_from("pitch", transient);
  const std::vector<report::Peak> maxima = report::section_maxima(pitch, ep.dt);
  if (const auto fit = report::fit_return_map(maxima); fit && std::isfinite(fit->slope)) row.pitch_return_slope = fit->slope;
  if (tilt) {
    constexpr double kDeg = 180.0 / M_PI;
    tilt->group = row.group;
    tilt->run = row.run;
    // The last kTiltSeconds, every other sample: 6 to 20 strides of 2-7 Hz keep
    // their shape, in a figure small enough to commit for every best.
    constexpr double kTiltSeconds = 3.0;
    const auto keep = std::min(pitch.size(), static_cast<std::size_t>(std::lround(kTiltSeconds / ep.dt)));
    const std::size_t first = pitch.size() - keep;
    tilt->dt = 2.0 * ep.dt;
    tilt->from = (std::ceil(transient / ep.dt - 1e-9) + static_cast<double>(first)) * ep.dt;
    for (std::size_t k = first; k < pitch.size(); k += 2) tilt->pitch_deg.push_back(kDeg * pitch[k]);
    for (const report::Peak& m : maxima) tilt->maxima_deg.push_back(kDeg * m.value);
  }
  open_loop(net, world.cpg, world.episode.control_dt, row);
  // The other engine: ODE for a MuJoCo run, MuJoCo for an ODE run.
  const bool mujoco = world.episode.engine == PhysicsEngine::kMuJoCo;
  World other = world;
  other.episode.engine = mujoco ? PhysicsEngine::kOde : PhysicsEngine::kMuJoCo;
  EpisodeResult r;
  if (in_loop) {  // the other entries' baselines are calibrated in that engine too
    RunConfig other_config = run.config;
    other_config.world = other;
    r = run_entry_episode(other, entry_episode_spec(other_config, RunDirectory(run.dir).config().string()), genome).episode;
  } else {
    r = EpisodeRunner(other).run(net);
  }
  (mujoco ? row.ode_distance : row.mujoco_distance) = r.distance;
  (mujoco ? row.ode_fell : row.mujoco_fell) = r.fell || r.diverged;
  if (battery && !in_loop) {
    const std::vector<RobustnessCase> cases = transfer_cases(world);
    for (std::size_t k = 0; k < kBatteryCases.size() && k < cases.size(); ++k) {
      World w = cases[k].world;
      if (cases[k].stochastic) w.episode.seed = 1;  // as `quadevo robustness --seeds 1`
      const EpisodeResult e = EpisodeRunner(w).run(net);
      row.battery_distance[k] = e.distance;
      row.battery_fell[k] = e.fell || e.diverged;
    }
  }
}

// Episodes requested through the first generation whose best walked
// (generations.csv's best_distance and best_fell); a row without best_fell
// (a run from before the column) counts as not walking.
std::optional<std::int64_t> episodes_to_walk(const report::RunData& run, double episode_seconds) {
  std::int64_t episodes = 0;
  for (const report::GenerationRow& g : run.generations) {
    episodes += g.evaluations;
    if (g.best_fell && is_walking_gait(g.distance, *g.best_fell, episode_seconds)) return episodes;
  }
  return std::nullopt;
}

// ---- CSV -----------------------------------------------------------------------

const std::vector<std::string>& columns() {
  static const std::vector<std::string> c = [] {
    std::vector<std::string> out = {
        "group", "run", "seed", "status", "generations_done", "terrain", "coupling", "engine", "individuals",
        "generations", "episodes", "simulated", "wall_seconds", "best_fitness", "joints", "neurons_per_joint",
        "total_neurons", "distance", "tilt", "fell", "cost_multiply_adds", "cost_neurons", "period", "phase_p1_p3",
        "phase_p2_p4", "phase_p1_p2", "open_loop_oscillates", "open_loop_swing", "ode_distance", "ode_fell",
        "algorithm", "budget", "episode_seconds", "episodes_to_walk", "description", "seed_from", "stride_hz",
        "duty_factor", "cost_of_transport", "slip_share", "mujoco_distance", "mujoco_fell"};
    for (const char* name : kBatteryCases) {  // columns 42-51
      out.push_back(std::string(name) + "_distance");
      out.push_back(std::string(name) + "_fell");
    }
    out.push_back("pitch_return_slope");  // column 52
    out.push_back("pool");                // column 53
    return out;
  }();
  return c;
}

// A CSV row is one line: a multi-line description is joined.
std::string one_line(std::string s) {
  for (char& c : s)
    if (c == '\n' || c == '\r') c = ' ';
  return s;
}

std::string opt(const std::optional<double>& x) { return x ? format_double(*x) : ""; }

// RFC 4180: a field with a comma or a quote is quoted (terrain specs have commas).
std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

std::vector<std::string> split_csv(const std::string& line) {
  std::vector<std::string> out;
  std::string cur;
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
        cur += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        cur += c;
      }
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      out.push_back(cur);
      cur.clear();
    } else {
      cur += c;
    }
  }
  out.push_back(cur);
  return out;
}

}  // namespace

bool is_walking_gait(double distance, bool fell, double episode_seconds) {
  return !fell && std::isfinite(distance) && distance >= 0.2 * episode_seconds;
}

std::optional<std::pair<double, bool>> other_engine_replay(const SummaryRow& row) {
  const bool mujoco = row.engine == "mujoco";
  const std::optional<double>& d = mujoco ? row.ode_distance : row.mujoco_distance;
  const std::optional<bool>& fell = mujoco ? row.ode_fell : row.mujoco_fell;
  if (!d) return std::nullopt;
  return std::make_pair(*d, fell.value_or(true));
}

bool keeps_walking(const SummaryRow& row, double distance, bool fell) {
  return is_walking_gait(row.distance, row.fell, row.episode_seconds) &&
         is_walking_gait(distance, fell, row.episode_seconds) && distance >= kKeepsWalking * row.distance;
}

bool keeps_walking_in_other_engine(const SummaryRow& row) {
  const auto other = other_engine_replay(row);
  return other && keeps_walking(row, other->first, other->second);
}

std::optional<int> transfer_cases_kept(const SummaryRow& row) {
  for (const auto& d : row.battery_distance)
    if (!d) return std::nullopt;
  int kept = keeps_walking_in_other_engine(row);
  for (std::size_t k = 0; k < kBatteryCases.size(); ++k)
    kept += keeps_walking(row, *row.battery_distance[k], row.battery_fell[k].value_or(true));
  return kept;
}

std::vector<SummaryRow> summarize_study(const fs::path& dir, std::vector<BestTilt>* tilts) {
  const Study study = load_study_directory(dir);
  std::vector<SummaryRow> rows;
  for (const StudyCell& cell : study_cells(study, dir)) {
    const StudyGroup& g = study.groups[static_cast<std::size_t>(cell.group)];
    const RunConfig& c = g.cells[static_cast<std::size_t>(cell.seed_index)];
    SummaryRow row;
    row.group = g.name;
    row.run = cell.name;
    row.seed = g.seeds[static_cast<std::size_t>(cell.seed_index)];
    row.terrain = to_string(c.world.terrain);
    row.coupling = to_string(c.world.cpg.coupling);
    row.engine = to_string(c.world.episode.engine);
    row.individuals = c.bp.individuals;
    row.generations = c.bp.generations;
    row.algorithm = c.bp.algorithm;
    row.budget = c.bp.budget;
    row.episode_seconds = c.world.episode.seconds;
    row.description = g.description;
    row.seed_from = g.seed_from;
    row.pool = g.pool;
    row.status = "not started";
    if (RunDirectory(cell.dir).holds_run()) {
      const report::RunData run = report::load_run(cell.dir);
      if (!run.generations.empty() && run.best) {
        row.generations_done = run.generations.back().generation;
        row.status = run_is_finished(cell.dir) ? "finished" : "unfinished";
        row.episodes = run.total_evaluations;
        row.simulated = run.total_simulated;
        row.wall_seconds = run.wall_seconds;
        BestTilt tilt;
        measure_best(run, study.battery, row, tilts ? &tilt : nullptr);
        if (tilts) tilts->push_back(std::move(tilt));
        row.episodes_to_walk = episodes_to_walk(run, row.episode_seconds);
      }
    }
    rows.push_back(std::move(row));
  }
  return rows;
}

std::string summary_csv(const std::vector<SummaryRow>& rows) {
  std::string out;
  for (std::size_t i = 0; i < columns().size(); ++i) {
    if (i) out += ',';
    out += columns()[i];
  }
  out += "\n";
  for (const auto& r : rows) {
    std::vector<std::string> cells = {
        r.group, r.run, std::to_string(r.seed), r.status, std::to_string(r.generations_done), r.terrain, r.coupling,
        r.engine, std::to_string(r.individuals), std::to_string(r.generations), std::to_string(r.episodes),
        std::to_string(r.simulated), format_number("%.3f", r.wall_seconds), num(r.best_fitness), std::to_string(r.joints),
        r.neurons_per_joint, std::to_string(r.total_neurons), num(r.distance), num(r.tilt), r.fell ? "1" : "0",
        num(r.cost_multiply_adds), num(r.cost_neurons), opt(r.period), opt(r.phase_p1_p3), opt(r.phase_p2_p4),
        opt(r.phase_p1_p2), r.open_loop_oscillates ? "1" : "0", num(r.open_loop_swing), opt(r.ode_distance),
        r.ode_fell ? (*r.ode_fell ? "1" : "0") : "", r.algorithm, std::to_string(r.budget), num(r.episode_seconds),
        r.episodes_to_walk ? std::to_string(*r.episodes_to_walk) : "", one_line(r.description), r.seed_from,
        opt(r.stride_hz), opt(r.duty_factor), opt(r.cost_of_transport), opt(r.slip_share), opt(r.mujoco_distance),
        r.mujoco_fell ? (*r.mujoco_fell ? "1" : "0") : ""};
    for (std::size_t k = 0; k < kBatteryCases.size(); ++k) {
      cells.push_back(opt(r.battery_distance[k]));
      cells.push_back(r.battery_fell[k] ? (*r.battery_fell[k] ? "1" : "0") : "");
    }
    cells.push_back(opt(r.pitch_return_slope));
    cells.push_back(r.pool);
    for (std::size_t i = 0; i < cells.size(); ++i) {
      if (i) out += ',';
      out += csv_field(cells[i]);
    }
    out += "\n";
  }
  return out;
}

std::vector<SummaryRow> parse_summary_csv(const std::string& text, const std::string& source) {
  std::istringstream in(text);
  std::string line;
  std::getline(in, line);
  // A summary written before the pool column (53) reads with no pools.
  const std::vector<std::string> header = split_csv(line);
  const bool has_pool = header == columns();
  if (!has_pool && header != std::vector<std::string>(columns().begin(), columns().end() - 1))
    throw_input_error(source, "header", "the columns of `quadevo study summarize` (docs/study.md)", line);
  const std::size_t width = header.size();
  std::vector<SummaryRow> rows;
  int n = 1;
  while (std::getline(in, line)) {
    ++n;
    if (line.empty()) continue;
    const std::vector<std::string> f = split_csv(line);
    const std::string where = "line " + std::to_string(n);
    if (f.size() != width) throw_input_error(source, where, std::to_string(width) + " fields", std::to_string(f.size()));
    auto d = [&](std::size_t i) {
      if (f[i].empty()) return static_cast<double>(NAN);
      try {
        return std::stod(f[i]);
      } catch (const std::exception&) {
        throw_input_error(source, where + ": " + columns()[i], "a number", "\"" + f[i] + "\"");
      }
    };
    auto o = [&](std::size_t i) -> std::optional<double> {
      if (f[i].empty()) return std::nullopt;
      return d(i);
    };
    SummaryRow r;
    r.group = f[0];
    r.run = f[1];
    r.seed = static_cast<std::uint64_t>(d(2));
    r.status = f[3];
    r.generations_done = static_cast<int>(d(4));
    r.terrain = f[5];
    r.coupling = f[6];
    r.engine = f[7];
    r.individuals = static_cast<int>(d(8));
    r.generations = static_cast<int>(d(9));
    r.episodes = static_cast<std::int64_t>(d(10));
    r.simulated = static_cast<std::int64_t>(d(11));
    r.wall_seconds = d(12);
    r.best_fitness = d(13);
    r.joints = static_cast<int>(d(14));
    r.neurons_per_joint = f[15];
    r.total_neurons = static_cast<int>(d(16));
    r.distance = d(17);
    r.tilt = d(18);
    r.fell = f[19] == "1";
    r.cost_multiply_adds = d(20);
    r.cost_neurons = d(21);
    r.period = o(22);
    r.phase_p1_p3 = o(23);
    r.phase_p2_p4 = o(24);
    r.phase_p1_p2 = o(25);
    r.open_loop_oscillates = f[26] == "1";
    r.open_loop_swing = d(27);
    r.ode_distance = o(28);
    if (!f[29].empty()) r.ode_fell = f[29] == "1";
    r.algorithm = f[30];
    r.budget = static_cast<std::int64_t>(d(31));
    r.episode_seconds = d(32);
    if (!f[33].empty()) r.episodes_to_walk = static_cast<std::int64_t>(d(33));
    r.description = f[34];
    r.seed_from = f[35];
    r.stride_hz = o(36);
    r.duty_factor = o(37);
    r.cost_of_transport = o(38);
    r.slip_share = o(39);
    r.mujoco_distance = o(40);
    if (!f[41].empty()) r.mujoco_fell = f[41] == "1";
    for (std::size_t k = 0; k < kBatteryCases.size(); ++k) {
      r.battery_distance[k] = o(42 + 2 * k);
      if (!f[43 + 2 * k].empty()) r.battery_fell[k] = f[43 + 2 * k] == "1";
    }
    r.pitch_return_slope = o(52);
    if (has_pool) r.pool = f[53];
    rows.push_back(std::move(r));
  }
  return rows;
}

// What each group is, from the study file: its description and the group
// its runs start from; nothing when no group has either.
std::string group_descriptions(const std::vector<SummaryRow>& rows) {
  std::string out;
  std::vector<std::string> seen;
  for (const SummaryRow& r : rows) {
    if (std::find(seen.begin(), seen.end(), r.group) != seen.end()) continue;
    seen.push_back(r.group);
    if (r.description.empty() && r.seed_from.empty()) continue;
    out += "- **" + r.group + "**: " + (r.description.empty() ? "" : r.description);
    if (!r.seed_from.empty())
      out += std::string(r.description.empty() ? "" : "; ") + "each run starts from the best of " + r.seed_from +
             "'s run of the same seed (seed_from)";
    out += "\n";
  }
  return out.empty() ? out : out + "\n";
}

std::string summary_markdown(const std::vector<SummaryRow>& rows, const std::string& title) {
  int finished = 0;
  for (const auto& r : rows) finished += r.status == "finished";
  std::string md = "# " + title + "\n\n";
  md += "Generated by `quadevo study summarize` from summary.csv (" + std::to_string(finished) + " of " +
        std::to_string(rows.size()) +
        " runs finished); do not edit. Values are mean ± sd [min–max] over the runs of a group that have at least "
        "one generation; an unfinished run counts with its best so far.\n\n";
  md += "## Groups\n\n" + group_descriptions(rows) + markdown_table(groups_table(rows));
  if (compares_optimisers(rows)) md += "\n## Optimisers\n\n" + kOptimiserNote + "\n\n" + markdown_table(optimiser_table(rows));
  if (has_battery(rows)) md += "\n## Transfer\n\n" + kTransferNote + "\n\n" + markdown_table(transfer_table(rows));
  if (has_pools(rows)) md += "\n### Transfer by pool\n\n" + kPoolNote + "\n\n" + markdown_table(transfer_pool_table(rows));
  md += "\n## The paper's findings\n\n" + markdown_table(claims_table(rows));
  md += "\n## Runs\n\n" + markdown_table(runs_table(rows));
  return md;
}

void write_study_summary(const fs::path& dir) {
  const Study study = load_study_directory(dir);
  std::vector<BestTilt> tilts;
  const std::vector<SummaryRow> rows = summarize_study(dir, &tilts);
  const std::string title = "Study " + (study.name.empty() ? dir.filename().string() : study.name);
  write_file_atomic(dir / "summary.csv", summary_csv(rows));
  write_file_atomic(dir / "summary.md", summary_markdown(rows, title));
  const std::vector<std::string> stems = write_figures(dir, study, tilts);

  std::string h = "<!doctype html>\n<html><head><meta charset=\"utf-8\"><title>" + report::html_escape(title) +
                  "</title>\n<style>body{font-family:sans-serif;margin:2em;max-width:90em}table{border-collapse:collapse;"
                  "margin:1em 0}td,th{border:1px solid #bbb;padding:.25em .5em;font-size:90%}th{background:#eee}"
                  "img{max-width:100%}</style></head><body>\n<h1>" + report::html_escape(title) + "</h1>\n";
  if (!study.description.empty()) h += "<p>" + report::html_escape(study.description) + "</p>\n";
  h += "<p>Made by <code>quadevo study summarize</code> from the run directories under runs/; the tables are "
       "summary.csv's (summary.md holds the same).</p>\n";
  h += "<h2>Groups</h2>\n" + html_table(groups_table(rows));
  if (compares_optimisers(rows))
    h += "<h2>Optimisers</h2>\n<p>" + report::html_escape(kOptimiserNote) + "</p>\n" + html_table(optimiser_table(rows));
  if (has_battery(rows))
    h += "<h2>Transfer</h2>\n<p>" + report::html_escape(kTransferNote) + "</p>\n" + html_table(transfer_table(rows));
  if (has_pools(rows))
    h += "<h3>Transfer by pool</h3>\n<p>" + report::html_escape(kPoolNote) + "</p>\n" + html_table(transfer_pool_table(rows));
  h += "<h2>The paper's findings</h2>\n" + html_table(claims_table(rows));
  for (const auto& s : stems) {
    if (fs::exists(dir / "figures" / (s + ".svg")))
      h += "<h2>" +
           std::string(s == "fitness"     ? "Best fitness against episodes"
                       : s == "structure" ? "Structure per generation (Fig. 6)"
                                          : "Every best's pitch and its return map (Figs. 10 and 11)") +
           "</h2>\n<img src=\"figures/" + s + ".svg\" alt=\"" + s + "\">\n";
    else
      h += "<p>figures/" + s + ".gp and its CSVs are there, but gnuplot did not render them.</p>\n";
  }
  std::string runs_html = html_table(runs_table(rows));
  // Link each run's report where one was made (quadevo report DIR/runs/RUN).
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const fs::path report = dir / "runs" / rows[i].run / "report" / "index.html";
    const std::string cell = "<td>" + report::html_escape(rows[i].run) + "</td>";
    const auto at = runs_html.find(cell);
    if (at != std::string::npos && fs::exists(report))
      runs_html.replace(at, cell.size(), "<td><a href=\"runs/" + report::html_escape(rows[i].run) + "/report/index.html\">" +
                                             report::html_escape(rows[i].run) + "</a></td>");
  }
  h += "<h2>Runs</h2>\n" + runs_html + "</body></html>\n";
  write_file_atomic(dir / "index.html", h);
}

}  // namespace quadevo
