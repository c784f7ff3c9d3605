#pragma once
// The three.js 3D replay (docs/report.md): the recorded poses of every body
// and the terrain under them as JSON, and the HTML/JS that draws them. The
// page inlines three.js (from viewer/node_modules, installed by
// scripts/setup.sh) and viewer/replay.js, so it needs no network and no server.
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "eval/episode.hpp"
#include "sim/engine.hpp"
#include "sim/terrain.hpp"

namespace quadevo::report {

// The terrain under a trajectory as a height grid:
// z[iy * nx + ix] at (x0 + ix * step, y0 + iy * step).
struct TerrainMesh {
  double x0 = 0.0, y0 = 0.0, step = 0.1;  // m
  int nx = 0, ny = 0;
  std::vector<double> z;  // m
};

// Sample engine.ground_height() over the trajectory's extent plus a margin,
// finely enough for a rough heightfield (half its sample spacing).
TerrainMesh sample_terrain(const Engine& engine, const TerrainSpec& terrain, const BodyTrajectory& trajectory);

// The replay's data: bodies, frames (7 numbers per body: x y z qw qx qy qz),
// times, terrain and `info` (shown under the canvas).
nlohmann::json replay_data(const BodyTrajectory& trajectory, const TerrainMesh& terrain, const nlohmann::json& info);

// Every body's pose per frame as CSV: t, then <body>.x,y,z,qw,qx,qy,qz.
std::string trajectory_csv(const BodyTrajectory& trajectory);

struct ViewerAssets {
  std::vector<std::pair<std::string, std::string>> three_modules;  // (file, source) in import order; last = three.module.js
  std::string three_version;
  std::string viewer_js;  // viewer/replay.js
};

// Read three.js from <viewer_dir>/node_modules/three/build/ and
// <viewer_dir>/replay.js. Throws InputError saying how to install them.
ViewerAssets load_viewer_assets(const std::filesystem::path& viewer_dir);

// The replay's markup (canvas, controls, data) for one replay.
std::string replay_block_html(const nlohmann::json& data);
// The scripts that load the inlined three.js and start every replay block.
std::string replay_scripts_html(const ViewerAssets& assets);
// The style rules of the replay block.
std::string replay_css();

// A whole page with one replay (`quadevo replay`).
std::string replay_page_html(const std::string& title, const std::string& summary_html, const nlohmann::json& data,
                             const ViewerAssets& assets);

// Helpers shared with the report page.
std::string html_escape(const std::string& s);
std::string base64(const std::string& bytes);

}  // namespace quadevo::report
