#include "sim/terrain.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <vector>

#include "core/error.hpp"
#include "core/files.hpp"
#include "core/rng.hpp"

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

TerrainSpec parse_course(const std::string& spec, const std::string& where);

}  // namespace

TerrainSpec parse_terrain(const std::string& spec, const std::string& where) {
  const std::string field;  // `where` already names the flag or key
  if (spec.empty()) throw_input_error(where, field, kExpected, "an empty spec");
  if (spec.rfind("course:", 0) == 0) return parse_course(spec, where);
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
  if (is_course(t)) {
    std::string c = "course:";
    for (std::size_t i = 0; i < t.course.size(); ++i) {
      if (i) c += ',';
      c += to_string(segment_terrain(t.course[i])) + "(" + format_double(t.course[i].length) + "m)";
    }
    return c;
  }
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

// ---- courses ------------------------------------------------------------------

namespace quadevo {

namespace {

constexpr const char* kCourseExpected =
    "course:SEG(LENm),SEG(LENm),... with SEG a terrain spec without a course and LEN in (0, 1000] m";
constexpr int kMaxCourseSegments = 100;
constexpr double kMaxSegmentLength = 1000.0;  // m
// Ground truth geometry (docs/robot.md#courses).
constexpr double kGridSpacing = 0.05;       // m, the height grid's sample spacing (finer if a rough spacing is)
constexpr double kCourseBehind = 5.0;       // m of ground behind the start
constexpr double kCourseBeyond = 10.0;      // m of ground beyond the course's end
constexpr double kCourseHalfWidth = 8.0;    // m, |y| covered (gaits drift sideways on long courses)
constexpr double kSpawnFlat = 0.4, kSpawnRamp = 0.8;  // m, the start is level within 0.4 m (as rough)

// "'part' in 'spec'", built by appending (GCC 12 warns falsely on "..." + temporary).
std::string quoted_in(const std::string& part, const std::string& spec) {
  std::string s = "'";
  s += part;
  s += "' in '";
  s += spec;
  s += "'";
  return s;
}

double smooth(double e0, double e1, double x) {
  const double t = std::clamp((x - e0) / (e1 - e0), 0.0, 1.0);
  return t * t * (3.0 - 2.0 * t);
}

TerrainSpec parse_course(const std::string& spec, const std::string& where) {
  const std::string field;
  TerrainSpec t;
  std::size_t pos = 7;  // after "course:"
  while (true) {
    const int number = static_cast<int>(t.course.size()) + 1;
    const std::string seg_where = where + ": course segment " + std::to_string(number);
    const std::size_t open = spec.find('(', pos);
    const std::size_t close = open == std::string::npos ? std::string::npos : spec.find(')', open);
    if (close == std::string::npos) {
      throw_input_error(seg_where, field, kCourseExpected, quoted_in(spec.substr(pos), spec));
    }
    const std::string ground = spec.substr(pos, open - pos);
    std::string len_text = spec.substr(open + 1, close - open - 1);
    if (ground.rfind("course:", 0) == 0 || ground.find("course") != std::string::npos) {
      throw_input_error(seg_where, field, "a terrain spec without a course", quoted_in(ground, spec));
    }
    const TerrainSpec g = parse_terrain(ground, seg_where);
    if (!len_text.empty() && len_text.back() == 'm') len_text.pop_back();
    double len = 0.0;
    if (!parse_number(len_text, len) || !(len > 0.0 && len <= kMaxSegmentLength)) {
      throw_input_error(seg_where, field, "a length LEN in (0, 1000] m, written (LENm) or (LEN)",
                        quoted_in(spec.substr(open, close - open + 1), spec));
    }
    CourseSegment seg;
    seg.length = len;
    seg.slope_deg = g.slope_deg;
    seg.rough = g.rough;
    seg.rough_params = g.rough_params;
    seg.friction = g.friction;
    t.course.push_back(seg);
    if (static_cast<int>(t.course.size()) > kMaxCourseSegments) {
      throw_input_error(where, field, "at most 100 course segments", "more in '" + spec + "'");
    }
    pos = close + 1;
    if (pos == spec.size()) break;
    if (spec[pos] != ',' || pos + 1 == spec.size()) {
      throw_input_error(seg_where, field, "',' between segments and nothing after the last ')'",
                        quoted_in(spec.substr(pos), spec));
    }
    ++pos;
  }
  return t;
}

}  // namespace

bool has_rough_ground(const TerrainSpec& t) {
  return t.rough || std::any_of(t.course.begin(), t.course.end(), [](const CourseSegment& s) { return s.rough; });
}

void set_rough_seed(TerrainSpec& t, std::uint64_t seed) {
  t.rough_params.seed = seed;
  for (CourseSegment& s : t.course) s.rough_params.seed = seed;
}

bool is_course(const TerrainSpec& t) { return !t.course.empty(); }

double course_length(const TerrainSpec& t) {
  double sum = 0.0;
  for (const CourseSegment& s : t.course) sum += s.length;
  return sum;
}

double course_segment_start(const TerrainSpec& t, int index) {
  double x = 0.0;
  for (int i = 0; i < index && i < static_cast<int>(t.course.size()); ++i) x += t.course[static_cast<std::size_t>(i)].length;
  return x;
}

int course_segment_at(const TerrainSpec& t, double x) {
  const int n = static_cast<int>(t.course.size());
  double start = 0.0;
  for (int i = 0; i + 1 < n; ++i) {
    start += t.course[static_cast<std::size_t>(i)].length;
    if (x < start) return i;
  }
  return n > 0 ? n - 1 : 0;
}

std::vector<CourseBox> course_base_boxes(const TerrainSpec& t, double drop) {
  constexpr double kFar = 1000.0;      // m the first and last boxes reach beyond the course
  constexpr double kWidth = 2000.0;    // m, box extent in y
  constexpr double kThick = 50.0;      // m, box depth below its top face
  constexpr double kJoinOverlap = 0.5; // m a box reaches into its neighbour at a concave join
  const std::vector<CourseSegment>& segs = t.course;
  const int n = static_cast<int>(segs.size());
  auto grade = [&](int i) { return std::tan(segs[static_cast<std::size_t>(i)].slope_deg * M_PI / 180.0); };
  std::vector<CourseBox> boxes;
  boxes.reserve(segs.size());
  for (int i = 0; i < n; ++i) {
    const CourseSegment& seg = segs[static_cast<std::size_t>(i)];
    const double start = course_segment_start(t, i);
    const double end = start + seg.length;
    const double g = grade(i);
    const double h0 = course_base_height(t, start);
    double lo = i == 0 ? start - kFar : start;
    double hi = i + 1 == n ? end + kFar : end;
    if (i > 0 && grade(i - 1) < g) lo -= kJoinOverlap;      // concave join behind
    if (i + 1 < n && grade(i + 1) > g) hi += kJoinOverlap;  // concave join ahead
    const double theta = std::atan(g);
    const double xm = 0.5 * (lo + hi), zm = h0 + (xm - start) * g - drop;
    CourseBox b;
    b.length = (hi - lo) / std::cos(theta);
    b.width = kWidth;
    b.thickness = kThick;
    // The top face's middle at (xm, 0, zm); the centre lies half the depth below along the normal.
    b.x = xm + std::sin(theta) * 0.5 * kThick;
    b.z = zm - std::cos(theta) * 0.5 * kThick;
    b.slope_deg = seg.slope_deg;
    b.friction = seg.friction;
    boxes.push_back(b);
  }
  return boxes;
}

double course_base_height(const TerrainSpec& t, double x) {
  if (!is_course(t)) return x * std::tan(t.slope_deg * M_PI / 180.0);
  const int n = static_cast<int>(t.course.size());
  double start = 0.0, z = 0.0;
  for (int i = 0; i < n; ++i) {
    const CourseSegment& s = t.course[static_cast<std::size_t>(i)];
    const double grade = std::tan(s.slope_deg * M_PI / 180.0);
    const bool last = i + 1 == n;
    if (i == 0 && x < 0.0) return x * grade;  // the first segment also covers x < 0
    if (last || x < start + s.length) return z + (x - start) * grade;
    z += s.length * grade;
    start += s.length;
  }
  return z;
}

double ground_friction_at(const TerrainSpec& t, double x) {
  if (!is_course(t)) return t.friction;
  return t.course[static_cast<std::size_t>(course_segment_at(t, x))].friction;
}

double spawn_slope_deg(const TerrainSpec& t) { return is_course(t) ? t.course.front().slope_deg : t.slope_deg; }

TerrainSpec segment_terrain(const CourseSegment& s) {
  TerrainSpec t;
  t.slope_deg = s.slope_deg;
  t.rough = s.rough;
  t.rough_params = s.rough_params;
  t.friction = s.friction;
  return t;
}

HeightGrid course_height_grid(const TerrainSpec& t) {
  HeightGrid g;
  if (!is_course(t)) return g;
  double spacing = kGridSpacing;
  for (const CourseSegment& s : t.course)
    if (s.rough) spacing = std::min(spacing, s.rough_params.spacing);
  g.spacing = spacing;
  g.x0 = -kCourseBehind;
  g.y0 = -kCourseHalfWidth;
  g.nx = static_cast<int>(std::ceil((kCourseBehind + course_length(t) + kCourseBeyond) / spacing - 1e-9)) + 1;
  g.ny = static_cast<int>(std::lround(2.0 * kCourseHalfWidth / spacing)) + 1;
  g.z.assign(static_cast<std::size_t>(g.nx) * static_cast<std::size_t>(g.ny), 0.0);
  for (int ix = 0; ix < g.nx; ++ix) {
    const double x = g.x0 + ix * spacing;
    const double base = course_base_height(t, x);
    for (int iy = 0; iy < g.ny; ++iy) g.z[static_cast<std::size_t>(iy * g.nx + ix)] = base;
  }
  // Bumps of each rough segment: a grid of spacing S from the segment's start,
  // heights uniform in [0, H] from the segment's own stream (seed, "rough", index).
  const int n = static_cast<int>(t.course.size());
  for (int i = 0; i < n; ++i) {
    const CourseSegment& s = t.course[static_cast<std::size_t>(i)];
    if (!s.rough) continue;
    const RoughSpec& rs = s.rough_params;
    const double start = course_segment_start(t, i);
    const double lo = i == 0 ? g.x0 : start;                       // the first segment extends backward
    const double hi = i + 1 == n ? g.x0 + (g.nx - 1) * spacing : start + s.length;  // the last one forward
    const int bx = static_cast<int>(std::ceil((hi - lo) / rs.spacing)) + 2;
    const int by = static_cast<int>(std::ceil(2.0 * kCourseHalfWidth / rs.spacing)) + 2;
    std::vector<double> bump(static_cast<std::size_t>(bx) * static_cast<std::size_t>(by));
    Rng rng = Rng::stream(rs.seed, {0x726f756768ULL, static_cast<std::uint64_t>(i)});  // "rough", segment
    for (double& b : bump) b = rng.uniform(0.0, rs.height);
    auto bump_at = [&](double x, double y) {
      const double fx = (x - lo) / rs.spacing, fy = (y - g.y0) / rs.spacing;
      const int ix = std::clamp(static_cast<int>(std::floor(fx)), 0, bx - 2);
      const int iy = std::clamp(static_cast<int>(std::floor(fy)), 0, by - 2);
      const double ax = std::clamp(fx - ix, 0.0, 1.0), ay = std::clamp(fy - iy, 0.0, 1.0);
      auto b = [&](int jx, int jy) { return bump[static_cast<std::size_t>(jy * bx + jx)]; };
      return (1 - ay) * ((1 - ax) * b(ix, iy) + ax * b(ix + 1, iy)) + ay * ((1 - ax) * b(ix, iy + 1) + ax * b(ix + 1, iy + 1));
    };
    for (int ix = 0; ix < g.nx; ++ix) {
      const double x = g.x0 + ix * spacing;
      if (x < lo || x > hi) continue;
      // Taper to 0 over one bump spacing at the ends shared with another segment.
      double taper = 1.0;
      if (i > 0) taper *= smooth(start, start + rs.spacing, x);
      if (i + 1 < n) taper *= smooth(start + s.length, start + s.length - rs.spacing, x);
      if (taper <= 0.0) continue;
      for (int iy = 0; iy < g.ny; ++iy) {
        const double y = g.y0 + iy * spacing;
        const double spawn = smooth(kSpawnFlat, kSpawnRamp, std::hypot(x, y));
        g.z[static_cast<std::size_t>(iy * g.nx + ix)] += taper * spawn * bump_at(x, y);
      }
    }
  }
  return g;
}

HeightGrid rough_height_grid(const TerrainSpec& t) {
  HeightGrid g;
  if (!t.rough || is_course(t)) return g;
  const RoughSpec& rs = t.rough_params;
  const double s = rs.spacing;
  const int nx = static_cast<int>(std::lround((kRoughXMax - kRoughXMin) / s)) + 1;
  const int ny = static_cast<int>(std::lround(2.0 * kRoughYHalf / s)) + 1;
  const double width = (nx - 1) * s, depth = (ny - 1) * s;
  const double cx = 0.5 * (kRoughXMin + kRoughXMax);
  g.spacing = s;
  g.nx = nx;
  g.ny = ny;
  g.x0 = cx - 0.5 * width;
  g.y0 = -0.5 * depth;
  g.z.assign(static_cast<std::size_t>(nx) * static_cast<std::size_t>(ny), 0.0);
  // Drawn from +y to -y (row r = ny - 1 - iy), x fastest: the order the
  // heights have always been drawn in, so a seed keeps its terrain.
  Rng rng = Rng::stream(rs.seed, {0x726f756768ULL});  // "rough"
  for (int r = 0; r < ny; ++r) {
    for (int ix = 0; ix < nx; ++ix) {
      const double x = cx + ix * s - 0.5 * width;
      const double y = -(r * s - 0.5 * depth);
      const double bump = rng.uniform(0.0, rs.height);
      const double ramp = smooth(kRoughSpawnFlat, kRoughSpawnRamp, std::hypot(x, y));
      g.z[static_cast<std::size_t>((ny - 1 - r) * nx + ix)] = bump * ramp;
    }
  }
  return g;
}

}  // namespace quadevo
