#pragma once
// What the gnuplot figures (figures.cpp: Figs. 6, 7; figures_rough.cpp:
// Figs. 9-11) share: number formatting, a CSV of numbers, gnuplot quoting and
// script preamble, colours. Internal to src/report.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <string>
#include <vector>

#include "body/legs.hpp"
#include "core/files.hpp"

namespace quadevo::report::plot {

namespace fs = std::filesystem;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kDeg = 180.0 / M_PI;

// Leg colours, shared with the 3D replay (viewer/replay.js).
inline const char* const kLegColour[kLegs] = {"#d62728", "#2ca02c", "#1f77b4", "#ff7f0e"};
inline const char* const kSeriesColour[] = {"#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#8c564b", "#e377c2",
                                     "#7f7f7f", "#bcbd22", "#17becf", "#ff7f0e", "#393b79", "#637939"};
constexpr int kSeriesColours = 12;

inline std::string num(double v) {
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
inline std::string gq(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += (c == '\'') ? std::string("''") : std::string(1, c);
  return out + "'";
}

inline std::string preamble(const std::string& stem, const std::string& what, const std::vector<std::string>& data) {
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

inline std::string fmt(const char* f, double v) { return format_number(f, v); }

inline double finite_max(const std::vector<double>& v, double fallback) {
  double m = -std::numeric_limits<double>::infinity();
  for (double x : v)
    if (std::isfinite(x)) m = std::max(m, x);
  return std::isfinite(m) ? m : fallback;
}

inline double finite_min(const std::vector<double>& v, double fallback) {
  double m = std::numeric_limits<double>::infinity();
  for (double x : v)
    if (std::isfinite(x)) m = std::min(m, x);
  return std::isfinite(m) ? m : fallback;
}

}  // namespace quadevo::report::plot
