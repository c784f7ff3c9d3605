#include "study/summary.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>

#include "core/error.hpp"
#include "core/files.hpp"
#include "cpg/oscillator.hpp"
#include "genome/expand.hpp"
#include "report/analysis.hpp"
#include "report/figures.hpp"
#include "report/replay.hpp"
#include "report/run_data.hpp"
#include "report/tools.hpp"
#include "sim/terrain.hpp"
#include "study/study.hpp"

namespace quadevo {

namespace fs = std::filesystem;

namespace {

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

void measure_best(const report::RunData& run, SummaryRow& row) {
  const Genome& genome = run.best->genome;
  const Network net = expand(genome);
  const World& world = run.config.world;
  row.joints = genome.joint_count();
  row.neurons_per_joint = genome.neurons_per_joint_text();
  row.total_neurons = net.neuron_count();
  const NetworkCost cost = network_cost(net, world.cpg.substeps), conv = conventional_cost(world.cpg.substeps);
  row.cost_multiply_adds = static_cast<double>(cost.multiply_adds) / static_cast<double>(conv.multiply_adds);
  row.cost_neurons = net.neuron_count() / 24.0;

  EpisodeRunner runner(world);
  report::Episode ep;
  ep.label = "the run's terrain";
  ep.terrain = to_string(world.terrain);
  ep.dt = world.episode.control_dt;
  ep.result = runner.run(net, &ep.trace);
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
  open_loop(net, world.cpg, world.episode.control_dt, row);
  if (world.episode.engine == PhysicsEngine::kMuJoCo) {
    World ode = world;
    ode.episode.engine = PhysicsEngine::kOde;
    EpisodeRunner ode_runner(ode);
    const EpisodeResult r = ode_runner.run(net);
    row.ode_distance = r.distance;
    row.ode_fell = r.fell || r.diverged;
  }
}

// ---- CSV -----------------------------------------------------------------------

const std::vector<std::string>& columns() {
  static const std::vector<std::string> c = {
      "group", "run", "seed", "status", "generations_done", "terrain", "coupling", "engine", "individuals",
      "generations", "episodes", "simulated", "wall_seconds", "best_fitness", "joints", "neurons_per_joint",
      "total_neurons", "distance", "tilt", "fell", "cost_multiply_adds", "cost_neurons", "period", "phase_p1_p3",
      "phase_p2_p4", "phase_p1_p2", "open_loop_oscillates", "open_loop_swing", "ode_distance", "ode_fell"};
  return c;
}

std::string opt(const std::optional<double>& x) { return x ? format_double(*x) : ""; }
std::string num(double x) { return std::isnan(x) ? "" : format_double(x); }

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

// ---- statistics ------------------------------------------------------------

struct Stats {
  int n = 0;
  double mean = NAN, sd = NAN, min = NAN, max = NAN;
};
Stats stats_of(const std::vector<double>& xs) {
  Stats s;
  std::vector<double> v;
  for (double x : xs)
    if (std::isfinite(x)) v.push_back(x);
  s.n = static_cast<int>(v.size());
  if (v.empty()) return s;
  double sum = 0.0;
  for (double x : v) sum += x;
  s.mean = sum / s.n;
  double ss = 0.0;
  for (double x : v) ss += (x - s.mean) * (x - s.mean);
  s.sd = s.n > 1 ? std::sqrt(ss / (s.n - 1)) : 0.0;
  s.min = *std::min_element(v.begin(), v.end());
  s.max = *std::max_element(v.begin(), v.end());
  return s;
}

std::string fmt(const char* f, double x) { return std::isfinite(x) ? format_number(f, x) : "–"; }

// "mean ± sd [min–max]" with printf format f; "–" without data.
std::string stat_text(const Stats& s, const char* f) {
  if (s.n == 0) return "–";
  if (s.n == 1) return fmt(f, s.mean);
  return fmt(f, s.mean) + " ± " + fmt(f, s.sd) + " [" + fmt(f, s.min) + "–" + fmt(f, s.max) + "]";
}

using Table = std::vector<std::vector<std::string>>;  // first row: header

std::string markdown_table(const Table& t) {
  std::string out;
  for (std::size_t r = 0; r < t.size(); ++r) {
    out += "|";
    for (const auto& cell : t[r]) out += " " + cell + " |";
    out += "\n";
    if (r == 0) {
      out += "|";
      for (std::size_t c = 0; c < t[0].size(); ++c) out += " --- |";
      out += "\n";
    }
  }
  return out;
}

std::string html_table(const Table& t) {
  std::string out = "<table>\n";
  for (std::size_t r = 0; r < t.size(); ++r) {
    out += "<tr>";
    for (const auto& cell : t[r]) out += (r == 0 ? "<th>" : "<td>") + report::html_escape(cell) + (r == 0 ? "</th>" : "</td>");
    out += "</tr>\n";
  }
  return out + "</table>\n";
}

std::vector<std::string> group_order(const std::vector<SummaryRow>& rows) {
  std::vector<std::string> order;
  for (const auto& r : rows)
    if (std::find(order.begin(), order.end(), r.group) == order.end()) order.push_back(r.group);
  return order;
}

std::vector<const SummaryRow*> measured_rows(const std::vector<SummaryRow>& rows, const std::string& group) {
  std::vector<const SummaryRow*> out;
  for (const auto& r : rows)
    if (r.group == group && r.generations_done >= 0) out.push_back(&r);
  return out;
}

template <class F>
Stats stat(const std::vector<const SummaryRow*>& rows, F f) {
  std::vector<double> v;
  for (const SummaryRow* r : rows) v.push_back(f(*r));
  return stats_of(v);
}

Table groups_table(const std::vector<SummaryRow>& rows) {
  Table t = {{"group", "terrain", "coupling", "engine", "budget (N_ind × N_gen)", "runs finished", "best fitness",
              "distance (m)", "tilt (°)", "falls", "joints", "neurons (4 legs)", "neurons / 24", "multiply-adds / conventional",
              "oscillates open loop"}};
  for (const std::string& g : group_order(rows)) {
    const auto rs = measured_rows(rows, g);
    const SummaryRow* first = nullptr;
    int total = 0, finished = 0;
    for (const auto& r : rows)
      if (r.group == g) {
        if (!first) first = &r;
        ++total;
        finished += r.status == "finished";
      }
    int falls = 0, osc = 0;
    for (const SummaryRow* r : rs) {
      falls += r->fell;
      osc += r->open_loop_oscillates;
    }
    const std::string n = std::to_string(rs.size());
    t.push_back({g, first->terrain, first->coupling, first->engine,
                 std::to_string(first->individuals) + " × " + std::to_string(first->generations),
                 std::to_string(finished) + " of " + std::to_string(total),
                 stat_text(stat(rs, [](const SummaryRow& r) { return r.best_fitness; }), "%.2f"),
                 stat_text(stat(rs, [](const SummaryRow& r) { return r.distance; }), "%.2f"),
                 stat_text(stat(rs, [](const SummaryRow& r) { return r.tilt; }), "%.1f"),
                 rs.empty() ? "–" : std::to_string(falls) + " of " + n,
                 stat_text(stat(rs, [](const SummaryRow& r) { return static_cast<double>(r.joints); }), "%.1f"),
                 stat_text(stat(rs, [](const SummaryRow& r) { return static_cast<double>(r.total_neurons); }), "%.1f"),
                 stat_text(stat(rs, [](const SummaryRow& r) { return r.cost_neurons; }), "%.2f"),
                 stat_text(stat(rs, [](const SummaryRow& r) { return r.cost_multiply_adds; }), "%.2f"),
                 rs.empty() ? "–" : std::to_string(osc) + " of " + n});
  }
  return t;
}

std::string opt_text(const std::optional<double>& x, const char* f) { return x ? fmt(f, *x) : "–"; }

Table runs_table(const std::vector<SummaryRow>& rows) {
  Table t = {{"run", "status", "generations", "episodes (simulated)", "wall", "best fitness", "structure", "distance (m)",
              "tilt (°)", "fell", "phase P1–P3, P2–P4, P1–P2 (cycles)", "in ODE"}};
  for (const auto& r : rows) {
    if (r.generations_done < 0) {
      t.push_back({r.run, r.status, "–", "–", "–", "–", "–", "–", "–", "–", "–", "–"});
      continue;
    }
    t.push_back({r.run, r.status, std::to_string(r.generations_done) + " of " + std::to_string(r.generations),
                 std::to_string(r.episodes) + " (" + std::to_string(r.simulated) + ")",
                 fmt("%.0f s", r.wall_seconds), fmt("%.3f", r.best_fitness),
                 std::to_string(r.joints) + " joints, " + r.neurons_per_joint + " (" + std::to_string(r.total_neurons) + ")",
                 fmt("%.2f", r.distance), fmt("%.1f", r.tilt), r.fell ? "yes" : "no",
                 opt_text(r.phase_p1_p3, "%.2f") + ", " + opt_text(r.phase_p2_p4, "%.2f") + ", " + opt_text(r.phase_p1_p2, "%.2f"),
                 r.ode_distance ? fmt("%.2f m", *r.ode_distance) + (*r.ode_fell ? ", fell" : "") : "–"});
  }
  return t;
}

// The paper's findings, against the rows of the groups on their terrains.
Table claims_table(const std::vector<SummaryRow>& rows) {
  Table t = {{"paper's finding", "group", "measured (mean ± sd, n)", "verdict"}};
  auto share = [](int k, std::size_t n) { return std::to_string(k) + " of " + std::to_string(n); };
  auto verdict = [](int k, std::size_t n) {
    if (n == 0) return std::string("not run");
    if (k == static_cast<int>(n)) return std::string("reproduced");
    return k > 0 ? std::string("partly reproduced") : std::string("not reproduced");
  };
  for (const std::string& g : group_order(rows)) {
    const auto rs = measured_rows(rows, g);
    if (rs.empty()) continue;
    const std::string terrain = rs.front()->terrain;
    const std::size_t n = rs.size();
    if (terrain == "flat") {
      int two = 0, two_two = 0;
      for (const SummaryRow* r : rs) {
        two += r->joints == 2;
        two_two += r->neurons_per_joint == "2;2";
      }
      t.push_back({"flat: 2 joints per leg (hip-x, knee)", g,
                   stat_text(stat(rs, [](const SummaryRow& r) { return static_cast<double>(r.joints); }), "%.2f") +
                       " joints; 2 joints in " + share(two, n),
                   verdict(two, n)});
      t.push_back({"flat: 2 + 2 neurons, 16 in all", g,
                   stat_text(stat(rs, [](const SummaryRow& r) { return static_cast<double>(r.total_neurons); }), "%.1f") +
                       " neurons; 2;2 in " + share(two_two, n),
                   verdict(two_two, n)});
      int walk = 0;
      for (const SummaryRow* r : rs) {
        walk += r->phase_p1_p3 && r->phase_p2_p4 &&
                std::min(*r->phase_p1_p3, 1 - *r->phase_p1_p3) < 0.125 && std::min(*r->phase_p2_p4, 1 - *r->phase_p2_p4) < 0.125;
      }
      t.push_back({"flat: P1 and P3 in phase, P2 and P4 nearly so (Fig. 7)", g,
                   "within 1/8 cycle in " + share(walk, n), verdict(walk, n)});
    } else if (terrain.rfind("rough", 0) == 0 && terrain.find("slope") == std::string::npos) {
      int three = 0, sixteen = 0;
      for (const SummaryRow* r : rs) {
        three += r->joints == 3;
        sixteen += r->total_neurons == 16;
      }
      t.push_back({"rough: 3 joints per leg", g,
                   stat_text(stat(rs, [](const SummaryRow& r) { return static_cast<double>(r.joints); }), "%.2f") +
                       " joints; 3 in " + share(three, n),
                   verdict(three, n)});
      t.push_back({"rough: 16 motor neurons", g,
                   stat_text(stat(rs, [](const SummaryRow& r) { return static_cast<double>(r.total_neurons); }), "%.1f") +
                       " neurons; 16 in " + share(sixteen, n),
                   verdict(sixteen, n)});
    }
    if (terrain.find("slope") != std::string::npos) {
      int climbs = 0;
      for (const SummaryRow* r : rs) climbs += !r->fell && r->distance >= 0.5;  // >= 5 cm/s over 10 s
      t.push_back({"walks up the slope (Fig. 5)", g, "≥ 0.5 m up without a fall in " + share(climbs, n), verdict(climbs, n)});
    }
    int cheap = 0;
    for (const SummaryRow* r : rs) cheap += r->cost_neurons <= 0.67 + 1e-9;
    t.push_back({"cost reduced to 67 % (16 of 24 neurons)", g,
                 stat_text(stat(rs, [](const SummaryRow& r) { return r.cost_neurons; }), "%.2f") + " of 24 neurons; " +
                     stat_text(stat(rs, [](const SummaryRow& r) { return r.cost_multiply_adds; }), "%.2f") +
                     " of the conventional multiply-adds; ≤ 67 % of the neurons in " + share(cheap, n),
                 verdict(cheap, n)});
  }
  return t;
}

// ---- figures over the seeds --------------------------------------------------

double quantile(std::vector<double> v, double q) {
  v.erase(std::remove_if(v.begin(), v.end(), [](double x) { return !std::isfinite(x); }), v.end());
  if (v.empty()) return NAN;
  std::sort(v.begin(), v.end());
  const double at = q * static_cast<double>(v.size() - 1);
  const auto lo = static_cast<std::size_t>(std::floor(at));
  const std::size_t hi = std::min(lo + 1, v.size() - 1);
  return v[lo] + (at - static_cast<double>(lo)) * (v[hi] - v[lo]);
}

std::string gnuplot_string(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

// CSVs per group and two gnuplot scripts; returns the figure stems.
std::vector<std::string> write_figures(const fs::path& dir, const Study& study) {
  const fs::path figs = dir / "figures";
  fs::create_directories(figs);
  std::string fit_plot, structure_plot;
  int index = 0;
  for (const StudyGroup& g : study.groups) {
    std::vector<std::vector<report::GenerationRow>> runs;
    for (std::uint64_t seed : g.seeds) {
      const fs::path run = dir / "runs" / (g.name + "-s" + std::to_string(seed));
      if (!fs::is_directory(run)) continue;
      const report::RunData data = report::load_run(run);
      if (!data.generations.empty()) runs.push_back(data.generations);
    }
    if (runs.empty()) continue;
    std::size_t longest = 0;
    for (const auto& r : runs) longest = std::max(longest, r.size());
    std::string fit = "generation,episodes_median,fitness_median,fitness_q1,fitness_q3,runs\n";
    std::string st = "generation,joints_median,joints_min,joints_max,neurons_median,neurons_min,neurons_max\n";
    for (std::size_t k = 0; k < longest; ++k) {
      std::vector<double> episodes, fitness, joints, neurons;
      for (const auto& r : runs) {
        if (k >= r.size()) continue;
        std::int64_t sum = 0;
        for (std::size_t i = 0; i <= k; ++i) sum += r[i].evaluations;
        episodes.push_back(static_cast<double>(sum));
        fitness.push_back(r[k].best);
        joints.push_back(r[k].joints);
        neurons.push_back(r[k].total_neurons);
      }
      fit += std::to_string(runs.front()[std::min(k, runs.front().size() - 1)].generation) + "," +
             num(quantile(episodes, 0.5)) + "," + num(quantile(fitness, 0.5)) + "," + num(quantile(fitness, 0.25)) + "," +
             num(quantile(fitness, 0.75)) + "," + std::to_string(fitness.size()) + "\n";
      st += std::to_string(k) + "," + num(quantile(joints, 0.5)) + "," + num(quantile(joints, 0.0)) + "," +
            num(quantile(joints, 1.0)) + "," + num(quantile(neurons, 0.5)) + "," + num(quantile(neurons, 0.0)) + "," +
            num(quantile(neurons, 1.0)) + "\n";
    }
    const std::string fit_csv = "fitness_" + g.name + ".csv", st_csv = "structure_" + g.name + ".csv";
    write_file_atomic(figs / fit_csv, fit);
    write_file_atomic(figs / st_csv, st);
    const int colour = index % 8 + 1;
    const std::string sep = fit_plot.empty() ? "plot " : ", \\\n     ";
    fit_plot += sep + gnuplot_string(fit_csv) + " using 2:4:5 with filledcurves lc " + std::to_string(colour) +
                " fs transparent solid 0.2 notitle, " + gnuplot_string(fit_csv) + " using 2:3 with lines lw 2 lc " +
                std::to_string(colour) + " title " + gnuplot_string(g.name);
    const std::string sep2 = structure_plot.empty() ? "plot " : ", \\\n     ";
    structure_plot += sep2 + gnuplot_string(st_csv) + " using 1:6:7 with filledcurves lc " + std::to_string(colour) +
                      " fs transparent solid 0.15 notitle, " + gnuplot_string(st_csv) + " using 1:5 with lines lw 2 lc " +
                      std::to_string(colour) + " title " + gnuplot_string(g.name + " neurons") + ", " +
                      gnuplot_string(st_csv) + " using 1:2 axes x1y2 with steps dt 2 lc " + std::to_string(colour) +
                      " title " + gnuplot_string(g.name + " joints");
    ++index;
  }
  std::vector<std::string> stems;
  if (fit_plot.empty()) return stems;
  const std::string head = "set datafile separator ','\nset key outside right\nset grid\n";
  write_file_atomic(figs / "fitness.gp",
                    head + "set xlabel 'episodes requested (median over seeds)'\nset ylabel 'best fitness (lower is better)'\n"
                           "set logscale y\nset title 'Best fitness against episodes: median and interquartile range over the seeds'\n" +
                        fit_plot + "\n");
  write_file_atomic(figs / "structure.gp",
                    head + "set xlabel 'generation'\nset ylabel 'neurons of the best bacterium (4 legs)'\n"
                           "set y2label 'joints per leg'\nset y2range [0:4.5]\nset y2tics 1\nset ytics nomirror\n"
                           "set title 'Fig. 6 over the seeds: structure of the best bacterium, median and range'\n" +
                        structure_plot + "\n");
  stems = {"fitness", "structure"};
  if (!report::find_program("gnuplot")) return stems;
  for (const auto& s : stems) {
    try {
      report::render_gnuplot(figs, s, 1100, 600);
    } catch (const std::exception&) {
      // The CSVs and the script stay; the page says the picture is missing.
    }
  }
  return stems;
}

}  // namespace

std::vector<SummaryRow> summarize_study(const fs::path& dir) {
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
    row.status = "not started";
    if (fs::is_regular_file(cell.dir / "config.toml")) {
      const report::RunData run = report::load_run(cell.dir);
      if (!run.generations.empty() && run.best) {
        row.generations_done = run.generations.back().generation;
        row.status = row.generations_done >= run.config.bp.generations ? "finished" : "unfinished";
        row.episodes = run.total_evaluations;
        row.simulated = run.total_simulated;
        row.wall_seconds = run.wall_seconds;
        measure_best(run, row);
      }
    }
    rows.push_back(std::move(row));
  }
  return rows;
}

std::string summary_csv(const std::vector<SummaryRow>& rows) {
  std::string out;
  for (std::size_t i = 0; i < columns().size(); ++i) out += (i ? "," : "") + columns()[i];
  out += "\n";
  for (const auto& r : rows) {
    const std::vector<std::string> cells = {
        r.group, r.run, std::to_string(r.seed), r.status, std::to_string(r.generations_done), r.terrain, r.coupling,
        r.engine, std::to_string(r.individuals), std::to_string(r.generations), std::to_string(r.episodes),
        std::to_string(r.simulated), format_number("%.3f", r.wall_seconds), num(r.best_fitness), std::to_string(r.joints),
        r.neurons_per_joint, std::to_string(r.total_neurons), num(r.distance), num(r.tilt), r.fell ? "1" : "0",
        num(r.cost_multiply_adds), num(r.cost_neurons), opt(r.period), opt(r.phase_p1_p3), opt(r.phase_p2_p4),
        opt(r.phase_p1_p2), r.open_loop_oscillates ? "1" : "0", num(r.open_loop_swing), opt(r.ode_distance),
        r.ode_fell ? (*r.ode_fell ? "1" : "0") : ""};
    for (std::size_t i = 0; i < cells.size(); ++i) out += (i ? "," : "") + csv_field(cells[i]);
    out += "\n";
  }
  return out;
}

std::vector<SummaryRow> parse_summary_csv(const std::string& text, const std::string& source) {
  std::istringstream in(text);
  std::string line;
  std::getline(in, line);
  if (split_csv(line) != columns())
    throw_input_error(source, "header", "the columns of `quadevo study summarize` (docs/study.md)", line);
  std::vector<SummaryRow> rows;
  int n = 1;
  while (std::getline(in, line)) {
    ++n;
    if (line.empty()) continue;
    const std::vector<std::string> f = split_csv(line);
    const std::string where = "line " + std::to_string(n);
    if (f.size() != columns().size())
      throw_input_error(source, where, std::to_string(columns().size()) + " fields", std::to_string(f.size()));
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
    rows.push_back(std::move(r));
  }
  return rows;
}

std::string summary_markdown(const std::vector<SummaryRow>& rows, const std::string& title) {
  int finished = 0;
  for (const auto& r : rows) finished += r.status == "finished";
  std::string md = "# " + title + "\n\n";
  md += "Generated by `quadevo study summarize` from summary.csv (" + std::to_string(finished) + " of " +
        std::to_string(rows.size()) +
        " runs finished); do not edit. Values are mean ± sd [min–max] over the runs of a group that have at least "
        "one generation; an unfinished run counts with its best so far.\n\n";
  md += "## Groups\n\n" + markdown_table(groups_table(rows));
  md += "\n## The paper's findings\n\n" + markdown_table(claims_table(rows));
  md += "\n## Runs\n\n" + markdown_table(runs_table(rows));
  return md;
}

void write_study_summary(const fs::path& dir) {
  const Study study = load_study_directory(dir);
  const std::vector<SummaryRow> rows = summarize_study(dir);
  const std::string title = "Study " + (study.name.empty() ? dir.filename().string() : study.name);
  write_file_atomic(dir / "summary.csv", summary_csv(rows));
  write_file_atomic(dir / "summary.md", summary_markdown(rows, title));
  const std::vector<std::string> stems = write_figures(dir, study);

  std::string h = "<!doctype html>\n<html><head><meta charset=\"utf-8\"><title>" + report::html_escape(title) +
                  "</title>\n<style>body{font-family:sans-serif;margin:2em;max-width:90em}table{border-collapse:collapse;"
                  "margin:1em 0}td,th{border:1px solid #bbb;padding:.25em .5em;font-size:90%}th{background:#eee}"
                  "img{max-width:100%}</style></head><body>\n<h1>" + report::html_escape(title) + "</h1>\n";
  if (!study.description.empty()) h += "<p>" + report::html_escape(study.description) + "</p>\n";
  h += "<p>Made by <code>quadevo study summarize</code> from the run directories under runs/; the tables are "
       "summary.csv's (summary.md holds the same).</p>\n";
  h += "<h2>Groups</h2>\n" + html_table(groups_table(rows));
  h += "<h2>The paper's findings</h2>\n" + html_table(claims_table(rows));
  for (const auto& s : stems) {
    if (fs::exists(dir / "figures" / (s + ".svg")))
      h += "<h2>" + std::string(s == "fitness" ? "Best fitness against episodes" : "Structure per generation (Fig. 6)") +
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
