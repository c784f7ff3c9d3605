#include "report/replay.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <functional>
#include <set>

#include "core/error.hpp"
#include "core/files.hpp"

namespace quadevo::report {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

double round_to(double v, double scale) { return std::isfinite(v) ? std::round(v * scale) / scale : 0.0; }

// The sibling files an ES module imports: from './x.js' / import './x.js'.
std::vector<std::string> relative_imports(const std::string& text) {
  std::vector<std::string> out;
  for (const char* key : {"from '", "from \"", "import '", "import \""}) {
    const std::string k = key;
    for (std::size_t at = text.find(k + "./"); at != std::string::npos; at = text.find(k + "./", at + 1)) {
      const std::size_t begin = at + k.size() + 2;
      const std::size_t end = text.find(k.back(), begin);
      if (end == std::string::npos) break;
      const std::string name = text.substr(begin, end - begin);
      if (name.size() > 3 && name.compare(name.size() - 3, 3, ".js") == 0 &&
          name.find_first_of("/\\ ") == std::string::npos &&
          std::find(out.begin(), out.end(), name) == out.end())
        out.push_back(name);
    }
  }
  return out;
}

}  // namespace

TerrainMesh sample_terrain(const Engine& engine, const TerrainSpec& terrain, const BodyTrajectory& trajectory) {
  double xmin = std::numeric_limits<double>::infinity(), xmax = -xmin, ymin = xmin, ymax = -xmin;
  for (const auto& frame : trajectory.poses)
    for (const BodyPose& p : frame) {
      if (!std::isfinite(p.position[0]) || !std::isfinite(p.position[1])) continue;
      xmin = std::min(xmin, p.position[0]);
      xmax = std::max(xmax, p.position[0]);
      ymin = std::min(ymin, p.position[1]);
      ymax = std::max(ymax, p.position[1]);
    }
  if (!std::isfinite(xmin)) xmin = xmax = ymin = ymax = 0.0;
  // A margin around the path (the viewer's fog hides the edge), at most 40 m x 40 m.
  const double margin = 6.0;
  xmin = std::max(xmin - margin, -20.0);
  xmax = std::min(std::max(xmax + margin, xmin + 6.0), xmin + 40.0);
  ymin = std::max(ymin - margin, -20.0);
  ymax = std::min(std::max(ymax + margin, ymin + 4.0), ymin + 40.0);
  const double cy = 0.5 * (ymin + ymax);
  ymin = std::min(ymin, cy - 2.0);
  ymax = std::max(ymax, cy + 2.0);

  TerrainMesh m;
  // Half the finest heightfield spacing (a course's rough segments included).
  double spacing = terrain.rough ? terrain.rough_params.spacing : std::numeric_limits<double>::infinity();
  for (const CourseSegment& seg : terrain.course)
    if (seg.rough) spacing = std::min(spacing, seg.rough_params.spacing);
  m.step = std::isfinite(spacing) ? std::clamp(0.5 * spacing, 0.02, 0.1) : 0.1;
  while (((xmax - xmin) / m.step + 1) * ((ymax - ymin) / m.step + 1) > 90000.0) m.step *= 1.25;
  m.x0 = std::floor(xmin / m.step) * m.step;
  m.y0 = std::floor(ymin / m.step) * m.step;
  m.nx = static_cast<int>(std::ceil((xmax - m.x0) / m.step)) + 1;
  m.ny = static_cast<int>(std::ceil((ymax - m.y0) / m.step)) + 1;
  m.z.resize(static_cast<std::size_t>(m.nx) * static_cast<std::size_t>(m.ny));
  for (int iy = 0; iy < m.ny; ++iy)
    for (int ix = 0; ix < m.nx; ++ix)
      m.z[static_cast<std::size_t>(iy) * static_cast<std::size_t>(m.nx) + static_cast<std::size_t>(ix)] =
          engine.ground_height(m.x0 + ix * m.step, m.y0 + iy * m.step);
  return m;
}

json replay_data(const BodyTrajectory& trajectory, const TerrainMesh& terrain, const json& info) {
  json bodies = json::array();
  for (const BodyShape& b : trajectory.bodies) {
    bodies.push_back({{"name", b.name},
                      {"kind", b.kind == BodyShape::kCapsule ? "capsule" : "box"},
                      {"size", {round_to(b.size[0], 1e5), round_to(b.size[1], 1e5), round_to(b.size[2], 1e5)}}});
  }
  json times = json::array();
  for (double t : trajectory.times) times.push_back(round_to(t, 1e6));
  json frames = json::array();
  for (const auto& frame : trajectory.poses)
    for (const BodyPose& p : frame) {
      for (double v : p.position) frames.push_back(round_to(v, 1e4));
      for (double v : p.quaternion) frames.push_back(round_to(v, 1e4));
    }
  json z = json::array();
  for (double v : terrain.z) z.push_back(round_to(v, 1e4));
  return json{{"format", "quadevo-replay"},
              {"version", 1},
              {"bodies", bodies},
              {"times", times},
              {"frames", frames},
              {"terrain", {{"x0", terrain.x0}, {"y0", terrain.y0}, {"step", terrain.step}, {"nx", terrain.nx}, {"ny", terrain.ny}, {"z", z}}},
              {"info", info}};
}

