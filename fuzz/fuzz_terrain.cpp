// Terrain and course spec strings, as `--terrain` and world.terrain read them.
#include "fuzz/fuzz_target.hpp"
#include "sim/terrain.hpp"

void quadevo::fuzz::parse(const std::string& bytes) {
  const TerrainSpec t = parse_terrain(bytes, "fuzz");
  quadevo::fuzz::must_parse_again([&] { (void)parse_terrain(to_string(t), "again"); });  // what it writes, it reads back
}
