#pragma once
// Terrain specs (docs/robot.md#terrains). Parts combine with '+':
//   flat                      the level ground plane (the default)
//   slope:DEG                 an incline rising along +x, the walking direction (deg)
//   rough[:height=H,spacing=S,seed=N]
//                             a heightfield of random bumps, H m high at most,
//                             one sample every S m, from seed N; flat near the start
//   friction=MU               Coulomb friction coefficient of the ground
// e.g. "rough+slope:14+friction=0.5".
//   course:SEG(LENm),SEG(LENm),...
//                             segments along +x, each a spec of the parts above
//                             (no course inside), LEN m long (docs/robot.md#courses),
// e.g. "course:flat(3m),rough(3m),slope:14(3m),flat(3m)".
#include <cstdint>
#include <string>
#include <vector>

namespace quadevo {

struct RoughSpec {
  double height = 0.03;      // m, bump heights are uniform in [0, height]
  double spacing = 0.15;     // m, distance between heightfield samples
  std::uint64_t seed = 1;    // the heightfield's random stream
  bool operator==(const RoughSpec&) const = default;
};

// One segment of a course: the ground over [start, start + length) in x.
struct CourseSegment {
  double length = 1.0;     // m, horizontal extent along +x
  double slope_deg = 0.0;  // deg; the segment rises length * tan(slope) and the next one continues from there
  bool rough = false;
  RoughSpec rough_params;  // used when rough: bumps on top of the segment's base height
  double friction = 1.0;   // Coulomb mu on this segment
  bool operator==(const CourseSegment&) const = default;
};

struct TerrainSpec {
  double slope_deg = 0.0;  // deg, positive = the ground rises along +x
  bool rough = false;
  RoughSpec rough_params;  // used when rough
  double friction = 1.0;   // Coulomb mu, robot vs ground
  // Non-empty = a course; the four fields above then keep their defaults.
  std::vector<CourseSegment> course;
  bool operator==(const TerrainSpec&) const = default;
};

// Parse a spec; throws InputError "<where>: expected ..., got ..." where
// `where` names the flag or file key the spec came from (e.g. "--terrain").
TerrainSpec parse_terrain(const std::string& spec, const std::string& where);

// Canonical spec: parse_terrain(to_string(t)) == t. Parts in the order
// rough, slope, friction; defaults left out; "flat" when nothing differs.
std::string to_string(const TerrainSpec& terrain);

// Whether any of the ground is rough (the plain terrain or a course segment).
bool has_rough_ground(const TerrainSpec& terrain);
// Every rough patch's heightfield seed set to `seed` (the plain terrain's and
// every course segment's): the same roughness on another heightfield.
void set_rough_seed(TerrainSpec& terrain, std::uint64_t seed);

// ---- courses (docs/robot.md#courses) ----------------------------------------
// Segment 0 starts at x = 0 (the robot's start) and also covers x < 0; the
// last segment continues beyond the course's end. These are ground truth, for
// building the terrain and scoring only: a controller must not read them.
bool is_course(const TerrainSpec& terrain);
double course_length(const TerrainSpec& terrain);                   // m, sum of the segment lengths
double course_segment_start(const TerrainSpec& terrain, int index);  // m, x where segment `index` starts
int course_segment_at(const TerrainSpec& terrain, double x);         // index of the segment under x (0 if no course)
double course_base_height(const TerrainSpec& terrain, double x);     // m, ground height without bumps
double ground_friction_at(const TerrainSpec& terrain, double x);     // mu under x (any terrain)
double spawn_slope_deg(const TerrainSpec& terrain);                  // the slope the robot starts on
// A segment as a plain terrain spec (for its label and canonical text).
TerrainSpec segment_terrain(const CourseSegment& segment);

// The course's ground as a regular height grid, what the engine builds:
// z(ix, iy) at x = x0 + ix * spacing, y = y0 + iy * spacing, row-major in ix.
// Base heights are exact at the samples; rough segments add bumps drawn on
// their own grid (spacing S, seed N) and interpolated bilinearly, tapered to
// 0 over S at the segment's interior ends and flat within 0.4 m of the start.
struct HeightGrid {
  double x0 = 0.0, y0 = 0.0, spacing = 0.05;  // m
  int nx = 0, ny = 0;
  std::vector<double> z;  // m, nx * ny, index iy * nx + ix
  double at(int ix, int iy) const { return z[static_cast<std::size_t>(iy) * static_cast<std::size_t>(nx) + static_cast<std::size_t>(ix)]; }
};
HeightGrid course_height_grid(const TerrainSpec& terrain);

// Under the course's heightfield, `drop` lower, every engine builds one box
// per segment whose top face is the segment's base profile: 2 km wide,
// reaching 1 km behind the start and beyond the end, overlapping its
// neighbour by 0.5 m at a concave join so that no wedge opens under the
// surface. The boxes carry a robot that leaves the heightfield's area.
struct CourseBox {
  double length = 0.0, width = 0.0, thickness = 0.0;  // m, full extents along the slope, across it, along its normal
  double x = 0.0, z = 0.0;                            // m, the centre (y = 0)
  double slope_deg = 0.0;                             // the box is tilted nose-up by this
  double friction = 0.0;                              // the segment's mu
};
std::vector<CourseBox> course_base_boxes(const TerrainSpec& terrain, double drop);

// ---- the plain rough terrain (not a course) ---------------------------------
// Its heightfield covers x in [kRoughXMin, kRoughXMax], |y| <= kRoughYHalf of
// the slope's own frame (x up the slope, z along its normal), m; it is flat
// within kRoughSpawnFlat of the start and reaches full height at kRoughSpawnRamp.
inline constexpr double kRoughXMin = -2.0, kRoughXMax = 8.0, kRoughYHalf = 3.0;
inline constexpr double kRoughSpawnFlat = 0.4, kRoughSpawnRamp = 0.8;
// The bumps every engine builds, tilted with the slope: z(ix, iy) (m, along the
// normal) at slope-frame x = x0 + ix * spacing, y = y0 + iy * spacing, with
// nx = round((kRoughXMax - kRoughXMin) / S) + 1 samples centred on the area's
// middle; heights uniform in [0, H] from the stream (seed, "rough"). Empty
// when the terrain is not rough or is a course.
HeightGrid rough_height_grid(const TerrainSpec& terrain);

}  // namespace quadevo