std::string trajectory_csv(const BodyTrajectory& trajectory) {
  std::string out = "t";
  for (const BodyShape& b : trajectory.bodies)
    for (const char* c : {"x", "y", "z", "qw", "qx", "qy", "qz"}) out += "," + b.name + "." + c;
  out += '\n';
  char buf[32];
  for (std::size_t k = 0; k < trajectory.poses.size(); ++k) {
    std::snprintf(buf, sizeof buf, "%.6g", trajectory.times[k]);
    out += buf;
    for (const BodyPose& p : trajectory.poses[k]) {
      for (double v : p.position) {
        std::snprintf(buf, sizeof buf, ",%.7g", v);
        out += buf;
      }
      for (double v : p.quaternion) {
        std::snprintf(buf, sizeof buf, ",%.7g", v);
        out += buf;
      }
    }
    out += '\n';
  }
  return out;
}

ViewerAssets load_viewer_assets(const fs::path& viewer_dir) {
  const fs::path build = viewer_dir / "node_modules" / "three" / "build";
  const std::string hint = "install it with `npm ci --prefix " + viewer_dir.string() + "` (scripts/setup.sh does)";
  if (!fs::is_regular_file(build / "three.module.js"))
    throw InputError((build / "three.module.js").string() + ": expected three.js for the 3D replay, got no such file: " + hint);
  if (!fs::is_regular_file(viewer_dir / "replay.js"))
    throw InputError((viewer_dir / "replay.js").string() + ": expected the replay viewer, got no such file");
  ViewerAssets a;
  // three.module.js imports its siblings ('./three.core.js'); load them first.
  std::set<std::string> seen;
  std::function<void(const std::string&)> add = [&](const std::string& name) {
    if (!seen.insert(name).second) return;
    const fs::path p = build / name;
    if (!fs::is_regular_file(p)) throw InputError(p.string() + ": expected a file of three.js, got none: " + hint);
    std::string text = read_file(p);
    for (const std::string& dep : relative_imports(text)) add(dep);
    a.three_modules.emplace_back(name, std::move(text));
  };
  add("three.module.js");
  a.viewer_js = read_file(viewer_dir / "replay.js");
  try {
    const json pkg = json::parse(read_file(viewer_dir / "node_modules" / "three" / "package.json"));
    a.three_version = pkg.value("version", "");
  } catch (const std::exception&) {
  }
  return a;
}

