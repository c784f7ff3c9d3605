#include "report/figures.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>

#include "core/files.hpp"

namespace quadevo::report {

namespace fs = std::filesystem;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kDeg = 180.0 / M_PI;

// Leg colours, shared with the 3D replay (viewer/replay.js).
const char* const kLegColour[kLegs] = {"#d62728", "#2ca02c", "#1f77b4", "#ff7f0e"};
const char* const kSeriesColour[] = {"#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#8c564b", "#e377c2",
                                     "#7f7f7f", "#bcbd22", "#17becf", "#ff7f0e", "#393b79", "#637939"};
constexpr int kSeriesColours = 12;

std::string num(double v) {
  if (!std::isfinite(v)) return "NaN";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.7g", v);
  return buf;
}

// A CSV of numbers with a header; NaN cells are written as NaN (gnuplot skips them).
struct Csv {
  std::vector<std::string> header;
  std::vector<std::vector<double>> rows;
  std::string text() const {
    std::string out;
    for (std::size_t i = 0; i < header.size(); ++i) {
      if (i) out += ',';
      out += header[i];
    }
    out += '\n';
    for (const auto& r : rows) {
      for (std::size_t i = 0; i < r.size(); ++i) {
        if (i) out += ',';
        out += num(r[i]);
      }
      out += '\n';
    }
    return out;
  }
  void write(const fs::path& path) const { write_file_atomic(path, text()); }
};

// Quote a string for a gnuplot single-quoted literal.
std::string gq(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += (c == '\'') ? std::string("''") : std::string(1, c);
  return out + "'";
}

std::string preamble(const std::string& stem, const std::string& what, const std::vector<std::string>& data) {
  std::string s = "# " + what + "\n# Made by `quadevo report`; data: ";
  for (std::size_t i = 0; i < data.size(); ++i) {
    if (i) s += ", ";
    s += data[i];
  }
  s += "\n# Render: gnuplot -e \"set terminal pngcairo size 1000,700; set output '" + stem + ".png'\" " + stem +
       ".gp\n";
  s += "set encoding utf8\nset termoption noenhanced\nset datafile separator comma\nset datafile columnheaders\n";
  s += "set grid lc rgb '#dddddd'\nset key top right opaque box lc rgb '#cccccc' samplen 2\n";
  return s;
}

std::string fmt(const char* f, double v) { return format_number(f, v); }

double finite_max(const std::vector<double>& v, double fallback) {
  double m = -std::numeric_limits<double>::infinity();
  for (double x : v)
    if (std::isfinite(x)) m = std::max(m, x);
  return std::isfinite(m) ? m : fallback;
}

double finite_min(const std::vector<double>& v, double fallback) {
  double m = std::numeric_limits<double>::infinity();
  for (double x : v)
    if (std::isfinite(x)) m = std::min(m, x);
  return std::isfinite(m) ? m : fallback;
}

}  // namespace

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

