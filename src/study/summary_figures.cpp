#include "study/summary_figures.hpp"
#include "study/summary_tables.hpp"

#include <algorithm>
#include <cmath>
#include <iterator>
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

// Degrees to 0.01: finer than any sensor, and a third of the file.
std::string value_or_nan(double x) { return std::isfinite(x) ? format_number("%.2f", x) : "NaN"; }

// Fig. 10 of a group's bests: t (s) and one pitch column (deg) per run; NaN
// where a run's episode is shorter.
std::string tilt_csv(const std::vector<const BestTilt*>& bests) {
  std::string out = "t_s";
  std::size_t rows = 0;
  double from = INFINITY, dt = 0.0;
  for (const BestTilt* b : bests) {
    out += ',';
    out += b->run;
    out += ".pitch_deg";
    rows = std::max(rows, b->pitch_deg.size());
    from = std::min(from, b->from);
    dt = b->dt;
  }
  out += "\n";
  for (std::size_t k = 0; k < rows; ++k) {
    out += format_number("%.2f", from + static_cast<double>(k) * dt);
    for (const BestTilt* b : bests) {
      out += ',';
      out += k < b->pitch_deg.size() ? value_or_nan(b->pitch_deg[k]) : "NaN";
    }
    out += "\n";
  }
  return out;
}

// Fig. 11 of a group's bests: per run the pitch maxima p_k and p_k+1 (deg).
std::string return_csv(const std::vector<const BestTilt*>& bests) {
  std::string out = "k";
  std::size_t rows = 0;
  for (const BestTilt* b : bests) {
    for (const char* column : {".max_deg", ".next_max_deg"}) {
      out += ',';
      out += b->run;
      out += column;
    }
    if (b->maxima_deg.size() > 1) rows = std::max(rows, b->maxima_deg.size() - 1);
  }
  out += "\n";
  for (std::size_t k = 0; k < rows; ++k) {
    out += std::to_string(k);
    for (const BestTilt* b : bests) {
      const bool pair = k + 1 < b->maxima_deg.size();
      out += ',';
      out += pair ? value_or_nan(b->maxima_deg[k]) : "NaN";
      out += ',';
      out += pair ? value_or_nan(b->maxima_deg[k + 1]) : "NaN";
    }
    out += "\n";
  }
  return out;
}

// Writes the stability figure's CSVs and script (one row of two panels per
// group with replayed bests); returns its number of rows (0: no figure).
int write_stability(const fs::path& figs, const Study& study, const std::vector<BestTilt>& tilts) {
  std::string gp;
  int rows = 0;
  for (const StudyGroup& g : study.groups) {
    std::vector<const BestTilt*> bests;
    for (const BestTilt& t : tilts)
      if (t.group == g.name && !t.pitch_deg.empty()) bests.push_back(&t);
    const std::string tilt_file = "tilt_" + g.name + ".csv", return_file = "return_" + g.name + ".csv";
    if (bests.empty()) {
      fs::remove(figs / tilt_file);
      fs::remove(figs / return_file);
      continue;
    }
    write_file_atomic(figs / tilt_file, tilt_csv(bests));
    write_file_atomic(figs / return_file, return_csv(bests));
    ++rows;
    // Both axes of the return map over the group's maxima, so the dashed
    // line p_k+1 = p_k is the diagonal of the panel.
    double lo = INFINITY, hi = -INFINITY;
    for (const BestTilt* b : bests)
      if (b->maxima_deg.size() > 1)
        for (double m : b->maxima_deg) {
          lo = std::min(lo, m);
          hi = std::max(hi, m);
        }
    const double pad = std::isfinite(lo) ? std::max(0.05 * (hi - lo), 0.1) : 0.0;
    const std::string range = std::isfinite(lo) ? "[" + format_number("%.2f", lo - pad) + ":" +
                                                      format_number("%.2f", hi + pad) + "]"
                                                : "[-1:1]";
    std::string left, right = "plot x with lines dt 2 lc rgb '#888888' notitle";
    for (std::size_t i = 0; i < bests.size(); ++i) {
      // The key names the seed: the panel's title names the group.
      const std::string title =
          gnuplot_string(bests[i]->run.substr(std::min(bests[i]->run.size(), g.name.size() + 1)));
      left += (i ? ", \\\n     " : "plot ") + gnuplot_string(tilt_file) + " using 1:" + std::to_string(i + 2) +
              " with lines lw 1 " + series_line_style(i) + " title " + title;
      // A best without two maxima (it does not rock) has no point to draw.
      if (bests[i]->maxima_deg.size() < 2) continue;
      right += ", \\\n     " + gnuplot_string(return_file) + " using " + std::to_string(2 * i + 2) + ":" +
               std::to_string(2 * i + 3) + " with points " + series_point_style(i) + " title " + title;
    }
    gp += "set title " + gnuplot_string(g.name + ": pitch, the last 3 s (Fig. 10)") +
          "\nset xlabel 't (s)'\nset ylabel 'pitch (deg)'\nset autoscale xy\n" + left + "\n";
    gp += "set title " + gnuplot_string(g.name + ": p_{k+1} against p_k, the pitch maxima (Fig. 11)") +
          "\nset xlabel 'p_k (deg)'\nset ylabel 'p_{k+1} (deg)'\nset xrange " + range + "\nset yrange " + range +
          "\n" + right + "\n";
  }
  if (rows == 0) {  // nothing replayed: no figure, and none left from an earlier summary
    fs::remove(figs / "stability.gp");
    fs::remove(figs / "stability.svg");
    return 0;
  }
  write_file_atomic(figs / "stability.gp",
                    "# Every best replayed in its run's world: its pitch (Fig. 10) and the return map of its\n"
                    "# pitch maxima (Fig. 11; on the dashed line a maximum repeats the one before).\n"
                    "set datafile separator ','\nset key inside top right horizontal samplen 1 font ',9'\n"
                    "set multiplot layout " +
                        std::to_string(rows) + ",2\n" + gp + "unset multiplot\n");
  return rows;
}

}  // namespace

