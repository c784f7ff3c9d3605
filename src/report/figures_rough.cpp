// The rough-ground figures of the report: Fig. 9 (the sensory synapses'
// effect on the neurons), Fig. 10 (body tilt and angular velocity) and
// Fig. 11 (Poincaré map and cobweb of the tilt). Data as CSV, plots as gnuplot
// scripts (docs/report.md).
#include "report/figures.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/files.hpp"
#include "report/analysis.hpp"
#include "report/plot_util.hpp"

namespace quadevo::report {

using namespace plot;  // NOLINT: the figure helpers (plot_util.hpp)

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
