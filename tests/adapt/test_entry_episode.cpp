// The adaptive-loop episode (adapt/entry_episode.hpp) against `quadevo adapt`'s
// own path: AdaptRunner on the library with the candidate in it, every entry
// calibrated by calibrate_flat_roughness. Bit for bit.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "adapt_test_util.hpp"
#include "adapt/entry_episode.hpp"
#include "core/error.hpp"
#include "core/files.hpp"
#include "eval/fitness.hpp"
#include "genome/json.hpp"

namespace quadevo {
namespace {

namespace fs = std::filesystem;

const char* const kLibrary = QUADEVO_SOURCE_DIR "/tests/data/library/library.json";

// The shipped library's flat gait walks onto the slope in about 2 s, where
// the candidate takes over.
RunConfig loop_config(const std::string& entry, const std::string& slope = "14") {
  const std::string text = "[world]\nterrain = \"course:flat(1m),slope:" + slope + "(3m)\"\n" +
                           "[episode]\nseconds = 6.0\n" + "[adapt]\nlibrary = \"" + kLibrary + "\"\nentry = \"" + entry +
                           "\"\nincline_window_seconds = 0.5\nhold_steeper_slope = true\n";
  return parse_config(text, "loop.toml");
}

// The candidate: the shipped rough gait with its sensory weights scaled, so
// that the slot's genome differs from every other entry's. (Its motor
// synapses all sit on paths that operator-0 neurons silence: scaling them
// would change nothing.)
Genome candidate(double scale) {
  Genome g = load_library_file(kLibrary).entries[1].genome;
  for (JointNode& j : g.joints)
    for (NeuronNode& n : j.neurons)
      for (SensorSynapse& s : n.sensory) s.weight *= scale;
  return g;
}

void expect_same(const EpisodeResult& a, const EpisodeResult& b) {
  EXPECT_EQ(a.fitness, b.fitness);
  EXPECT_EQ(a.distance, b.distance);
  EXPECT_EQ(a.tilt, b.tilt);
  EXPECT_EQ(a.fell, b.fell);
  EXPECT_EQ(a.samples, b.samples);
}

TEST(EntryEpisode, IsQuadevoAdaptWithTheCandidateAddedToTheLibrary) {
  const RunConfig c = loop_config("slope:14");
  const EntryEpisodeSpec spec = entry_episode_spec(c, "loop.toml");
  ASSERT_EQ(spec.library.entries.size(), 4u) << "the candidate is added";
  EXPECT_EQ(spec.slot, 3);
  EXPECT_EQ(spec.library.entries[3].label, "slope:14");
  const Genome g = candidate(0.9);
  const AdaptResult got = run_entry_episode(c.world, spec, g);

  ControllerLibrary lib = load_library_file(kLibrary);
  LibraryEntry e = test::entry("slope:14", g);
  e.cpg = c.world.cpg;
  e.joint_map = c.world.joint_map;
  lib.entries.push_back(e);
  AdaptOptions o;  // rough_baselines empty: every entry calibrated, as quadevo adapt does
  o.estimator = c.adapt.estimator;
  o.switching = c.adapt.switching;
  const AdaptResult want = AdaptRunner(c.world, lib, o).run();
  expect_same(got.episode, want.episode);
  ASSERT_EQ(got.switches.size(), want.switches.size());
  bool slot_ran = false;
  for (const SwitchEvent& s : got.switches) slot_ran = slot_ran || s.to == 3;
  EXPECT_TRUE(slot_ran) << "the course must hand over to the candidate, or the test proves nothing";
}

TEST(EntryEpisode, ReplacesAnEntryOfTheSameLabelAndTheCandidateMatters) {
  const RunConfig c = loop_config("slope:5", "5");
  const EntryEpisodeSpec spec = entry_episode_spec(c, "loop.toml");
  EXPECT_EQ(spec.library.entries.size(), 3u) << "slope:5 is replaced, not added";
  EXPECT_EQ(spec.slot, 2);
  const AdaptResult ran = run_entry_episode(c.world, spec, candidate(1.0));
  bool slot_ran = false;
  for (const SwitchEvent& s : ran.switches) slot_ran = slot_ran || s.to == 2;
  ASSERT_TRUE(slot_ran) << "the course must hand over to the slot";
  const EpisodeResult a = ran.episode;
  const EpisodeResult b = run_entry_episode(c.world, spec, candidate(0.5)).episode;
  EXPECT_NE(a.fitness, b.fitness) << "another genome in the slot must walk otherwise";
  expect_same(a, run_entry_episode(c.world, spec, candidate(1.0)).episode);  // deterministic
}

TEST(EntryEpisode, TheFactoryIsEmptyWithoutALibraryAndRunsTheLoopWithOne) {
  RunConfig plain = loop_config("slope:14");
  plain.adapt.library.clear();
  EXPECT_FALSE(episode_factory(plain, "plain.toml"));
  const RunConfig c = loop_config("slope:14");
  const GenomeEpisodeFactory f = episode_factory(c, "loop.toml");
  ASSERT_TRUE(f);
  const Genome g = candidate(0.9);
  expect_same(f(c.world)->run(g), run_entry_episode(c.world, entry_episode_spec(c, "loop.toml"), g).episode);
}

TEST(EntryEpisode, BadLibraryNamesTheKeyAndTheFile) {
  RunConfig c = loop_config("slope:14");
  c.adapt.library = "/nonexistent/lib.json";
  try {
    entry_episode_spec(c, "run.toml");
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("run.toml: adapt.library: /nonexistent/lib.json"), std::string::npos) << m;
  }
  // A library whose entry names a genome file: the run's copy would lose it.
  const fs::path dir = fs::temp_directory_path() / ("quadevo_entry_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  write_file_atomic(dir / "g.json", genome_to_text(candidate(1.0), nullptr));
  ControllerLibrary lib = load_library_file(kLibrary);
  lib.entries[0].genome_file = "g.json";
  write_file_atomic(dir / "lib.json", library_to_text(lib));
  c.adapt.library = (dir / "lib.json").string();
  try {
    entry_episode_spec(c, "run.toml");
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("entries[0].genome_file: expected an embedded genome"), std::string::npos) << m;
  }
  fs::remove_all(dir);
}

// With adapt.extra_terrains the score is the mean of one `quadevo adapt`
// episode per terrain: each terrain's episode alone (a config whose
// world.terrain is that terrain) gives the same result bit for bit.
TEST(EntryEpisode, ExtraTerrainsScoreTheMeanOfEachTerrainsOwnEpisode) {
  RunConfig c = loop_config("slope:14");
  const std::vector<std::string> extras = {"course:flat(1m),slope:5(3m)", "course:flat(0.5m),slope:14(3m)"};
  c.adapt.extra_terrains = extras;
  const EntryEpisodeSpec spec = entry_episode_spec(c, "loop.toml");
  ASSERT_EQ(spec.extra_terrains.size(), 2u);
  const Genome g = candidate(0.9);
  Trace trace;
  std::vector<EpisodeResult> per_terrain;
  const AdaptResult got = run_entry_episode(c.world, spec, g, &trace, nullptr, &per_terrain);
  ASSERT_EQ(per_terrain.size(), 3u);

  RunConfig one = loop_config("slope:14");
  const EntryEpisodeSpec one_spec = entry_episode_spec(one, "one.toml");  // calibrated on the plane: any terrain
  const AdaptResult first = run_entry_episode(one.world, one_spec, g);
  expect_same(per_terrain[0], first.episode);
  EXPECT_EQ(got.switches.size(), first.switches.size()) << "switches are the first terrain's";
  EXPECT_EQ(static_cast<int>(trace.rows.size()), first.episode.samples) << "the trace is the first terrain's";
  double fitness = first.episode.fitness, distance = first.episode.distance;
  int samples = first.episode.samples;
  for (std::size_t i = 0; i < extras.size(); ++i) {
    one.world.terrain = parse_terrain(extras[i], "test");
    const EpisodeResult alone = run_entry_episode(one.world, one_spec, g).episode;
    expect_same(per_terrain[i + 1], alone);
    fitness += alone.fitness;
    distance += alone.distance;
    samples += alone.samples;
  }
  EXPECT_NE(per_terrain[1].fitness, per_terrain[0].fitness) << "the terrains must differ, or the mean proves nothing";
  EXPECT_DOUBLE_EQ(got.episode.fitness, fitness / 3.0);
  EXPECT_DOUBLE_EQ(got.episode.distance, distance / 3.0);
  EXPECT_EQ(got.episode.samples, samples);
  // The evaluators' episode scores the same.
  expect_same(episode_factory(c, "loop.toml")(c.world)->run(g), got.episode);
}

TEST(EntryEpisode, MeanEpisodeFallsIfAnyFellAndADivergenceIsTheWorst) {
  FitnessParams f;
  EpisodeResult a, b;
  a.fitness = 10.0;
  b.fitness = 1010.0;
  b.fell = true;
  EpisodeResult m = mean_episode({a, b}, f);
  EXPECT_DOUBLE_EQ(m.fitness, 510.0);
  EXPECT_TRUE(m.fell);
  b.diverged = true;
  b.network_bounded = false;
  m = mean_episode({a, b}, f);
  EXPECT_TRUE(m.diverged);
  EXPECT_EQ(m.fitness, f.diverged_fitness);
  EXPECT_FALSE(m.network_bounded);
  expect_same(mean_episode({a}, f), a);
}

// adapt.score = "crossed": the courses not crossed rank first. Crossing one
// course of three and falling on the other two beats standing at the foot of
// all three, which the mean ranks first (the standing optimum).
TEST(EntryEpisode, CrossedScoreRanksFewerUncrossedCoursesFirstThenTheMean) {
  World world = default_world(parse_terrain("course:flat(3m),rough:seed=101(3m),slope:20(3m),flat(3m)", "test"));
  const std::vector<TerrainSpec> courses(3, world.terrain);
  EpisodeResult stand, cross, fall;
  stand.fitness = 11.5, stand.distance = 5.9;          // at the foot of the slope
  cross.fitness = 8.5, cross.distance = 9.0 + 0.5;  // exactly the crossing line, 0.5 m onto the last segment
  fall.fitness = 1500.0, fall.distance = 6.2, fall.fell = true;
  EXPECT_FALSE(crossed_course(world.terrain, stand));
  EXPECT_TRUE(crossed_course(world.terrain, cross));
  EpisodeResult short_of_it = cross;
  short_of_it.distance = 9.49;
  EXPECT_FALSE(crossed_course(world.terrain, short_of_it));
  EpisodeResult fell_beyond = cross;
  fell_beyond.fell = true;
  EXPECT_FALSE(crossed_course(world.terrain, fell_beyond)) << "a fall is never a crossing";
  EXPECT_FALSE(crossed_course(parse_terrain("slope:20", "test"), cross)) << "no course, nothing to cross";

  const std::vector<EpisodeResult> standing{stand, stand, stand}, one_crossing{cross, fall, fall};
  EXPECT_LT(score_terrains(standing, courses, world, false).fitness, score_terrains(one_crossing, courses, world, false).fitness);
  const double k = uncrossed_penalty(world.fitness, world.episode.fall_tilt_deg);
  EXPECT_DOUBLE_EQ(score_terrains(standing, courses, world, true).fitness, 11.5 + 3 * k);
  EXPECT_DOUBLE_EQ(score_terrains(one_crossing, courses, world, true).fitness, (8.5 + 3000.0) / 3.0 + 2 * k);
  EXPECT_LT(score_terrains(one_crossing, courses, world, true).fitness, score_terrains(standing, courses, world, true).fitness);
  // Among equal crossings the mean decides: standing beats falling.
  const std::vector<EpisodeResult> cross_and_stand{cross, stand, stand};
  EXPECT_LT(score_terrains(cross_and_stand, courses, world, true).fitness,
            score_terrains(one_crossing, courses, world, true).fitness);
  EXPECT_LT(score_terrains({cross, cross, cross}, courses, world, true).fitness, 8.5 + 1e-12);
  // The penalty exceeds the widest gap between two scores: the worst fallen
  // score of the fitness rules against the best kept one.
  FitnessParams& f = world.fitness;
  const double best_kept = f.alpha2 * (f.upsilon - speed_clamp(f));
  const double worst_fallen = f.alpha1 * max_kept_tilt(f, world.episode.fall_tilt_deg) +
                              f.alpha2 * (f.upsilon + speed_clamp(f)) + 2.0 * f.fall_penalty;
  EXPECT_GT(k, worst_fallen - best_kept);
  EpisodeResult diverged = cross;
  diverged.diverged = true;
  EXPECT_EQ(score_terrains({cross, diverged, stand}, courses, world, true).fitness, f.diverged_fitness);
}

// In the loop: the run's score is score_terrains over each course's own
// `quadevo adapt` episode, so a course the candidate crosses costs nothing.
TEST(EntryEpisode, CrossedScoreAddsThePenaltyOfEachCourseNotCrossed) {
  RunConfig c = loop_config("slope:14");
  c.adapt.extra_terrains = {"course:flat(1m),slope:5(3m)", "course:flat(0.2m),flat(0.3m)"};
  const EntryEpisodeSpec mean_spec = entry_episode_spec(c, "loop.toml");
  c.adapt.score = "crossed";
  const EntryEpisodeSpec spec = entry_episode_spec(c, "loop.toml");
  ASSERT_TRUE(spec.score_crossings);
  const Genome g = candidate(0.9);
  std::vector<EpisodeResult> per_terrain;
  const EpisodeResult got = run_entry_episode(c.world, spec, g, nullptr, nullptr, &per_terrain).episode;
  const EpisodeResult mean = run_entry_episode(c.world, mean_spec, g).episode;
  ASSERT_EQ(per_terrain.size(), 3u);
  int uncrossed = 0;
  uncrossed += crossed_course(c.world.terrain, per_terrain[0]) ? 0 : 1;
  for (std::size_t i = 1; i < 3; ++i) uncrossed += crossed_course(spec.extra_terrains[i - 1], per_terrain[i]) ? 0 : 1;
  EXPECT_TRUE(crossed_course(spec.extra_terrains[1], per_terrain[2])) << "the 0.5 m course is crossed in 6 s";
  EXPECT_GE(uncrossed, 1) << "4 m in 6 s is not";
  EXPECT_LT(uncrossed, 3);
  EXPECT_DOUBLE_EQ(got.fitness,
                   mean.fitness + uncrossed * uncrossed_penalty(c.world.fitness, c.world.episode.fall_tilt_deg));
  expect_same(episode_factory(c, "loop.toml")(c.world)->run(g), got);
  // A terrain that is no course (a flag may replace the config's) is refused.
  c.world.terrain = parse_terrain("slope:5", "test");
  EXPECT_THROW(entry_episode_spec(c, "loop.toml"), InputError);
}

}  // namespace
}  // namespace quadevo
