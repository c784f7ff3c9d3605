#include "study/summary_figures.hpp"
#include "study/summary_tables.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>

#include "core/files.hpp"
#include "report/tools.hpp"
#include "report/figures.hpp"
#include "report/run_data.hpp"
#include "bp/run.hpp"
#include "sim/terrain.hpp"

namespace quadevo::summary {

namespace fs = std::filesystem;

namespace {

std::string gnuplot_string(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

// Best fitness within e episodes of each run, at every e where some run of
// the group finished a generation; a run counts from its first generation
// until its last, and on to the end if it is finished (its budget is spent).
struct FitnessCurve {
  std::vector<std::int64_t> episodes;  // cumulative, per generation
  std::vector<double> best;            // best so far
  bool finished = false;
};

FitnessCurve fitness_curve(const report::RunData& run) {
  FitnessCurve c;
  std::int64_t sum = 0;
  double best = INFINITY;
  for (const report::GenerationRow& g : run.generations) {
    sum += g.evaluations;
    if (std::isfinite(g.best)) best = std::min(best, g.best);
    c.episodes.push_back(sum);
    c.best.push_back(best);
  }
  try {
    c.finished = run_is_finished(run.dir);
  } catch (const std::exception&) {
    c.finished = false;  // a damaged checkpoint: the curve stops at its last generation
  }
  return c;
}

// `lowest`: lowered to the smallest first-quartile value written.
std::string fitness_csv(const std::vector<FitnessCurve>& curves, double& lowest) {
  std::vector<std::int64_t> at;
  for (const auto& c : curves) at.insert(at.end(), c.episodes.begin(), c.episodes.end());
  std::sort(at.begin(), at.end());
  at.erase(std::unique(at.begin(), at.end()), at.end());
  // Each value holds until the next point: a row with the old values at the
  // new point first, so that the band and the median draw as steps.
  std::string out = "episodes,fitness_median,fitness_q1,fitness_q3,runs\n", held;
  for (std::int64_t e : at) {
    std::vector<double> v;
    for (const auto& c : curves) {
      if (c.episodes.empty() || c.episodes.front() > e || (!c.finished && c.episodes.back() < e)) continue;
      const auto k = std::upper_bound(c.episodes.begin(), c.episodes.end(), e) - c.episodes.begin() - 1;
      v.push_back(c.best[static_cast<std::size_t>(k)]);
    }
    if (std::isfinite(quantile(v, 0.25))) lowest = std::min(lowest, quantile(v, 0.25));
    const std::string values = num(quantile(v, 0.5)) + "," + num(quantile(v, 0.25)) + "," + num(quantile(v, 0.75)) + "," +
                               std::to_string(v.size()) + "\n";
    if (!held.empty() && held != values) out += std::to_string(e) + "," + held;
    out += std::to_string(e) + "," + values;
    held = values;
  }
  return out;
}

// Fig. 6 over the seeds: joints and neurons of the best per generation, median and range.
std::string structure_csv(const std::vector<std::vector<report::GenerationRow>>& runs) {
  std::size_t longest = 0;
  for (const auto& r : runs) longest = std::max(longest, r.size());
  std::string st = "generation,joints_median,joints_min,joints_max,neurons_median,neurons_min,neurons_max\n";
  for (std::size_t k = 0; k < longest; ++k) {
    std::vector<double> joints, neurons;
    for (const auto& r : runs) {
      if (k >= r.size()) continue;
      joints.push_back(r[k].joints);
      neurons.push_back(r[k].total_neurons);
    }
    st += std::to_string(k) + "," + num(quantile(joints, 0.5)) + "," + num(quantile(joints, 0.0)) + "," +
          num(quantile(joints, 1.0)) + "," + num(quantile(neurons, 0.5)) + "," + num(quantile(neurons, 0.0)) + "," +
          num(quantile(neurons, 1.0)) + "\n";
  }
  return st;
}

// The fitness figure's script: one panel per terrain (in `terrains`' order),
// two panels a row. Fitness goes below 0 when a gait beats the target speed;
// a log scale cannot show that, so such studies get a linear one cut at 50
// (above it every gait fell: the fall penalty is far larger).
std::string fitness_script(const std::string& head, const std::vector<std::string>& terrains,
                           const std::map<std::string, std::string>& plots, double lowest, int columns, int rows) {
  const std::string title = "Best fitness against episodes: median and interquartile range over the seeds";
  const bool panels = terrains.size() > 1;
  std::string gp = head + "set xlabel 'episodes requested'\nset ylabel 'best fitness (lower is better)'\n" +
                   (lowest > 0.0 ? std::string("set logscale y\n")
                                 : "set yrange [" + format_number("%.0f", std::floor(lowest) - 1.0) +
                                       ":50]\nset label 'falls: off the top' at graph 0.02, graph 0.96\n");
  if (panels)
    gp += "set multiplot layout " + std::to_string(rows) + "," + std::to_string(columns) + " title '" + title + "'\n";
  for (const std::string& terrain : terrains)
    gp += "set title " + gnuplot_string(panels ? terrain : title) + "\n" + plots.at(terrain) + "\n";
  if (panels) gp += "unset multiplot\n";
  return gp;
}

}  // namespace

// CSVs per group and two gnuplot scripts; returns the figure stems.
std::vector<std::string> write_figures(const fs::path& dir, const Study& study) {
  const fs::path figs = dir / "figures";
  fs::create_directories(figs);
  std::string structure_plot;
  std::vector<std::string> terrains;                 // in the study's order
  std::map<std::string, std::string> fitness_plots;  // terrain -> plot command
  std::map<std::string, int> in_panel;               // terrain -> groups plotted
  int index = 0;
  double lowest = INFINITY;  // fitness
  for (const StudyGroup& g : study.groups) {
    std::vector<std::vector<report::GenerationRow>> runs;
    std::vector<FitnessCurve> curves;
    for (std::uint64_t seed : g.seeds) {
      const fs::path run = dir / "runs" / (g.name + "-s" + std::to_string(seed));
      if (!fs::is_directory(run)) continue;
      const report::RunData data = report::load_run(run);
      if (data.generations.empty()) continue;
      runs.push_back(data.generations);
      curves.push_back(fitness_curve(data));
    }
    const std::string fit_csv = "fitness_" + g.name + ".csv", st_csv = "structure_" + g.name + ".csv";
    if (runs.empty()) {
      // A group whose runs were deleted (to be run again) plots nothing: its old CSVs go too.
      fs::remove(figs / fit_csv);
      fs::remove(figs / st_csv);
      continue;
    }
    write_file_atomic(figs / fit_csv, fitness_csv(curves, lowest));
    write_file_atomic(figs / st_csv, structure_csv(runs));

    const std::string terrain = to_string(g.cells.front().world.terrain);
    if (std::find(terrains.begin(), terrains.end(), terrain) == terrains.end()) terrains.push_back(terrain);
    std::string& fit_plot = fitness_plots[terrain];
    const std::string fit_colour = std::to_string(in_panel[terrain]++ % 8 + 1);
    fit_plot += (fit_plot.empty() ? "plot " : ", \\\n     ") + gnuplot_string(fit_csv) +
                " using 1:3:4 with filledcurves lc " + fit_colour + " fs transparent solid 0.2 notitle, " +
                gnuplot_string(fit_csv) + " using 1:2 with lines lw 2 lc " + fit_colour + " title " +
                gnuplot_string(g.name);
    const std::string colour = std::to_string(index++ % 8 + 1);
    structure_plot += (structure_plot.empty() ? "plot " : ", \\\n     ") + gnuplot_string(st_csv) +
                      " using 1:6:7 with filledcurves lc " + colour + " fs transparent solid 0.15 notitle, " +
                      gnuplot_string(st_csv) + " using 1:5 with lines lw 2 lc " + colour + " title " +
                      gnuplot_string(g.name + " neurons") + ", " + gnuplot_string(st_csv) +
                      " using 1:2 axes x1y2 with steps dt 2 lc " + colour + " title " + gnuplot_string(g.name + " joints");
  }
  std::vector<std::string> stems;
  if (terrains.empty()) return stems;
  const std::string head = "set datafile separator ','\nset key outside right\nset grid\n";
  const int columns = terrains.size() > 1 ? 2 : 1, rows = (static_cast<int>(terrains.size()) + columns - 1) / columns;
  write_file_atomic(figs / "fitness.gp", fitness_script(head, terrains, fitness_plots, lowest, columns, rows));
  write_file_atomic(figs / "structure.gp",
                    head + "set xlabel 'generation'\nset ylabel 'neurons of the best bacterium (4 legs)'\n"
                           "set y2label 'joints per leg'\nset y2range [0:4.5]\nset y2tics 1\nset ytics nomirror\n"
                           "set title 'Fig. 6 over the seeds: structure of the best bacterium, median and range'\n" +
                        structure_plot + "\n");
  stems = {"fitness", "structure"};
  if (!report::find_program("gnuplot")) return stems;
  for (const auto& s : stems) {
    try {
      report::render_gnuplot(figs, s, s == "fitness" ? (columns == 2 ? 1600 : 1100) : 1100,
                             s == "fitness" ? std::max(600, 450 * rows) : 600);
    } catch (const std::exception&) {
      // The CSVs and the script stay; the page says the picture is missing.
    }
  }
  return stems;
}

}  // namespace quadevo::summary