std::vector<Figure> write_fig6(const fs::path& dir, const RunData& run) {
  std::vector<Figure> figs;
  if (run.generations.empty()) return figs;
  int max_joints = 1;
  for (const auto& r : run.generations) max_joints = std::max(max_joints, static_cast<int>(r.neurons_per_joint.size()));
  max_joints = std::min(max_joints, kMaxEvolvedJoints);

  Csv s;
  s.header = {"generation", "joints"};
  for (int j = 0; j < max_joints; ++j) s.header.push_back("neurons.joint" + std::to_string(j + 1));
  s.header.push_back("total_neurons");
  Csv f;
  f.header = {"generation", "best_fitness", "mean_fitness", "worst_fitness"};
  bool positive = true;
  for (const auto& r : run.generations) {
    std::vector<double> row{static_cast<double>(r.generation), static_cast<double>(r.joints)};
    for (int j = 0; j < max_joints; ++j)
      row.push_back(j < static_cast<int>(r.neurons_per_joint.size()) ? r.neurons_per_joint[static_cast<std::size_t>(j)]
                                                                       : kNaN);
    row.push_back(r.total_neurons);
    s.rows.push_back(row);
    f.rows.push_back({static_cast<double>(r.generation), r.best, r.mean, r.worst});
    for (double v : {r.best, r.mean, r.worst})
      if (!(v > 0.0)) positive = false;
  }
  const int last = run.generations.back().generation;
  const std::string xr = "set xrange [-0.5:" + num(last + 0.5) + "]\n";

  {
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
    figs.push_back(fig);
  }
  {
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
    figs.push_back(fig);
  }
  return figs;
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

Figure write_fig7(const fs::path& dir, const Network& net, const Episode& flat, const LegPhases& phases) {
  Figure fig;
  fig.stem = "fig7_joint_signals";
  fig.title = "Fig. 7: joint-level signals Θ of the best controller on flat ground";
  fig.width = 1000;
  fig.height = 900;
  fig.data_files = {fig.stem + ".csv", fig.stem + "_phases.csv"};
  const int J = net.evolved_joints;
  const auto theta = joint_signals_of(net, flat);
  const std::vector<double> t = flat.column("t");

  Csv c;
  c.header = {"t"};
  for (int leg = 0; leg < kLegs; ++leg)
    for (int j = 0; j < J; ++j)
      c.header.push_back(std::string(leg_name(leg)) + "." + phys_joint_name(kEvolvedToPhys[static_cast<std::size_t>(j)]) +
                         ".theta");
  double lo = 0.0, hi = 0.0;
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
  c.write(dir / fig.data_files[0]);

  Csv p;
  p.header = {"leg", "joint", "period_s", "phase_cycles", "lag_s", "correlation"};
  for (int leg = 0; leg < kLegs; ++leg) {
    const auto& ph = phases.legs[static_cast<std::size_t>(leg)];
    p.rows.push_back({static_cast<double>(leg + 1), static_cast<double>(phases.joint + 1),
                      phases.period ? *phases.period : kNaN, ph ? ph->cycles : kNaN, ph ? ph->lag_seconds : kNaN,
                      ph ? ph->correlation : kNaN});
  }
  p.write(dir / fig.data_files[1]);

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
  std::string g = preamble(fig.stem, fig.title, fig.data_files);
  const double pad = 0.1 * std::max(hi - lo, 1e-3);
  g += "set multiplot layout 4,1 title " + gq(fig.title) + "\n";
  g += "set lmargin 11\nset rmargin 3\nset yrange [" + num(lo - pad) + ":" + num(hi + pad) + "]\n";
  // Show the transient and a few cycles after it, readable at any frequency; the CSV has the whole episode.
  double shown = t.empty() ? 0.0 : t.back();
  if (phases.period) shown = std::min(shown, phases.from_seconds + std::max(3.0, 6.0 * *phases.period));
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
  write_file_atomic(dir / (fig.stem + ".gp"), g);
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

namespace {

// Fig. 9's CSV (every neuron's y on and off, and per leg whether they differ)
// and the sensory effect it measures; returns the largest output.
double write_fig9_data(const fs::path& csv, const Network& net, const Episode& on, const Episode& off,
                       SensoryEffect& effect) {
  const int n = net.neuron_count();
  std::vector<std::vector<double>> y_on(static_cast<std::size_t>(n)), y_off(static_cast<std::size_t>(n));
  double ymax = 0.0;
  for (int i = 0; i < n; ++i) {
    y_on[static_cast<std::size_t>(i)] = on.column(net.neuron_name(i) + ".y");
    y_off[static_cast<std::size_t>(i)] = off.column(net.neuron_name(i) + ".y");
    ymax = std::max({ymax, finite_max(y_on[static_cast<std::size_t>(i)], 0.0), finite_max(y_off[static_cast<std::size_t>(i)], 0.0)});
  }
  effect.threshold = ymax > 0.0 ? 0.1 * ymax : std::numeric_limits<double>::infinity();
  const std::size_t rows = std::max(on.trace.rows.size(), off.trace.rows.size());
  const std::size_t common = std::min(on.trace.rows.size(), off.trace.rows.size());

  Csv c;
  c.header = {"t"};
  for (int i = 0; i < n; ++i) {
    c.header.push_back(net.neuron_name(i) + ".on");
    c.header.push_back(net.neuron_name(i) + ".off");
  }
  for (int leg = 0; leg < kLegs; ++leg) c.header.push_back(std::string(leg_name(leg)) + ".differs");
  std::vector<double> differing(kLegs, 0.0), sq(kLegs, 0.0);
  std::vector<int> count(kLegs, 0);
  for (std::size_t k = 0; k < rows; ++k) {
    std::vector<double> row{static_cast<double>(k) * on.dt};
    std::vector<double> leg_diff(kLegs, 0.0);
    for (int i = 0; i < n; ++i) {
      const auto& a = y_on[static_cast<std::size_t>(i)];
      const auto& b = y_off[static_cast<std::size_t>(i)];
      const double va = k < a.size() ? a[k] : kNaN, vb = k < b.size() ? b[k] : kNaN;
      row.push_back(va);
      row.push_back(vb);
      if (k < common) {
        const auto leg = static_cast<std::size_t>(net.leg[static_cast<std::size_t>(i)]);
        const double d = std::fabs(va - vb);
        leg_diff[leg] = std::max(leg_diff[leg], d);
        sq[leg] += d * d;
        ++count[leg];
      }
    }
    for (int leg = 0; leg < kLegs; ++leg) {
      const bool differs = k < common && leg_diff[static_cast<std::size_t>(leg)] > effect.threshold;
      if (differs) differing[static_cast<std::size_t>(leg)] += 1.0;
      row.push_back(k < common ? (differs ? 1.0 : 0.0) : kNaN);
    }
    c.rows.push_back(std::move(row));
  }
  c.write(csv);
  for (int leg = 0; leg < kLegs; ++leg) {
    const auto l = static_cast<std::size_t>(leg);
    effect.differing_fraction.push_back(common ? differing[l] / static_cast<double>(common) : 0.0);
    effect.rms_difference.push_back(count[l] ? std::sqrt(sq[l] / count[l]) : 0.0);
  }

  return ymax;
}

std::string fig9_caption(const SensoryEffect& effect, const Episode& on, const Episode& off) {
  std::string caption =
      "The output y of every neuron of each leg in two episodes on the same rough ground: with the evolved sensory "
      "synapses (solid) and with a copy of the network whose " + std::to_string(effect.sensory_synapses) +
      " sensory weights are zero (dashed). Green blocks mark the samples where some neuron of that leg differs by "
      "more than 10 % of the largest output (" + fmt("%.3g", effect.threshold) + ").";
  if (effect.sensory_synapses == 0) caption += " This controller has no sensory synapse: the two episodes are the same.";
  if (on.result.fell || off.result.fell)
    caption += std::string(" ") + (on.result.fell ? "With" : "Without") + " sensory synapses the robot fell; its curves end there.";

  return caption;
}

std::string fig9_gnuplot(const Figure& fig, const Network& net, const Episode& on, const Episode& off,
                         const SensoryEffect& effect, double ymax) {
  const int n = net.neuron_count();
  const std::size_t rows = std::max(on.trace.rows.size(), off.trace.rows.size());
  const double top = ymax > 0.0 ? 1.08 * ymax : 1.0;
  std::string g = preamble(fig.stem, fig.title, fig.data_files);
  g += "set multiplot layout 4,1 title " + gq(fig.title) + "\n";
  g += "set lmargin 11\nset rmargin 3\nset yrange [0:" + num(top) + "]\n";
  g += "set xrange [0:" + num(static_cast<double>(rows) * on.dt) + "]\n";
  // Opaque boxes a little wider than a sample, so that neighbours leave no gaps.
  g += "set style fill solid 1.0 noborder\nset boxwidth " + num(1.6 * on.dt) + " absolute\n";
  g += "set key top right font ',8' maxrows 2 opaque\n";
  const int leg_col0 = 2 + 2 * n;
  for (int leg = 0; leg < kLegs; ++leg) {
    g += "set title " + gq(leg_label(leg) + ": differs " +
                           fmt("%.0f", 100.0 * effect.differing_fraction[static_cast<std::size_t>(leg)]) + " % of the time") +
         " offset 0,-0.6\n";
    g += "set ylabel " + gq("y " + std::string(leg_label(leg)).substr(0, 2)) + "\n";
    g += leg == kLegs - 1 ? "set xlabel 't (s)'\n" : "unset xlabel\n";
    g += leg == 0 ? "set key\n" : "unset key\n";  // the legs' neurons are mirrors: one legend
    g += "plot " + gq(fig.data_files[0]) + " using 1:(column(" + std::to_string(leg_col0 + leg) + ") > 0.5 ? " +
         num(top) + " : NaN) with boxes lc rgb '#c7e9c0' title 'differs'";
    int shown = 0;
    for (int i = 0; i < n; ++i) {
      if (net.leg[static_cast<std::size_t>(i)] != leg) continue;
      const std::string colour = kSeriesColour[shown % kSeriesColours];
      const std::string name = net.neuron_name(i).substr(5);  // without "legN."
      g += ", '' using 1:" + std::to_string(2 + 2 * i) + " with lines lw 1.4 lc rgb '" + colour + "' title " +
           gq(name + " on");
      g += ", '' using 1:" + std::to_string(3 + 2 * i) + " with lines lw 1.2 dt 2 lc rgb '" + colour + "' title " +
           gq(name + " off");
      ++shown;
    }
    g += "\n";
  }
  g += "unset multiplot\n";
  return g;
}

}  // namespace

Figure write_fig9(const fs::path& dir, const Network& net, const Episode& on, const Episode& off, SensoryEffect& effect) {
  Figure fig;
  fig.stem = "fig9_sensory_effect";
  fig.title = "Fig. 9: neuron outputs on rough ground, sensory synapses on and off";
  fig.width = 1000;
  fig.height = 900;
  fig.data_files = {fig.stem + ".csv"};
  effect = SensoryEffect{};
  effect.sensory_synapses = net.sensor_synapse_count();
  const double ymax = write_fig9_data(dir / fig.data_files[0], net, on, off, effect);
  fig.caption = fig9_caption(effect, on, off);
  write_file_atomic(dir / (fig.stem + ".gp"), fig9_gnuplot(fig, net, on, off, effect, ymax));
  return fig;
}

Figure write_fig10(const fs::path& dir, const Episode& flat, const Episode& rough) {
  Figure fig;
  fig.stem = "fig10_tilt";
  fig.title = "Fig. 10: body tilt and angular velocity on flat and rough ground";
  fig.width = 1100;
  fig.height = 760;
  fig.data_files = {fig.stem + ".csv"};
  const char* const sig[5] = {"pitch", "roll", "wx", "wy", "wz"};
  std::vector<std::vector<double>> cols;
  for (const Episode* ep : {&flat, &rough})
    for (const char* s : sig) cols.push_back(ep->column(s));
  const std::size_t rows = std::max(flat.trace.rows.size(), rough.trace.rows.size());
  Csv c;
  c.header = {"t"};
  for (const char* e : {"flat", "rough"}) {
    c.header.push_back(std::string(e) + ".pitch_deg");
    c.header.push_back(std::string(e) + ".roll_deg");
    c.header.push_back(std::string(e) + ".wx_deg_s");
    c.header.push_back(std::string(e) + ".wy_deg_s");
    c.header.push_back(std::string(e) + ".wz_deg_s");
  }
  for (std::size_t k = 0; k < rows; ++k) {
    std::vector<double> row{static_cast<double>(k) * flat.dt};
    for (const auto& col : cols) row.push_back(k < col.size() ? kDeg * col[k] : kNaN);
    c.rows.push_back(std::move(row));
  }
  c.write(dir / fig.data_files[0]);
  fig.caption =
      "The tilt sensor's pitch (nose up positive) and roll (left side up positive) of the body, and its angular "
      "velocity in the body frame (x forward, y left, z up), over the episode on flat ground (a, b) and on rough "
      "ground (c, d). Flat: " + flat.terrain + "; rough: " + rough.terrain + ".";

  std::string g = preamble(fig.stem, fig.title, fig.data_files);
  g += "set multiplot layout 2,2 title " + gq(fig.title) + "\n";
  g += "set xrange [0:" + num(static_cast<double>(rows) * flat.dt) + "]\nset xlabel 't (s)'\n";
  const std::string f = gq(fig.data_files[0]);
  for (int e = 0; e < 2; ++e) {
    const int base = 2 + 5 * e;
    const std::string where = e == 0 ? "flat" : "rough";
    g += "set title " + gq(std::string(e == 0 ? "(a)" : "(c)") + " body tilt, " + where) + "\nset ylabel 'angle (deg)'\n";
    g += "plot " + f + " using 1:" + std::to_string(base) + " with lines lw 1.4 lc rgb '#1f77b4' title 'pitch', '' using 1:" +
         std::to_string(base + 1) + " with lines lw 1.4 lc rgb '#d62728' title 'roll'\n";
    g += "set title " + gq(std::string(e == 0 ? "(b)" : "(d)") + " angular velocity, " + where) +
         "\nset ylabel 'angular velocity (deg/s)'\n";
    g += "plot " + f + " using 1:" + std::to_string(base + 2) + " with lines lw 1.1 lc rgb '#d62728' title 'ωx (roll rate)', '' using 1:" +
         std::to_string(base + 3) + " with lines lw 1.1 lc rgb '#1f77b4' title 'ωy', '' using 1:" +
         std::to_string(base + 4) + " with lines lw 1.1 lc rgb '#2ca02c' title 'ωz (yaw rate)'\n";
  }
  g += "unset multiplot\n";
  write_file_atomic(dir / (fig.stem + ".gp"), g);
  return fig;
}

// ---- Fig. 11 -----------------------------------------------------------------

namespace {

// One ground of Fig. 11: the tilt maxima of the episode after its transient (deg).
struct PoincarePanel {
  std::string where, file;
  std::vector<Peak> pitch, roll;
};

// The maxima of one episode, their return-map fits (appended to `stats`) and its CSV.
PoincarePanel poincare_panel(const fs::path& dir, const std::string& stem, const Episode* ep, bool is_flat,
                             std::vector<StabilityStats>& stats) {
  PoincarePanel p;
  p.where = is_flat ? "flat" : "rough";
  p.file = stem + "_" + p.where + ".csv";
  const double from = transient_seconds(*ep);
  auto shifted = [&](std::vector<Peak> peaks) {
    for (Peak& k : peaks) {
      k.t += from;
      k.value *= kDeg;
    }
    return peaks;
  };
  p.pitch = shifted(section_maxima(ep->column_from("pitch", from), ep->dt));
  p.roll = shifted(section_maxima(ep->column_from("roll", from), ep->dt));
  for (const auto* s : {&p.pitch, &p.roll}) {
    StabilityStats st;
    st.label = p.where + (s == &p.pitch ? " pitch" : " roll");
    st.maxima = static_cast<int>(s->size());
    st.fit = fit_return_map(*s);
    stats.push_back(st);
  }
  Csv c;
  c.header = {"k", "pitch.t_s", "pitch.max_deg", "pitch.next_max_deg", "roll.t_s", "roll.max_deg", "roll.next_max_deg"};
  const std::size_t rows = std::max(p.pitch.size(), p.roll.size());
  for (std::size_t k = 0; k < rows; ++k) {
    std::vector<double> row{static_cast<double>(k)};
    for (const auto* s : {&p.pitch, &p.roll}) {
      row.push_back(k < s->size() ? (*s)[k].t : kNaN);
      row.push_back(k < s->size() ? (*s)[k].value : kNaN);
      row.push_back(k + 1 < s->size() ? (*s)[k + 1].value : kNaN);
    }
    c.rows.push_back(std::move(row));
  }
  c.write(dir / p.file);
  return p;
}

// Per ground, the Poincaré map (p_k+1 against p_k) and its cobweb.
std::string fig11_gnuplot(const Figure& fig, const std::vector<PoincarePanel>& panels) {
  std::string g = preamble(fig.stem, fig.title, fig.data_files);
  g += "set multiplot layout 2,2 title " + gq(fig.title) + "\n";
  g += "set size ratio -1\nset key bottom right font ',9'\n";
  const char* const letters[4] = {"(a)", "(b)", "(c)", "(d)"};
  for (std::size_t e = 0; e < panels.size(); ++e) {
    const PoincarePanel& p = panels[e];
    std::vector<double> all;
    for (const auto* s : {&p.pitch, &p.roll})
      for (const Peak& k : *s) all.push_back(k.value);
    const bool have_pitch = p.pitch.size() >= 2, have_roll = p.roll.size() >= 2;
    double lo = finite_min(all, -1.0), hi = finite_max(all, 1.0);
    const double pad = 0.1 * std::max(hi - lo, 0.2);
    lo -= pad;
    hi += pad;
    const std::string range = "[" + num(lo) + ":" + num(hi) + "]";
    g += "set xrange " + range + "\nset yrange " + range + "\n";
    g += "set xlabel 'p_k (deg)'\nset ylabel 'p_k+1 (deg)'\n";
    const std::string f = gq(p.file);
    for (int kind = 0; kind < 2; ++kind) {
      g += "set title " + gq(std::string(letters[2 * e + static_cast<std::size_t>(kind)]) +
                             (kind == 0 ? " Poincaré map, " : " cobweb, ") + p.where) + "\n";
      if (!have_pitch && !have_roll) {
        g += "set label 1 'no oscillation of the tilt' at graph 0.5, graph 0.5 center\n";
        g += "plot x with lines lc rgb '#999999' dt 2 title 'p_k+1 = p_k'\nunset label 1\n";
        continue;
      }
      g += "plot x with lines lc rgb '#999999' dt 2 title 'p_k+1 = p_k'";
      if (kind == 0) {
        if (have_pitch) g += ", " + f + " using 3:4 with points pt 7 ps 0.8 lc rgb '#1f77b4' title 'pitch'";
        if (have_roll) g += ", " + f + " using 6:7 with points pt 9 ps 0.8 lc rgb '#d62728' title 'roll'";
      } else {
        if (have_pitch)
          g += ", " + f + " using 3:3:(0):($4-$3) with vectors nohead lw 1 lc rgb '#1f77b4' title 'pitch', " + f +
               " using 3:4:($4-$3):(0) with vectors nohead lw 1 lc rgb '#1f77b4' notitle";
        if (have_roll)
          g += ", " + f + " using 6:6:(0):($7-$6) with vectors nohead lw 1 lc rgb '#d62728' title 'roll', " + f +
               " using 6:7:($7-$6):(0) with vectors nohead lw 1 lc rgb '#d62728' notitle";
      }
      g += "\n";
    }
  }
  g += "unset multiplot\n";
  return g;
}

}  // namespace

Figure write_fig11(const fs::path& dir, const Episode& flat, const Episode& rough, std::vector<StabilityStats>& stats) {
  Figure fig;
  fig.stem = "fig11_poincare";
  fig.title = "Fig. 11: Poincaré map and cobweb diagram of the body tilt";
  fig.width = 1000;
  fig.height = 900;
  stats.clear();
  std::vector<PoincarePanel> panels;
  for (const Episode* ep : {&flat, &rough}) {
    panels.push_back(poincare_panel(dir, fig.stem, ep, ep == &flat, stats));
    fig.data_files.push_back(panels.back().file);
  }
  fig.caption =
      "Poincaré section: after the start-up transient, one point per excursion of the tilt angle above its mean, "
      "its maximum p<sub>k</sub> (a Schmitt trigger at mean ± ¼ standard deviation delimits excursions; see "
      "docs/report.md). The map plots p<sub>k+1</sub> against p<sub>k</sub> for pitch and roll; points on a small "
      "cluster at the diagonal mean a periodic, stable oscillation. The cobweb diagram joins (p<sub>k</sub>, "
      "p<sub>k</sub>) → (p<sub>k</sub>, p<sub>k+1</sub>) → (p<sub>k+1</sub>, p<sub>k+1</sub>).";

  write_file_atomic(dir / (fig.stem + ".gp"), fig11_gnuplot(fig, panels));
  return fig;
}

}  // namespace quadevo::report
