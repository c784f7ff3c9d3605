#pragma once
// The report page's HTML (report.cpp assembles its sections): text helpers,
// tables, figures, the run table and the page itself. Internal to src/report.
#include <filesystem>
#include <string>
#include <vector>

#include "report/figures.hpp"
#include "report/report.hpp"
#include "report/run_data.hpp"

namespace quadevo::report::html {

// printf-formatted, or "–" when v is not finite.
std::string fmt(const char* f, double v);
std::string esc(const std::string& s);  // HTML-escaped
// Rows of cells; the first cell of a row is its heading. An all-empty head gives no header row.
std::string table(const std::vector<std::string>& head, const std::vector<std::vector<std::string>>& rows);
// A figure with its SVG inline (or a note that it could not be rendered), caption and files.
std::string figure_html(const std::filesystem::path& dir, const Figure& f, bool rendered, const std::string& extra_html);

// The parts of the page, in page order.
struct PageParts {
  std::string title, run_dir;
  std::string best, structure, cost;  // the best genome's tables (empty without one)
  std::string replay, scripts, figures;
  bool no_figures = false;
};
std::string page(const PageParts& parts, const RunData& run, const ReportResult& res);

}  // namespace quadevo::report::html