std::string html_escape(const std::string& s) {
  std::string out;
  out.reserve(s.size());
  for (char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

std::string base64(const std::string& bytes) {
  static const char* t = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  std::size_t i = 0;
  for (; i + 2 < bytes.size(); i += 3) {
    const unsigned v = (static_cast<unsigned char>(bytes[i]) << 16) | (static_cast<unsigned char>(bytes[i + 1]) << 8) |
                       static_cast<unsigned char>(bytes[i + 2]);
    out += t[(v >> 18) & 63];
    out += t[(v >> 12) & 63];
    out += t[(v >> 6) & 63];
    out += t[v & 63];
  }
  if (i + 1 == bytes.size()) {
    const unsigned v = static_cast<unsigned char>(bytes[i]) << 16;
    out += t[(v >> 18) & 63];
    out += t[(v >> 12) & 63];
    out += "==";
  } else if (i + 2 == bytes.size()) {
    const unsigned v = (static_cast<unsigned char>(bytes[i]) << 16) | (static_cast<unsigned char>(bytes[i + 1]) << 8);
    out += t[(v >> 18) & 63];
    out += t[(v >> 12) & 63];
    out += t[(v >> 6) & 63];
    out += '=';
  }
  return out;
}

std::string replay_block_html(const json& data) {
  double duration = 0.0, dt = 0.01;
  const auto& times = data.at("times");
  if (!times.empty()) duration = times.back().get<double>();
  if (times.size() >= 2) dt = times[1].get<double>() - times[0].get<double>();
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.2f", duration);
  const std::string dur = buf;
  std::snprintf(buf, sizeof buf, "%.6g", dt);
  const std::string step = buf;
  // JSON inside <script>: "</" must not appear.
  std::string text = data.dump();
  for (std::size_t at = text.find("</"); at != std::string::npos; at = text.find("</", at + 3)) text.replace(at, 2, "<\\/");
  std::string h;
  h += "<div class=\"qe-replay\">\n";
  h += "  <canvas class=\"qe-canvas\" width=\"960\" height=\"540\"></canvas>\n";
  h += "  <div class=\"qe-controls\">\n";
  h += "    <button class=\"qe-play\" type=\"button\">&#9654; Play</button>\n";
  h += "    <input class=\"qe-time\" type=\"range\" min=\"0\" max=\"" + dur + "\" step=\"" + step +
       "\" value=\"0\" aria-label=\"time (s)\">\n";
  h += "    <span class=\"qe-clock\">0.00 s / " + dur + " s</span>\n";
  h += "    <label>speed <select class=\"qe-speed\">";
  for (const char* s : {"0.1", "0.25", "0.5", "1", "2", "4"})
    h += std::string("<option value=\"") + s + "\"" + (std::string(s) == "1" ? " selected" : "") + ">" + s + "&times;</option>";
  h += "</select></label>\n";
  h += "    <label><input class=\"qe-follow\" type=\"checkbox\" checked> camera follows the body</label>\n";
  h += "    <label><input class=\"qe-loop\" type=\"checkbox\" checked> loop</label>\n";
  h += "  </div>\n";
  h += "  <div class=\"qe-status\">loading the 3D replay&hellip; (drag to turn the view, wheel to zoom)</div>\n";
  h += "  <script type=\"application/json\" class=\"qe-replay-data\">" + text + "</script>\n";
  h += "</div>\n";
  return h;
}

std::string replay_scripts_html(const ViewerAssets& assets) {
  std::string h = "<script>\n// three.js " + assets.three_version +
                  " (MIT licence), inlined as base64 ES modules in import order.\nwindow.QUADEVO_THREE_MODULES = [\n";
  for (const auto& [name, text] : assets.three_modules) h += "  [\"" + name + "\", \"" + base64(text) + "\"],\n";
  h += "];\n</script>\n<script>\n";
  std::string js = assets.viewer_js;
  for (std::size_t at = js.find("</script"); at != std::string::npos; at = js.find("</script", at + 3)) js.replace(at, 2, "<\\/");
  h += js;
  h += "\n</script>\n";
  return h;
}

std::string replay_css() {
  return R"(.qe-replay { max-width: 1000px; }
.qe-canvas { display: block; width: 100%; height: 540px; background: #dfe8f0; border: 1px solid #bbb; border-radius: 4px; cursor: grab; touch-action: none; }
.qe-controls { display: flex; flex-wrap: wrap; align-items: center; gap: 0.8em; margin: 0.5em 0; }
.qe-controls .qe-time { flex: 1 1 300px; }
.qe-controls button { min-width: 6em; }
.qe-clock { font-variant-numeric: tabular-nums; min-width: 9em; }
.qe-status { color: #555; font-size: 0.9em; }
.qe-status.qe-error { color: #b00; font-weight: bold; }
.qe-timeline { margin: 0.2em 0 0.6em; font-size: 0.8em; }
.qe-tl-row { display: flex; align-items: center; gap: 0.5em; margin: 2px 0; }
.qe-tl-name { flex: 0 0 9.5em; color: #444; text-align: right; white-space: nowrap; overflow: hidden; text-overflow: ellipsis; }
.qe-tl-track { position: relative; flex: 1 1 auto; height: 1.5em; background: #eef0f2; border-radius: 3px; cursor: pointer; overflow: hidden; }
.qe-tl-span { position: absolute; top: 0; bottom: 0; box-sizing: border-box; border-right: 1px solid #fff; padding: 0 3px; overflow: hidden; white-space: nowrap; text-overflow: clip; line-height: 1.5em; color: #222; }
.qe-tl-marks { overflow: visible; background: #f6f6f6; }
.qe-tl-blend { position: absolute; top: 0; bottom: 0; background: rgba(122, 61, 184, 0.18); }
.qe-tl-mark { position: absolute; top: 0; bottom: 0; width: 9px; min-width: 0; margin-left: -4px; padding: 0; border: 0; background: #7a3db8; border-radius: 2px; cursor: pointer; }
.qe-tl-mark:hover, .qe-tl-mark.qe-tl-current { background: #d62728; }
.qe-tl-head { position: absolute; top: -2px; bottom: -2px; width: 2px; margin-left: -1px; background: #111; pointer-events: none; z-index: 2; }
.qe-tl-now { color: #333; margin: 0.3em 0 0 10em; font-variant-numeric: tabular-nums; }
table.qe-switches { border-collapse: collapse; font-size: 0.9em; margin: 0.5em 0; }
table.qe-switches td, table.qe-switches th { border: 1px solid #ccc; padding: 0.15em 0.6em; text-align: right; }
)";
}

std::string replay_page_html(const std::string& title, const std::string& summary_html, const json& data,
                             const ViewerAssets& assets) {
  std::string h = "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>" + html_escape(title) +
                  "</title>\n<style>\nbody { font-family: 'DejaVu Sans', Arial, sans-serif; margin: 1.5em auto; max-width: 1000px; padding: 0 1em; color: #222; }\n"
                  "h1 { font-size: 1.6em; overflow-wrap: anywhere; }\n" +
                  replay_css() + "</style>\n</head>\n<body>\n<h1>" + html_escape(title) + "</h1>\n" + summary_html +
                  replay_block_html(data) + replay_scripts_html(assets) + "</body>\n</html>\n";
  return h;
}

}  // namespace quadevo::report
