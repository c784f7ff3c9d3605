#include "sim/terrain.hpp"

#include <charconv>
#include <cmath>
#include <vector>

#include "core/error.hpp"
#include "core/files.hpp"

namespace quadevo {

namespace {

constexpr const char* kExpected =
    "'+'-joined parts: flat, slope:DEG, rough[:height=M,spacing=M,seed=N], friction=MU";

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> parts;
  std::size_t start = 0;
  while (true) {
    const std::size_t pos = s.find(sep, start);
    parts.push_back(s.substr(start, pos == std::string::npos ? std::string::npos : pos - start));
    if (pos == std::string::npos) break;
    start = pos + 1;
  }
  return parts;
}

bool parse_number(const std::string& text, double& out) {
  if (text.empty()) return false;
  const char* first = text.data();
  const char* last = first + text.size();
  if (*first == '+') ++first;  // from_chars rejects a leading '+'
  const auto res = std::from_chars(first, last, out);
  return res.ec == std::errc() && res.ptr == last && std::isfinite(out);
}

bool parse_seed(const std::string& text, std::uint64_t& out) {
  if (text.empty()) return false;
  const auto res = std::from_chars(text.data(), text.data() + text.size(), out);
  return res.ec == std::errc() && res.ptr == text.data() + text.size();
}

}  // namespace

TerrainSpec parse_terrain(const std::string& spec, const std::string& where) {
  const std::string field;  // `where` already names the flag or key
  if (spec.empty()) throw_input_error(where, field, kExpected, "an empty spec");
  TerrainSpec t;
  bool seen_flat = false, seen_slope = false, seen_rough = false, seen_friction = false;
  auto once = [&](bool& seen, const std::string& part) {
    if (seen) throw_input_error(where, field, "each part at most once", "'" + part + "' again in '" + spec + "'");
    seen = true;
  };
  for (const std::string& part : split(spec, '+')) {
    const std::string quoted = "'" + part + "' in '" + spec + "'";
    if (part == "flat") {
      once(seen_flat, "flat");
    } else if (part.rfind("slope:", 0) == 0) {
      once(seen_slope, "slope");
      double deg = 0.0;
      if (!parse_number(part.substr(6), deg) || std::fabs(deg) >= 45.0) {
        throw_input_error(where, field, "slope:DEG with DEG a number of degrees in (-45, 45)", quoted);
      }
      t.slope_deg = deg;
    } else if (part == "rough" || part.rfind("rough:", 0) == 0) {
      once(seen_rough, "rough");
      t.rough = true;
      if (part.size() > 5) {
        bool h = false, s = false, n = false;
        for (const std::string& opt : split(part.substr(6), ',')) {
          const std::size_t eq = opt.find('=');
          const std::string key = opt.substr(0, eq);
          const std::string value = eq == std::string::npos ? std::string() : opt.substr(eq + 1);
          const std::string what = "'" + opt + "' in '" + spec + "'";
          if (key == "height" && !h) {
            h = true;
            if (!parse_number(value, t.rough_params.height) || t.rough_params.height < 0.0 ||
                t.rough_params.height > 0.5) {
              throw_input_error(where, field, "rough height=M with M in 0..0.5 (m)", what);
            }
          } else if (key == "spacing" && !s) {
            s = true;
            if (!parse_number(value, t.rough_params.spacing) || t.rough_params.spacing < 0.02 ||
                t.rough_params.spacing > 2.0) {
              throw_input_error(where, field, "rough spacing=M with M in 0.02..2 (m)", what);
            }
          } else if (key == "seed" && !n) {
            n = true;
            if (!parse_seed(value, t.rough_params.seed)) {
              throw_input_error(where, field, "rough seed=N with N a non-negative integer", what);
            }
          } else {
            throw_input_error(where, field, "rough options height=M, spacing=M, seed=N, each at most once", what);
          }
        }
      }
    } else if (part.rfind("friction=", 0) == 0) {
      once(seen_friction, "friction");
      double mu = 0.0;
      if (!parse_number(part.substr(9), mu) || mu <= 0.0 || mu > 10.0) {
        throw_input_error(where, field, "friction=MU with MU in (0, 10]", quoted);
      }
      t.friction = mu;
    } else {
      throw_input_error(where, field, kExpected, quoted);
    }
  }
  return t;
}

std::string to_string(const TerrainSpec& t) {
  std::string s;
  auto add = [&](const std::string& part) { s += (s.empty() ? "" : "+") + part; };
  if (t.rough) {
    add("rough:height=" + format_double(t.rough_params.height) + ",spacing=" +
        format_double(t.rough_params.spacing) + ",seed=" + std::to_string(t.rough_params.seed));
  }
  if (t.slope_deg != 0.0) add("slope:" + format_double(t.slope_deg));
  if (t.friction != 1.0) add("friction=" + format_double(t.friction));
  return s.empty() ? "flat" : s;
}

}  // namespace quadevo