std::string series_line_style(std::size_t i) {
  // Solid, then gnuplot's dash-dot, dotted and dash-dot-dot; past those (its
  // numbered types repeat) dashes that grow by 4 units a round.
  static constexpr const char* kDash[] = {"", " dt 4", " dt 3", " dt 5"};
  const std::size_t round = i / 8;
  const std::string dash =
      round < std::size(kDash) ? kDash[round] : " dt (" + std::to_string(4 * round) + ",4)";
  return "lc " + std::to_string(i % 8 + 1) + dash;
}

std::string series_point_style(std::size_t i) {
  // Filled circle, square, up and down triangle, diamond, pentagon.
  static constexpr int kPoint[] = {7, 5, 9, 11, 13, 15};
  return "pt " + std::to_string(kPoint[(i / 8) % std::size(kPoint)]) + " ps 0.6 lc " + std::to_string(i % 8 + 1);
}

// CSVs per group and two gnuplot scripts; returns the figure stems.
std::vector<std::string> write_figures(const fs::path& dir, const Study& study, const std::vector<BestTilt>& tilts) {
  const fs::path figs = dir / "figures";
  fs::create_directories(figs);
  std::string structure_plot;
  std::vector<std::string> terrains;                 // in the study's order
  std::map<std::string, std::string> fitness_plots;  // terrain -> plot command
  std::map<std::string, std::size_t> in_panel;       // terrain -> groups plotted
  std::size_t index = 0;  // series of the structure figure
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
    const std::size_t in_terrain = in_panel[terrain]++;
    const std::string fit_colour = std::to_string(in_terrain % 8 + 1);
    fit_plot += (fit_plot.empty() ? "plot " : ", \\\n     ") + gnuplot_string(fit_csv) +
                " using 1:3:4 with filledcurves lc " + fit_colour + " fs transparent solid 0.2 notitle, " +
                gnuplot_string(fit_csv) + " using 1:2 with lines lw 2 " + series_line_style(in_terrain) + " title " +
                gnuplot_string(g.name);
    const std::size_t series = index++;
    const std::string colour = std::to_string(series % 8 + 1);
    structure_plot += (structure_plot.empty() ? "plot " : ", \\\n     ") + gnuplot_string(st_csv) +
                      " using 1:6:7 with filledcurves lc " + colour + " fs transparent solid 0.15 notitle, " +
                      gnuplot_string(st_csv) + " using 1:5 with lines lw 2 " + series_line_style(series) + " title " +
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
  const int stability_rows = write_stability(figs, study, tilts);
  if (stability_rows > 0) stems.push_back("stability");
  if (!report::find_program("gnuplot")) return stems;
  for (const auto& s : stems) {
    try {
      const int width = s == "fitness" ? (columns == 2 ? 1600 : 1100) : s == "stability" ? 1400 : 1100;
      const int height = s == "fitness" ? std::max(600, 450 * rows) : s == "stability" ? 80 + 240 * stability_rows : 600;
      // The stability figure is an SVG alone: a tall picture of many small
      // panels, whose text git compresses and a PNG's pixels it cannot.
      if (s == "stability") fs::remove(figs / "stability.png");
      report::render_gnuplot(figs, s, width, height, s != "stability");
    } catch (const std::exception&) {
      // The CSVs and the script stay; the page says the picture is missing.
    }
  }
  return stems;
}

}  // namespace quadevo::summary
