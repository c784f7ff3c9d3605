#pragma once
// `quadevo report DIR`: a run directory becomes DIR/report/ with the paper's
// figures (SVG + PNG, their data as CSV, their gnuplot/Graphviz sources), a
// summary.json and a self-contained index.html with a 3D replay of the best
// gait (docs/report.md). `quadevo replay` makes the replay alone.
#include <filesystem>
#include <string>
#include <vector>

#include "eval/episode.hpp"
#include "eval/world.hpp"
#include "genome/genome.hpp"

namespace quadevo::report {

struct ReportOptions {
  std::filesystem::path run_dir;
  std::filesystem::path out_dir;       // empty = run_dir / "report"
  std::string rough_terrain;           // spec of the rough ground of Figs. 9-11; empty = the run's rough terrain, else "rough"
  std::filesystem::path viewer_dir;    // holds replay.js and node_modules/three; empty = no 3D replay
};

struct ReportResult {
  std::filesystem::path index_html;
  std::vector<std::string> figures;  // stems of the rendered figures
  std::vector<std::string> missing;  // what the run lacks, and what the report could not make
  bool replay = false;               // index.html has the 3D replay
  std::vector<std::string> highlights;  // a few lines for the terminal: best fitness, phases
};

// Throws InputError when run_dir is no run (the CLI's exit status 2) or gnuplot
// or dot is missing.
ReportResult write_report(const ReportOptions& options);

struct ReplayOptions {
  World world;
  Genome genome;
  std::string genome_name;  // for the page title
  std::filesystem::path html;
  std::filesystem::path viewer_dir;
};

// One episode of the genome in the world, recorded, as a standalone page.
EpisodeResult write_replay(const ReplayOptions& options);

}  // namespace quadevo::report
