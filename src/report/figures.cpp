// The run and gait figures of the report: Fig. 6 (fitness and structure over
// the generations) and Fig. 7 (joint signals and phases); the rough-ground
// figures are in figures_rough.cpp, Fig. 8 in graphs.cpp.
#include "report/figures.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>

#include "core/files.hpp"
#include "report/plot_util.hpp"

namespace quadevo::report {

namespace fs = std::filesystem;

using namespace plot;  // NOLINT: the figure helpers (plot_util.hpp)

std::string evolved_joint_label(int joint) {
  static const char* names[kMaxEvolvedJoints] = {"hip-x", "knee", "hip-y", "ankle"};
  return (joint >= 0 && joint < kMaxEvolvedJoints) ? names[joint] : "joint?";
}

std::string leg_label(int leg) {
  static const char* names[kLegs] = {"P1 (front left)", "P2 (front right)", "P3 (hind left)", "P4 (hind right)"};
  return (leg >= 0 && leg < kLegs) ? names[leg] : "P?";
}

std::vector<double> Episode::column(const std::string& name) const {
  const auto it = std::find(trace.columns.begin(), trace.columns.end(), name);
  std::vector<double> out;
  if (it == trace.columns.end()) return out;
  const auto c = static_cast<std::size_t>(it - trace.columns.begin());
  out.reserve(trace.rows.size());
  for (const auto& r : trace.rows) out.push_back(c < r.size() ? r[c] : kNaN);
  return out;
}

std::vector<double> Episode::column_from(const std::string& name, double from) const {
  std::vector<double> all = column(name);
  const auto skip = static_cast<std::size_t>(std::max(0.0, std::ceil(from / dt - 1e-9)));
  if (skip >= all.size()) return {};
  return std::vector<double>(all.begin() + static_cast<std::ptrdiff_t>(skip), all.end());
}

std::vector<std::vector<std::vector<double>>> joint_signals_of(const Network& net, const Episode& ep) {
  const int J = net.evolved_joints;
  std::vector<std::vector<std::vector<double>>> theta(
      kLegs, std::vector<std::vector<double>>(static_cast<std::size_t>(J),
                                              std::vector<double>(ep.trace.rows.size(), 0.0)));
  for (int i = 0; i < net.neuron_count(); ++i) {
    const std::vector<double> y = ep.column(net.neuron_name(i) + ".y");
    const auto leg = static_cast<std::size_t>(net.leg[static_cast<std::size_t>(i)]);
    const auto j = static_cast<std::size_t>(net.joint[static_cast<std::size_t>(i)]);
    const double op = net.op[static_cast<std::size_t>(i)];
    for (std::size_t k = 0; k < y.size() && k < theta[leg][j].size(); ++k) theta[leg][j][k] += op * y[k];
  }
  return theta;
}

double transient_seconds(const Episode& ep) {
  const double length = static_cast<double>(ep.trace.rows.size()) * ep.dt;
  return std::min(2.0, 0.3 * length);
}

// ---- Fig. 6 ------------------------------------------------------------------

namespace {

// The best bacterium's structure per generation (Fig. 6's CSV); max_joints columns of neurons.
Csv structure_csv(const RunData& run, int max_joints) {
  Csv s;
  s.header = {"generation", "joints"};
  for (int j = 0; j < max_joints; ++j) s.header.push_back("neurons.joint" + std::to_string(j + 1));
  s.header.push_back("total_neurons");
  for (const auto& r : run.generations) {
    std::vector<double> row{static_cast<double>(r.generation), static_cast<double>(r.joints)};
    for (int j = 0; j < max_joints; ++j)
      row.push_back(j < static_cast<int>(r.neurons_per_joint.size()) ? r.neurons_per_joint[static_cast<std::size_t>(j)]
                                                                       : kNaN);
    row.push_back(r.total_neurons);
    s.rows.push_back(row);
  }
  return s;
}

Figure fig6_structure(const fs::path& dir, const RunData& run, const Csv& s, int max_joints, const std::string& xr) {
  Figure fig;
  fig.stem = "fig6_structure";
  fig.title = "Fig. 6: structure of the best bacterium over generations";
  fig.caption =
      "The number of evolved joints per leg and the number of neurons in each joint of the best bacterium of "
      "every generation (from generations.csv), and the network's total neuron count (right axis, 4 legs). "
      "Joint lines are shifted by a few hundredths so that equal counts do not hide each other.";
  fig.width = 1000;
  fig.height = 560;
  fig.data_files = {fig.stem + ".csv"};
  s.write(dir / fig.data_files[0]);
  std::string g = preamble(fig.stem, fig.title, fig.data_files);
  g += "set title " + gq(fig.title) + "\n" + xr;
  g += "set xlabel 'generation'\nset ylabel 'joints per leg / neurons per joint'\nset y2label 'neurons in the network'\n";
  int max_total = 4;
  for (const auto& r : run.generations) max_total = std::max(max_total, r.total_neurons);
  g += "set yrange [0:" + num(std::max(4, max_joints) + 0.8) + "]\nset ytics 1 nomirror\nset y2tics nomirror\n";
  g += "set y2range [0:" + num(1.2 * max_total) + "]\n";
  g += "set key outside top center horizontal maxrows 2\n";
  // Each count holds from its generation to the next (steps), with a point at every generation.
  g += "plot " + gq(fig.data_files[0]) + " using 1:2 with steps lw 4 lc rgb '#222222' title 'joints per leg', " +
       "'' using 1:2 with points pt 7 ps 0.9 lc rgb '#222222' notitle";
  for (int j = 0; j < max_joints; ++j) {
    const std::string y = "($" + std::to_string(3 + j) + "+" + num(0.06 * (j + 1)) + ")";
    const std::string style = " lc rgb '" + std::string(kSeriesColour[j]) + "'";
    g += ", '' using 1:" + y + " with steps lw 2.5 dt " + std::to_string(2 + j) + style + " title " +
         gq("neurons in joint " + std::to_string(j + 1) + " (" + evolved_joint_label(j) + ")") + ", '' using 1:" + y +
         " with points pt " + std::to_string(5 + 2 * j) + " ps 0.8" + style + " notitle";
  }
  g += ", '' using 1:" + std::to_string(3 + max_joints) +
       " axes x1y2 with steps lw 1.2 lc rgb '#999999' title 'neurons in the network (right axis)'\n";
  write_file_atomic(dir / (fig.stem + ".gp"), g);
  return fig;
}

Figure fig6_fitness(const fs::path& dir, const Csv& f, bool positive, const std::string& xr) {
  Figure fig;
  fig.stem = "fig6_fitness";
  fig.title = "Fig. 6 (cont.): best, mean and worst fitness per generation";
  fig.caption = std::string("The fitness f of eq. 11 (lower is better) of the best, the mean and the worst bacterium "
                            "of every generation (generations.csv); a fallen gait scores its fall penalty on top.") +
                (positive ? " Logarithmic scale." : "");
  fig.width = 1000;
  fig.height = 480;
  fig.data_files = {fig.stem + ".csv"};
  f.write(dir / fig.data_files[0]);
  std::string g = preamble(fig.stem, fig.title, fig.data_files);
  g += "set title " + gq(fig.title) + "\n" + xr;
  g += "set xlabel 'generation'\nset ylabel 'fitness f (eq. 11)'\n";
  if (positive) g += "set logscale y\n";
  g += "plot " + gq(fig.data_files[0]) +
       " using 1:2 with linespoints pt 7 ps 0.7 lw 2.5 lc rgb '#1f77b4' title 'best', "
       "'' using 1:3 with linespoints pt 5 ps 0.5 lw 1.5 lc rgb '#2ca02c' title 'mean', "
       "'' using 1:4 with linespoints pt 9 ps 0.6 lw 1.5 lc rgb '#d62728' title 'worst'\n";
  write_file_atomic(dir / (fig.stem + ".gp"), g);
  return fig;
}

}  // namespace

std::vector<Figure> write_fig6(const fs::path& dir, const RunData& run) {
  if (run.generations.empty()) return {};
  int max_joints = 1;
  for (const auto& r : run.generations) max_joints = std::max(max_joints, static_cast<int>(r.neurons_per_joint.size()));
  max_joints = std::min(max_joints, kMaxEvolvedJoints);
  Csv f;
  f.header = {"generation", "best_fitness", "mean_fitness", "worst_fitness"};
  bool positive = true;
  for (const auto& r : run.generations) {
    f.rows.push_back({static_cast<double>(r.generation), r.best, r.mean, r.worst});
    for (double v : {r.best, r.mean, r.worst})
      if (!(v > 0.0)) positive = false;
  }
  const int last = run.generations.back().generation;
  const std::string xr = "set xrange [-0.5:" + num(last + 0.5) + "]\n";
  return {fig6_structure(dir, run, structure_csv(run, max_joints), max_joints, xr), fig6_fitness(dir, f, positive, xr)};
}

// ---- Fig. 7 ------------------------------------------------------------------

LegPhases leg_phases(const Network& net, const Episode& flat) {
  LegPhases out;
  out.legs.assign(kLegs, std::nullopt);
  out.from_seconds = transient_seconds(flat);
  const auto theta = joint_signals_of(net, flat);
  const auto skip = static_cast<std::ptrdiff_t>(std::ceil(out.from_seconds / flat.dt - 1e-9));
  auto window = [&](const std::vector<double>& v) {
    if (skip >= static_cast<std::ptrdiff_t>(v.size())) return std::vector<double>{};
    return std::vector<double>(v.begin() + skip, v.end());
  };
  // The first evolved joint whose Θ oscillates on P1.
  for (int j = 0; j < net.evolved_joints && !out.period; ++j) {
    const auto ref = window(theta[0][static_cast<std::size_t>(j)]);
    out.period = dominant_period(ref, flat.dt);
    if (out.period) out.joint = j;
  }
  if (!out.period) return out;
  const auto ref = window(theta[0][static_cast<std::size_t>(out.joint)]);
  for (int leg = 0; leg < kLegs; ++leg) {
    out.legs[static_cast<std::size_t>(leg)] =
        relative_phase(ref, window(theta[static_cast<std::size_t>(leg)][static_cast<std::size_t>(out.joint)]), flat.dt,
                       *out.period);
  }
  return out;
}

namespace {

// Θ of every leg and evolved joint per sample (Fig. 7's CSV); lo and hi get the signals' range.
Csv joint_signals_csv(const Network& net, const Episode& flat, double& lo, double& hi) {
  const int J = net.evolved_joints;
  const auto theta = joint_signals_of(net, flat);
  const std::vector<double> t = flat.column("t");
  Csv c;
  c.header = {"t"};
  for (int leg = 0; leg < kLegs; ++leg)
    for (int j = 0; j < J; ++j)
      c.header.push_back(std::string(leg_name(leg)) + "." + phys_joint_name(kEvolvedToPhys[static_cast<std::size_t>(j)]) +
                         ".theta");
  lo = 0.0;
  hi = 0.0;
  for (std::size_t k = 0; k < t.size(); ++k) {
    std::vector<double> row{t[k]};
    for (int leg = 0; leg < kLegs; ++leg)
      for (int j = 0; j < J; ++j) {
        const double v = theta[static_cast<std::size_t>(leg)][static_cast<std::size_t>(j)][k];
        row.push_back(v);
        lo = std::min(lo, v);
        hi = std::max(hi, v);
      }
    c.rows.push_back(std::move(row));
  }
  return c;
}

Csv phases_csv(const LegPhases& phases) {
  Csv p;
  p.header = {"leg", "joint", "period_s", "phase_cycles", "lag_s", "correlation"};
  for (int leg = 0; leg < kLegs; ++leg) {
    const auto& ph = phases.legs[static_cast<std::size_t>(leg)];
    p.rows.push_back({static_cast<double>(leg + 1), static_cast<double>(phases.joint + 1),
                      phases.period ? *phases.period : kNaN, ph ? ph->cycles : kNaN, ph ? ph->lag_seconds : kNaN,
                      ph ? ph->correlation : kNaN});
  }
  return p;
}

// The episode's part that the plot shows (s): the transient and a few cycles after it.
double fig7_shown_seconds(const std::vector<double>& t, const LegPhases& phases) {
  double shown = t.empty() ? 0.0 : t.back();
  if (phases.period) shown = std::min(shown, phases.from_seconds + std::max(3.0, 6.0 * *phases.period));
  return shown;
}

std::string fig7_gnuplot(const Figure& fig, int J, const std::vector<double>& t, const LegPhases& phases, double lo,
                         double hi) {
  std::string g = preamble(fig.stem, fig.title, fig.data_files);
  const double pad = 0.1 * std::max(hi - lo, 1e-3);
  g += "set multiplot layout 4,1 title " + gq(fig.title) + "\n";
  g += "set lmargin 11\nset rmargin 3\nset yrange [" + num(lo - pad) + ":" + num(hi + pad) + "]\n";
  // Show the transient and a few cycles after it, readable at any frequency; the CSV has the whole episode.
  const double shown = fig7_shown_seconds(t, phases);
  if (!t.empty()) g += "set xrange [0:" + num(shown) + "]\n";
  g += "set arrow 1 from " + num(phases.from_seconds) + ", graph 0 to " + num(phases.from_seconds) +
       ", graph 1 nohead dt 3 lc rgb '#888888'\n";
  for (int leg = 0; leg < kLegs; ++leg) {
    std::string title = leg_label(leg);
    const auto& ph = phases.legs[static_cast<std::size_t>(leg)];
    if (leg == 0 && phases.period) title += ": reference, period " + fmt("%.3f", *phases.period) + " s";
    if (leg > 0 && ph) title += ": phase " + fmt("%.2f", ph->cycles) + " cycles after P1 (r = " + fmt("%.2f", ph->correlation) + ")";
    g += "set title " + gq(title) + " offset 0,-0.6\n";
    g += "set ylabel " + gq("Θ " + std::string(leg_label(leg)).substr(0, 2)) + "\n";
    g += leg == kLegs - 1 ? "set xlabel 't (s)'\n" : "unset xlabel\n";
    g += "plot ";
    for (int j = 0; j < J; ++j) {
      if (j) g += ", ";
      g += gq(fig.data_files[0]) + " using 1:" + std::to_string(2 + leg * J + j) +
           " with lines lw 1.6 lc rgb '" + kSeriesColour[j % kSeriesColours] + "' title " + gq(evolved_joint_label(j));
    }
    g += "\n";
  }
  g += "unset multiplot\n";
  return g;
}

}  // namespace

Figure write_fig7(const fs::path& dir, const Network& net, const Episode& flat, const LegPhases& phases) {
  Figure fig;
  fig.stem = "fig7_joint_signals";
  fig.title = "Fig. 7: joint-level signals Θ of the best controller on flat ground";
  fig.width = 1000;
  fig.height = 900;
  fig.data_files = {fig.stem + ".csv", fig.stem + "_phases.csv"};
  const std::vector<double> t = flat.column("t");
  double lo = 0.0, hi = 0.0;
  joint_signals_csv(net, flat, lo, hi).write(dir / fig.data_files[0]);
  phases_csv(phases).write(dir / fig.data_files[1]);
  std::string caption =
      "Θ<sub>j</sub> = Σ J<sub>j</sub> y<sub>j</sub> (eq. 4) of every evolved joint, one panel per leg, in the "
      "episode on flat ground. ";
  if (phases.period) {
    caption += "Relative phases: Θ of " + evolved_joint_label(phases.joint) +
               " of each leg against P1's, by the lag that maximizes their normalized cross-correlation over one period "
               "(" + fmt("%.3f", *phases.period) + " s, from P1's autocorrelation), after the first " +
               fmt("%.1f", phases.from_seconds) + " s (dotted line); a phase φ means the leg lags P1 by φ cycles.";
  } else {
    caption += "No leg signal oscillates after the start-up transient, so no phase is defined.";
  }
  write_file_atomic(dir / (fig.stem + ".gp"), fig7_gnuplot(fig, net.evolved_joints, t, phases, lo, hi));
  const double shown = fig7_shown_seconds(t, phases);
  if (!t.empty() && shown < t.back())
    caption += " The plot shows the first " + fmt("%.1f", shown) + " s of " + fmt("%.1f", t.back() + flat.dt) +
               " s; the CSV holds the whole episode.";
  fig.caption = caption;
  return fig;
}

// ---- Fig. 9 ------------------------------------------------------------------

Network without_sensory(const Network& net) {
  Network off = net;
  std::fill(off.sensor_weight.begin(), off.sensor_weight.end(), 0.0);
  return off;
}

}  // namespace quadevo::report
