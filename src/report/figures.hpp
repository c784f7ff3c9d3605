#pragma once
// The report's figures (docs/report.md). Each writer puts its data as CSV
// and its gnuplot script (or Graphviz .dot) into the report directory and
// returns what it wrote; rendering to SVG and PNG is a separate step
// (report/tools.hpp), so the data and scripts exist even when it fails.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "cpg/network.hpp"
#include "eval/episode.hpp"
#include "genome/genome.hpp"
#include "report/analysis.hpp"
#include "report/run_data.hpp"

namespace quadevo::report {

struct Figure {
  std::string stem;      // file name without extension: <stem>.svg, <stem>.png
  std::string title;     // "Fig. 7: joint-angle signals on flat ground"
  std::string caption;   // HTML: what it shows and how it was computed
  bool graph = false;    // Graphviz (<stem>.dot) rather than gnuplot (<stem>.gp)
  int width = 1000, height = 700;        // pixels (gnuplot)
  std::vector<std::string> data_files;   // CSVs beside it
};

// One recorded episode of a controller in one world.
struct Episode {
  std::string label;      // "flat", "rough", "rough, sensory synapses off", ...
  std::string terrain;    // canonical terrain spec
  EpisodeResult result;
  Trace trace;
  double dt = 0.01;       // s per trace row
  // A column of the trace by name; empty when absent.
  std::vector<double> column(const std::string& name) const;
  // Rows from t >= from (s).
  std::vector<double> column_from(const std::string& name, double from) const;
};

// Θ of every (leg, evolved joint) from the trace's neuron outputs (eq. 4):
// theta[leg][joint][sample].
std::vector<std::vector<std::vector<double>>> joint_signals_of(const Network& net, const Episode& ep);

// The first samples a phase or Poincaré analysis skips (the start-up
// transient): min(2 s, 30 % of the episode).
double transient_seconds(const Episode& ep);

// ---- Fig. 6 ------------------------------------------------------------------
std::vector<Figure> write_fig6(const std::filesystem::path& dir, const RunData& run);

// ---- Fig. 7 ------------------------------------------------------------------
struct LegPhases {
  int joint = -1;                 // evolved joint whose Θ was compared (-1: none oscillates)
  std::optional<double> period;   // s, of P1's Θ
  std::vector<std::optional<Phase>> legs;  // per leg, relative to P1 (P1's own is 0)
  double from_seconds = 0.0;      // analysis window start
};
LegPhases leg_phases(const Network& net, const Episode& flat);
Figure write_fig7(const std::filesystem::path& dir, const Network& net, const Episode& flat, const LegPhases& phases);

// ---- Fig. 9 ------------------------------------------------------------------
struct SensoryEffect {
  int sensory_synapses = 0;
  double threshold = 0.0;                // |on - off| above this is highlighted
  std::vector<double> differing_fraction;  // per leg: fraction of common samples highlighted
  std::vector<double> rms_difference;      // per leg
};
// A copy of `net` with every sensory weight zero.
Network without_sensory(const Network& net);
Figure write_fig9(const std::filesystem::path& dir, const Network& net, const Episode& on, const Episode& off,
                  SensoryEffect& effect);

// ---- Fig. 10 -----------------------------------------------------------------
Figure write_fig10(const std::filesystem::path& dir, const Episode& flat, const Episode& rough);

// ---- Fig. 11 -----------------------------------------------------------------
struct StabilityStats {
  std::string label;  // "flat pitch", ...
  int maxima = 0;
  std::optional<ReturnMapFit> fit;
};
Figure write_fig11(const std::filesystem::path& dir, const Episode& flat, const Episode& rough,
                   std::vector<StabilityStats>& stats);

// ---- Fig. 8 ------------------------------------------------------------------
// The CSV's `gain` is the synapse's factor in eq. 1 under `coupling` (w * J_src, or w).
std::vector<Figure> write_fig8(const std::filesystem::path& dir, const Genome& genome, const Network& net,
                               CouplingMode coupling);

// Names for captions and labels.
std::string evolved_joint_label(int joint);  // "hip-x", "knee", "hip-y", "ankle"
std::string leg_label(int leg);              // "P1 (front left)", ...

}  // namespace quadevo::report
