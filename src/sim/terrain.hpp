#pragma once
// Terrain specs (docs/robot.md#terrains). Parts combine with '+':
//   flat                      the level ground plane (the default)
//   slope:DEG                 an incline rising along +x, the walking direction (deg)
//   rough[:height=H,spacing=S,seed=N]
//                             a heightfield of random bumps, H m high at most,
//                             one sample every S m, from seed N; flat near the start
//   friction=MU               Coulomb friction coefficient of the ground
// e.g. "rough+slope:14+friction=0.5".
#include <cstdint>
#include <string>

namespace quadevo {

struct RoughSpec {
  double height = 0.03;      // m, bump heights are uniform in [0, height]
  double spacing = 0.15;     // m, distance between heightfield samples
  std::uint64_t seed = 1;    // the heightfield's random stream
  bool operator==(const RoughSpec&) const = default;
};

struct TerrainSpec {
  double slope_deg = 0.0;  // deg, positive = the ground rises along +x
  bool rough = false;
  RoughSpec rough_params;  // used when rough
  double friction = 1.0;   // Coulomb mu, robot vs ground
  bool operator==(const TerrainSpec&) const = default;
};

// Parse a spec; throws InputError "<where>: expected ..., got ..." where
// `where` names the flag or file key the spec came from (e.g. "--terrain").
TerrainSpec parse_terrain(const std::string& spec, const std::string& where);

// Canonical spec: parse_terrain(to_string(t)) == t. Parts in the order
// rough, slope, friction; defaults left out; "flat" when nothing differs.
std::string to_string(const TerrainSpec& terrain);

}  // namespace quadevo
