#pragma once
// The external programs the report renders with: gnuplot (plots) and
// Graphviz dot (graphs), both from Debian (scripts/setup.sh installs them).
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace quadevo::report {

// The program's full path on $PATH, if any.
std::optional<std::filesystem::path> find_program(const std::string& name);

// Throws InputError naming every missing program and the Debian package that
// brings it (gnuplot -> gnuplot-nox, dot -> graphviz).
void require_programs(const std::vector<std::string>& names);

// Run argv[0] (looked up on $PATH) in `cwd` with stdin from /dev/null and
// stdout+stderr captured. Returns the exit status (-1 if it could not start or
// died of a signal); `output` gets what it printed.
int run_program(const std::vector<std::string>& argv, const std::filesystem::path& cwd, std::string* output);

// Render `script` (a gnuplot file in `dir` that reads its CSVs relative to
// `dir`) to <stem>.svg and, with `png`, <stem>.png of width x height
// pixels. Throws std::runtime_error with gnuplot's message when it fails.
void render_gnuplot(const std::filesystem::path& dir, const std::string& stem, int width, int height, bool png = true);

// Render <stem>.dot in `dir` to <stem>.svg and <stem>.png.
void render_dot(const std::filesystem::path& dir, const std::string& stem);

}  // namespace quadevo::report
