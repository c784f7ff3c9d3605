#include "report/page.hpp"

#include <cmath>
#include <cstdio>

#include "core/files.hpp"
#include "core/version.hpp"
#include "report/replay.hpp"
#include "report/tools.hpp"

namespace quadevo::report::html {

namespace fs = std::filesystem;

std::string fmt(const char* f, double v) {
  return std::isfinite(v) ? format_number(f, v) : "–";
}

std::string esc(const std::string& s) { return html_escape(s); }

std::string figure_html(const fs::path& dir, const Figure& f, bool rendered, const std::string& extra_html) {
  std::string h = "<figure class=\"qe-figure\" id=\"" + f.stem + "\">\n";
  if (rendered) {
    h += "<img class=\"qe-fig-img\" alt=\"" + esc(f.title) + "\" src=\"data:image/svg+xml;base64," +
         base64(read_file(dir / (f.stem + ".svg"))) + "\">\n";
  } else {
    h += "<div class=\"qe-missing-fig\">This figure could not be rendered; its data and script are beside this page.</div>\n";
  }
  h += "<figcaption><strong>" + esc(f.title) + ".</strong> " + f.caption + "<br>\n<span class=\"qe-files\">files: ";
  if (rendered) h += "<a href=\"" + f.stem + ".svg\">SVG</a> · <a href=\"" + f.stem + ".png\">PNG</a> · ";
  for (const std::string& d : f.data_files) h += "<a href=\"" + d + "\">" + d + "</a> · ";
  h += f.graph ? "<a href=\"" + f.stem + ".dot\">Graphviz source</a>" : "<a href=\"" + f.stem + ".gp\">gnuplot script</a>";
  h += "</span></figcaption>\n" + extra_html + "</figure>\n";
  return h;
}

std::string table(const std::vector<std::string>& head, const std::vector<std::vector<std::string>>& rows) {
  std::string h = "<table>\n";
  bool any = false;
  for (const auto& c : head) any = any || !c.empty();
  if (any) {  // a key-value table has no header row
    h += "<tr class=\"qe-head\">";
    for (const auto& c : head) h += "<th>" + c + "</th>";
    h += "</tr>\n";
  }
  for (const auto& r : rows) {
    h += "<tr>";
    for (std::size_t i = 0; i < r.size(); ++i) h += (i == 0 ? "<th>" : "<td>") + r[i] + (i == 0 ? "</th>" : "</td>");
    h += "</tr>\n";
  }
  return h + "</table>\n";
}

namespace {

std::string duration_text(double seconds) {
  if (!std::isfinite(seconds) || seconds < 0) return "–";
  const long s = std::lround(seconds);
  char buf[64];
  std::snprintf(buf, sizeof buf, "%ld:%02ld:%02ld (%.1f s)", s / 3600, (s / 60) % 60, s % 60, seconds);
  return buf;
}


// The reality gap of docs/deploy.md#robustness, or "none".
std::string gap_text(const EpisodeSettings& e) {
  std::string t;
  if (e.sensor_noise_deg > 0.0) t += fmt("tilt noise %.3g°", e.sensor_noise_deg);
  if (e.contact_error > 0.0) t += (t.empty() ? "" : ", ") + fmt("%.3g %% contact flips", 100.0 * e.contact_error);
  if (e.control_delay_samples > 0)
    t += (t.empty() ? "" : ", ") + std::to_string(e.control_delay_samples) +
         (e.control_delay_samples == 1 ? " sample" : " samples") + " of control delay";
  return t.empty() ? "none" : t;
}

const char* kPageCss = R"(body { font-family: 'DejaVu Sans', Arial, sans-serif; margin: 0 auto; max-width: 1100px; padding: 1em 1.5em 3em; color: #222; line-height: 1.4; }
h1 { margin-bottom: 0.2em; overflow-wrap: anywhere; }
h2 { border-bottom: 2px solid #ddd; padding-bottom: 0.2em; margin-top: 1.8em; }
nav a { margin-right: 1em; }
table { border-collapse: collapse; margin: 0.6em 0 1em; font-size: 0.93em; }
th, td { border: 1px solid #ccc; padding: 0.25em 0.6em; text-align: left; vertical-align: top; }
tr > th:first-child { background: #f4f4f4; font-weight: normal; }
tr.qe-head > th { background: #e8eef4; font-weight: bold; }
.qe-tables { display: flex; flex-wrap: wrap; gap: 0 2em; }
.qe-figure { margin: 1.5em 0; }
.qe-fig-img { max-width: 100%; height: auto; border: 1px solid #ddd; background: white; }
figcaption { font-size: 0.92em; color: #333; margin-top: 0.4em; }
.qe-files { color: #666; font-size: 0.9em; }
.qe-missing { background: #fff4e5; border: 1px solid #f0b46c; padding: 0.6em 1em; border-radius: 4px; }
.qe-missing-fig { background: #fbeaea; border: 1px solid #d99; padding: 2em; text-align: center; }
.qe-ok { color: #1a7f37; }
.qe-warn { color: #b35c00; }
pre { background: #f6f8fa; padding: 0.8em; overflow-x: auto; font-size: 0.85em; }
)";

std::string run_table_html(const RunData& run) {
  const RunConfig& c = run.config;
  const World& world = c.world;
  const int done = run.generations.empty() ? -1 : run.generations.back().generation;
  return "<h3>Run</h3>\n" +
         table({"", ""},
               {{"configuration", run.has_config ? "config.toml" : "<span class=\"qe-warn\">default (config.toml missing)</span>"},
                {"terrain", "<code>" + esc(c.terrain) + "</code>"},
                {"seed", std::to_string(c.seed)},
                {"N<sub>ind</sub>, N<sub>gen</sub>, N<sub>clones</sub>, N<sub>inf</sub>",
                 std::to_string(c.bp.individuals) + ", " + std::to_string(c.bp.generations) + ", " + std::to_string(c.bp.clones) +
                     ", " + std::to_string(c.bp.infections)},
                {"joints, neurons per joint", std::to_string(c.limits.joints_min) + "–" + std::to_string(c.limits.joints_max) + ", " +
                                                  std::to_string(c.limits.neurons_min) + "–" + std::to_string(c.limits.neurons_max)},
                {"episode", fmt("%.3g", world.episode.seconds) + " s at " + fmt("%.3g", world.episode.control_dt) + " s, " +
                                (world.episode.engine == PhysicsEngine::kOde ? "ODE " + std::string(to_string(world.episode.solver))
                                                                               : std::string("MuJoCo"))},
                {"coupling (eq. 1)", to_string(world.cpg.coupling)},
                {"reality gap", gap_text(world.episode)},
                {"generations done", done >= 0 ? std::to_string(done) + " of " + std::to_string(c.bp.generations) : "none"},
                {"evaluations (episodes)", std::to_string(run.total_evaluations)},
                {"of them simulated", std::to_string(run.total_simulated) + " (the rest from the phenotype cache)"},
                {"wall time", duration_text(run.wall_seconds)},
                {"history files", std::to_string(run.history_files)}});
}

}  // namespace

// The report page: every section in order, in one file.
std::string page(const PageParts& p, const RunData& run, const ReportResult& res) {
  std::string h = "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n<title>" +
                  esc(p.title) + "</title>\n<style>\n" + kPageCss + replay_css() + "</style>\n</head>\n<body>\n";
  h += "<h1>" + esc(p.title) + "</h1>\n<p>Run directory <code>" + esc(p.run_dir) +
       "</code>; report by quadevo " + kVersion + ". Everything below is in this one file; the figures' SVG, PNG, CSV and "
       "sources are beside it.</p>\n";
  h += "<nav><a href=\"#summary\">Summary</a><a href=\"#replay\">3D replay</a><a href=\"#figures\">Figures</a><a href=\"#config\">Configuration</a></nav>\n";
  h += "<h2 id=\"summary\">Summary</h2>\n";
  if (!res.missing.empty()) {
    h += "<div class=\"qe-missing\" id=\"missing\"><strong>This report is incomplete.</strong> What is missing:<ul>\n";
    for (const std::string& m : res.missing) h += "<li>" + esc(m) + "</li>\n";
    h += "</ul></div>\n";
  }
  if (!run.notes.empty()) {
    h += "<ul class=\"qe-notes\">\n";
    for (const std::string& n : run.notes) h += "<li>" + esc(n) + "</li>\n";
    h += "</ul>\n";
  }
  h += "<div class=\"qe-tables\"><div>\n" + run_table_html(run) + "</div><div>\n" + p.best + "</div><div>\n" +
       p.structure + "</div></div>\n" + p.cost;
  h += "<h2 id=\"replay\">3D replay of the best gait</h2>\n<p>The recorded poses of every body in the episode whose fitness "
       "is shown above (the run's own terrain), drawn with three.js.</p>\n" + p.replay;
  h += "<h2 id=\"figures\">Figures</h2>\n";
  if (p.no_figures) h += "<p class=\"qe-missing\">No figures: the run has neither generations nor a genome yet.</p>\n";
  h += p.figures;
  h += "<h2 id=\"config\">Configuration</h2>\n";
  h += run.has_config ? "<details open><summary>config.toml</summary><pre>" + esc(run.config_text) + "</pre></details>\n"
                      : "<p class=\"qe-missing\">config.toml is missing; the default configuration was assumed.</p>\n";
  h += p.scripts + "</body>\n</html>\n";
  return h;
}

}  // namespace quadevo::report::html
