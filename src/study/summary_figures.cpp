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

namespace quadevo::summary {

namespace fs = std::filesystem;

namespace {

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

}  // namespace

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


}  // namespace quadevo::summary
