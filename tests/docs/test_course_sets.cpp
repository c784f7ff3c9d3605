// The course sets of `quadevo adapt --courses` (courses/*.toml,
// docs/adaptive.md#course-sets): each reads, the three sets are disjoint, and
// no terrain seed in them is one that a committed evolution walked on (its
// world, its trial worlds, its adaptive loop's extra courses), so that a
// score on them is a score on ground no gait or setting was chosen on.
#include <gtest/gtest.h>

#include <filesystem>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "adapt/course_set.hpp"
#include "config/run_config.hpp"
#include "eval/trials.hpp"
#include "sim/terrain.hpp"

namespace quadevo::test {
namespace {

namespace fs = std::filesystem;

const fs::path kRoot(QUADEVO_SOURCE_DIR);

// Every rough seed of a terrain: its own, or each rough segment's.
void add_rough_seeds(const TerrainSpec& t, std::set<std::uint64_t>& out) {
  if (t.rough) out.insert(t.rough_params.seed);
  for (const CourseSegment& s : t.course)
    if (s.rough) out.insert(s.rough_params.seed);
}

// The rough seeds that the committed runs (every config.toml under docs/results) evolved on, with a run that used each.
std::map<std::uint64_t, std::string> evolution_seeds() {
  std::map<std::uint64_t, std::string> out;
  for (const auto& e : fs::recursive_directory_iterator(kRoot / "docs" / "results")) {
    if (e.path().filename() != "config.toml") continue;
    const std::string file = e.path().string();
    const RunConfig c = load_config_file(file);
    std::set<std::uint64_t> seeds;
    add_rough_seeds(c.world.terrain, seeds);
    if (c.trials.active())
      for (const World& w : make_trial_set(c.world, c.trials, c.seed, file).worlds) add_rough_seeds(w.terrain, seeds);
    for (const std::string& extra : c.adapt.extra_terrains) add_rough_seeds(parse_terrain(extra, file), seeds);
    for (std::uint64_t s : seeds) out.emplace(s, fs::relative(e.path(), kRoot).string());
  }
  return out;
}

// The retired test set stays disjoint too: its seeds have been looked at.
const char* const kSets[] = {"courses/train.toml", "courses/validation.toml", "courses/test.toml", "courses/retired/test-1.toml"};

TEST(CourseSets, DisjointAndOnGroundNoEvolutionWalked) {
  const std::map<std::uint64_t, std::string> evolved = evolution_seeds();
  ASSERT_GE(evolved.size(), 9u) << "the committed runs walk rough seeds 1 and 101-108 at least";
  std::map<std::uint64_t, std::string> owner;  // rough seed -> the set that walks it
  for (const char* name : kSets) {
    const CourseSet set = load_course_set((kRoot / name).string());
    EXPECT_EQ(set.courses.size(), 4u) << name << ": courses A-D";
    std::set<std::uint64_t> seeds;
    for (const CourseEpisode& ep : set.episodes) {
      add_rough_seeds(parse_terrain(ep.terrain, name), seeds);
      EXPECT_EQ(seeds.count(ep.seed), 1u) << name << ": the episode seed is the terrain's";
    }
    // 40 seeds a course to choose and to report on; the search's training set has 20 (it walks it for every candidate).
    EXPECT_GE(set.episodes.size(), 4u * (std::string(name) == "courses/train.toml" ? 20u : 40u)) << name;
    for (std::uint64_t s : seeds) {
      const auto ev = evolved.find(s);
      EXPECT_TRUE(ev == evolved.end()) << name << ": rough seed " << s << " is the ground of " << ev->second;
      const auto [at, fresh] = owner.emplace(s, name);
      EXPECT_TRUE(fresh) << "rough seed " << s << " is in " << name << " and " << at->second;
    }
  }
}

// The check above sees the seeds that evolutions used: seed 1 (the default
// rough ground of every rough run) and the adaptive loop's courses 101-108
// (docs/results/adapt, its world and its adapt.extra_terrains).
TEST(CourseSets, TheCheckSeesTheGroundOfTheCommittedEvolutions) {
  const std::map<std::uint64_t, std::string> evolved = evolution_seeds();
  for (std::uint64_t s : {1, 101, 102, 103, 104, 105, 106, 107, 108}) EXPECT_EQ(evolved.count(s), 1u) << "seed " << s;
}

}  // namespace
}  // namespace quadevo::test
