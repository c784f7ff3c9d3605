#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "common/input_error.hpp"
#include "config/run_config.hpp"
#include "core/error.hpp"
#include "core/files.hpp"

namespace quadevo {
namespace {

std::string error_of(const std::string& toml) {
  return ::quadevo::test::input_error_of([&] { parse_config(toml, "test.toml"); });
}

TEST(Config, DefaultsAreTableII) {
  const RunConfig c = parse_config("", "empty.toml");
  EXPECT_EQ(c.bp.individuals, 100);
  EXPECT_EQ(c.bp.generations, 50);
  EXPECT_EQ(c.bp.clones, 10);
  EXPECT_EQ(c.bp.infections, 30);
  EXPECT_EQ(c.limits.weight_min, 0.0);
  EXPECT_EQ(c.limits.weight_max, 4.0);
  EXPECT_EQ(c.limits.joints_min, 1);
  EXPECT_EQ(c.limits.joints_max, 3);
  EXPECT_EQ(c.limits.neurons_max, 4);
  EXPECT_EQ(c.world.fitness.alpha1, 0.75);
  EXPECT_EQ(c.world.fitness.alpha2, 0.25);
}

TEST(Config, ReadsValues) {
  const RunConfig c = parse_config("seed = 7\n[bp]\nclones = 3\n[episode]\nseconds = 2\n[world]\nterrain = \"slope:5\"\n",
                                   "t.toml");
  EXPECT_EQ(c.seed, 7u);
  EXPECT_EQ(c.bp.clones, 3);
  EXPECT_EQ(c.world.episode.seconds, 2.0);
  EXPECT_EQ(c.terrain, "slope:5");
}

TEST(Config, RoundTripsThroughToml) {
  RunConfig c = preset_config("quick");
  c.seed = 1234567;
  c.world.cpg.tau = 0.1234567890123;
  c.terrain = "rough+slope:14";
  resolve_robot_and_terrain(c, "test");
  const RunConfig back = parse_config(config_to_toml(c), "back.toml");
  EXPECT_EQ(config_to_toml(back), config_to_toml(c));
  EXPECT_EQ(back.world.cpg.tau, c.world.cpg.tau);
  EXPECT_EQ(back.seed, c.seed);
}

TEST(Config, UnknownKeyNamesKeyAndChoices) {
  const std::string e = error_of("[bp]\nclonez = 3\n");
  EXPECT_NE(e.find("test.toml: bp.clonez"), std::string::npos) << e;
  EXPECT_NE(e.find("clones"), std::string::npos) << e;
  EXPECT_NE(error_of("[bq]\nclones = 3\n").find("bq"), std::string::npos);
  EXPECT_NE(error_of("speed = 3\n").find("speed"), std::string::npos);
}

TEST(Config, WrongTypeAndRangeNameTheRange) {
  std::string e = error_of("[bp]\nclones = \"ten\"\n");
  EXPECT_NE(e.find("bp.clones: expected an integer in [1, 1000], got the string \"ten\""), std::string::npos) << e;
  e = error_of("[bp]\nclones = 0\n");
  EXPECT_NE(e.find("bp.clones: expected an integer in [1, 1000], got 0"), std::string::npos) << e;
  e = error_of("[cpg]\ntau = -1.0\n");
  EXPECT_NE(e.find("cpg.tau"), std::string::npos) << e;
  e = error_of("[genome]\njoints_min = 3\njoints_max = 2\n");
  EXPECT_NE(e.find("genome.joints_max"), std::string::npos) << e;
  e = error_of("[bp]\nclones = 2.5\n");
  EXPECT_NE(e.find("bp.clones"), std::string::npos) << e;
  e = error_of("bp = 3\n");
  EXPECT_NE(e.find("bp"), std::string::npos) << e;
}

TEST(Config, CouplingIsReadWrittenAndChecked) {
  EXPECT_EQ(parse_config("", "t.toml").world.cpg.coupling, CouplingMode::kPaper);
  RunConfig c = parse_config("[cpg]\ncoupling = \"inhibitory\"\n", "t.toml");
  EXPECT_EQ(c.world.cpg.coupling, CouplingMode::kInhibitory);
  EXPECT_EQ(parse_config(config_to_toml(c), "back.toml").world.cpg.coupling, CouplingMode::kInhibitory);
  const std::string e = error_of("[cpg]\ncoupling = \"excitatory\"\n");
  EXPECT_NE(e.find("test.toml: cpg.coupling: expected \"paper\" or \"inhibitory\", got 'excitatory'"), std::string::npos) << e;
}

TEST(Config, EmbeddedRobotIsTheRobotAndRoundTrips) {
  RunConfig c = preset_config("quick");
  Robot r = default_robot();
  r.name = "heavier";
  r.torso_mass = 3.123456789012345;
  r.servo.kp = 17.0;
  c.robot_file = "robots/no-such-file.toml";  // only where it came from
  c.embedded_robot = r;
  resolve_robot_and_terrain(c, "test");
  EXPECT_EQ(c.world.robot, r);
  const std::string text = config_to_toml(c);
  EXPECT_NE(text.find("\n[robot]"), std::string::npos) << text;
  EXPECT_NE(text.find("\n[robot.torso]\n"), std::string::npos) << text;
  const RunConfig back = parse_config(text, "run/config.toml");
  ASSERT_TRUE(back.embedded_robot.has_value());
  EXPECT_EQ(*back.embedded_robot, r);
  EXPECT_EQ(back.world.robot, r);  // the file named by world.robot is not read
  EXPECT_EQ(config_to_toml(back), text);
  // Without the table, the config names its robot file as before.
  EXPECT_FALSE(parse_config(config_to_toml(preset_config("quick")), "t.toml").embedded_robot.has_value());
}

TEST(Config, BadEmbeddedRobotNamesTheTableAndKey) {
  std::string e = error_of("robot = 3\n");
  EXPECT_NE(e.find("test.toml: robot: expected a table [robot]"), std::string::npos) << e;
  e = error_of("[robot]\nname = \"x\"\n[robot.torso]\nmass = -1.0\n");
  EXPECT_NE(e.find("test.toml: robot"), std::string::npos) << e;
  EXPECT_NE(e.find("torso.mass"), std::string::npos) << e;
}

TEST(Config, RealityGapKeys) {
  const RunConfig c = parse_config("[episode]\nsensor_noise_deg = 1.5\ncontact_error = 0.05\ncontrol_delay_samples = 2\n", "t.toml");
  EXPECT_EQ(c.world.episode.sensor_noise_deg, 1.5);
  EXPECT_EQ(c.world.episode.contact_error, 0.05);
  EXPECT_EQ(c.world.episode.control_delay_samples, 2);
  EXPECT_EQ(parse_config(config_to_toml(c), "back.toml").world.episode.control_delay_samples, 2);
  EXPECT_NE(error_of("[episode]\ncontact_error = 2.0\n").find("episode.contact_error: expected a number in [0, 1]"),
            std::string::npos);
  EXPECT_NE(error_of("[episode]\ncontrol_delay_samples = 101\n").find("episode.control_delay_samples"), std::string::npos);
}

TEST(Config, SyntaxErrorNamesLine) {
  const std::string e = error_of("[bp]\nclones = = 3\n");
  EXPECT_NE(e.find("test.toml:2"), std::string::npos) << e;
}

TEST(Config, BadTerrainNamesTheField) {
  const std::string e = error_of("[world]\nterrain = \"lava\"\n");
  EXPECT_NE(e.find("world.terrain"), std::string::npos) << e;
}

TEST(Config, EngineRoundTripsAndOdeIsTheDefault) {
  EXPECT_EQ(parse_config("", "empty.toml").world.episode.engine, PhysicsEngine::kOde);
  const RunConfig c = parse_config("[episode]\nengine = \"mujoco\"\n", "mj.toml");
  EXPECT_EQ(c.world.episode.engine, PhysicsEngine::kMuJoCo);
  const std::string text = config_to_toml(c);
  EXPECT_NE(text.find("engine = \"mujoco\""), std::string::npos) << text;
  EXPECT_EQ(parse_config(text, "back.toml").world.episode.engine, PhysicsEngine::kMuJoCo);
  EXPECT_EQ(engine_settings(c.world.episode).engine, PhysicsEngine::kMuJoCo);
}

TEST(Config, BadEngineNamesTheKeyAndTheChoices) {
  std::string e = error_of("[episode]\nengine = \"bullet\"\n");
  EXPECT_NE(e.find("test.toml: episode.engine"), std::string::npos) << e;
  EXPECT_NE(e.find("ode or mujoco"), std::string::npos) << e;
  EXPECT_NE(e.find("bullet"), std::string::npos) << e;
  e = error_of("[episode]\nengine = 3\n");
  EXPECT_NE(e.find("episode.engine: expected a string"), std::string::npos) << e;
}

TEST(Config, MutationRoundTripsRedrawByDefaultAndIsChecked) {
  EXPECT_EQ(RunConfig().bp.mutation, "redraw");
  const RunConfig c = parse_config("[bp]\nmutation = \"perturb\"\nmutation_sigma = 0.05\n", "p.toml");
  EXPECT_EQ(c.bp.mutation, "perturb");
  EXPECT_EQ(c.bp.mutation_sigma, 0.05);
  const RunConfig back = parse_config(config_to_toml(c), "back.toml");
  EXPECT_EQ(back.bp.mutation, "perturb");
  EXPECT_EQ(back.bp.mutation_sigma, 0.05);
  std::string e = error_of("[bp]\nmutation = \"gauss\"\n");
  EXPECT_NE(e.find("test.toml: bp.mutation"), std::string::npos) << e;
  e = error_of("[bp]\nmutation_sigma = 0.0\n");
  EXPECT_NE(e.find("test.toml: bp.mutation_sigma"), std::string::npos) << e;
  e = error_of("[bp]\nmutation = \"perturb\"\nalgorithm = \"ga\"\n");
  EXPECT_NE(e.find("test.toml: bp.mutation"), std::string::npos) << e;
}

TEST(Config, ParsimonyRoundTripsOffByDefaultAndIsChecked) {
  const RunConfig plain = parse_config("", "empty.toml");
  EXPECT_EQ(plain.bp.parsimony, "none");
  const RunConfig c = parse_config("[bp]\nparsimony = \"lexicographic\"\nparsimony_epsilon = 0.25\n", "p.toml");
  EXPECT_EQ(c.bp.parsimony, "lexicographic");
  EXPECT_EQ(c.bp.parsimony_epsilon, 0.25);
  const RunConfig back = parse_config(config_to_toml(c), "back.toml");
  EXPECT_EQ(back.bp.parsimony, "lexicographic");
  EXPECT_EQ(back.bp.parsimony_epsilon, 0.25);
  std::string e = error_of("[bp]\nparsimony = \"size\"\n");
  EXPECT_NE(e.find("test.toml: bp.parsimony"), std::string::npos) << e;
  EXPECT_NE(e.find("lexicographic"), std::string::npos) << e;
  e = error_of("[bp]\nparsimony_epsilon = -1.0\n");
  EXPECT_NE(e.find("test.toml: bp.parsimony_epsilon"), std::string::npos) << e;
  e = error_of("[bp]\nparsimony = \"lexicographic\"\nalgorithm = \"cmaes\"\n");
  EXPECT_NE(e.find("test.toml: bp.parsimony"), std::string::npos) << e;
  EXPECT_NE(e.find("cmaes"), std::string::npos) << e;
}

TEST(Config, PresetsExistAndShippedFilesMatch) {
  for (const auto& name : preset_names()) {
    const RunConfig c = preset_config(name);
    const auto path = std::filesystem::path(QUADEVO_SOURCE_DIR) / "configs" / (name + ".toml");
    ASSERT_TRUE(std::filesystem::exists(path)) << path;
    EXPECT_EQ(config_to_toml(load_config_file(path.string())), config_to_toml(c)) << name;
  }
  EXPECT_THROW(preset_config("paper-lava"), InputError);
}

}  // namespace
}  // namespace quadevo

namespace quadevo {
namespace {

TEST(Config, FitnessReadingsRoundTripAndNameBadValues) {
  const RunConfig c = parse_config("[fitness]\ntilt = \"oscillation\"\ndistance = \"resultant\"\n", "r.toml");
  EXPECT_EQ(c.world.fitness.tilt, TiltReading::kOscillation);
  EXPECT_EQ(c.world.fitness.distance, DistanceReading::kResultant);
  const RunConfig back = parse_config(config_to_toml(c), "back.toml");
  EXPECT_EQ(back.world.fitness.tilt, TiltReading::kOscillation);
  EXPECT_EQ(back.world.fitness.distance, DistanceReading::kResultant);
  // The defaults are the readings every earlier run used.
  EXPECT_EQ(parse_config("", "e.toml").world.fitness.tilt, TiltReading::kAngle);
  EXPECT_EQ(parse_config("", "e.toml").world.fitness.distance, DistanceReading::kForward);
  try {
    parse_config("[fitness]\ntilt = \"wobble\"\n", "bad.toml");
    ADD_FAILURE() << "accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "bad.toml: fitness.tilt: expected \"angle\", \"oscillation\" or \"rate\", got 'wobble'");
  }
}

}  // namespace
}  // namespace quadevo

namespace quadevo {
namespace {

TEST(Config, AdaptSectionRoundTripsAndDefaultsToPlainEpisodes) {
  EXPECT_TRUE(parse_config("", "t.toml").adapt.library.empty());
  const RunConfig c = parse_config(
      "[adapt]\nlibrary = \"lib.json\"\nentry = \"slope:20\"\nincline_window_seconds = 0.5\n"
      "slope_from_rough_dwell_seconds = 0.3\nhold_steeper_slope = true\nblend_seconds = 0.25\n"
      "extra_terrains = [\"course:rough:seed=2(3m),slope:20(3m)\", \"slope:5\"]\n",
      "t.toml");
  EXPECT_EQ(c.adapt.extra_terrains, (std::vector<std::string>{"course:rough:seed=2(3m),slope:20(3m)", "slope:5"}));
  EXPECT_TRUE(parse_config("", "t.toml").adapt.extra_terrains.empty());
  EXPECT_EQ(c.adapt.library, "lib.json");
  EXPECT_EQ(c.adapt.entry, "slope:20");
  EXPECT_EQ(c.adapt.estimator.incline_window_seconds, 0.5);
  EXPECT_EQ(c.adapt.estimator.slope_from_rough_dwell_seconds, 0.3);
  EXPECT_TRUE(c.adapt.switching.hold_steeper_slope);
  EXPECT_EQ(c.adapt.switching.blend_seconds, 0.25);
  EXPECT_EQ(c.adapt.estimator.dwell_seconds, EstimatorParams{}.dwell_seconds);
  const std::string text = config_to_toml(c);
  const RunConfig back = parse_config(text, "back.toml");
  EXPECT_EQ(config_to_toml(back), text);
  EXPECT_EQ(back.adapt.entry, "slope:20");
  EXPECT_TRUE(back.adapt.switching.hold_steeper_slope);
  EXPECT_EQ(back.adapt.extra_terrains, c.adapt.extra_terrains);
  EXPECT_EQ(back.adapt.score, "mean") << "the default";
  const RunConfig crossed = parse_config(
      "[world]\nterrain = \"course:flat(1m),slope:20(3m)\"\n[adapt]\nlibrary = \"lib.json\"\nentry = \"slope:20\"\n"
      "score = \"crossed\"\nextra_terrains = [\"course:rough:seed=2(3m),slope:20(3m)\"]\n",
      "t.toml");
  EXPECT_EQ(crossed.adapt.score, "crossed");
  EXPECT_EQ(parse_config(config_to_toml(crossed), "back.toml").adapt.score, "crossed");
  EXPECT_EQ(back.adapt.switching.handover, Handover::kShared) << "the default";
  for (Handover h : {Handover::kFresh, Handover::kRunning}) {
    const RunConfig hc = parse_config(std::string("[adapt]\nhandover = \"") + to_string(h) + "\"\n", "t.toml");
    EXPECT_EQ(hc.adapt.switching.handover, h);
    EXPECT_EQ(parse_config(config_to_toml(hc), "back.toml").adapt.switching.handover, h);
  }
  EXPECT_FALSE(back.adapt.switching.crest_to_gentler_slope) << "the default";
  EXPECT_EQ(back.adapt.switching.stand_before_steeper_seconds, 0.0) << "the default: off";
  const RunConfig stand = parse_config(
      "[adapt]\nhold_steeper_slope = true\ncrest_to_gentler_slope = true\nstand_before_steeper_seconds = 1.5\n", "t.toml");
  EXPECT_TRUE(stand.adapt.switching.crest_to_gentler_slope);
  EXPECT_EQ(stand.adapt.switching.stand_before_steeper_seconds, 1.5);
  const RunConfig stand_back = parse_config(config_to_toml(stand), "back.toml");
  EXPECT_TRUE(stand_back.adapt.switching.crest_to_gentler_slope);
  EXPECT_EQ(stand_back.adapt.switching.stand_before_steeper_seconds, 1.5);
  EXPECT_EQ(back.adapt.switching.stand_on_pitch_deg, 0.0) << "the default: off";
  EXPECT_EQ(back.adapt.switching.stand_crouch_rad, 0.0) << "the default: the robot's stance";
  const RunConfig reflex = parse_config(
      "[adapt]\nstand_before_steeper_seconds = 1.5\nstand_on_pitch_deg = 10.0\nstand_crouch_rad = 0.2\n", "t.toml");
  const RunConfig reflex_back = parse_config(config_to_toml(reflex), "back.toml");
  EXPECT_EQ(reflex_back.adapt.switching.stand_on_pitch_deg, 10.0);
  EXPECT_EQ(reflex_back.adapt.switching.stand_crouch_rad, 0.2);
  EXPECT_EQ(back.adapt.switching.crest_hold_seconds, 0.0) << "the default: the hold never times out";
  const RunConfig crest = parse_config("[adapt]\nhold_steeper_slope = true\ncrest_hold_seconds = 8.0\n", "t.toml");
  EXPECT_EQ(parse_config(config_to_toml(crest), "back.toml").adapt.switching.crest_hold_seconds, 8.0);
}

TEST(Config, CrossedScoreNeedsALibraryAndCourses) {
  const std::string lib = "[adapt]\nlibrary = \"lib.json\"\nentry = \"slope:20\"\nscore = \"crossed\"\n";
  std::string e = error_of("[world]\nterrain = \"course:flat(1m),slope:20(3m)\"\n[adapt]\nscore = \"crossed\"\n");
  EXPECT_NE(e.find("test.toml: adapt.score: expected \"mean\" without adapt.library"), std::string::npos) << e;
  e = error_of("[world]\nterrain = \"slope:20\"\n" + lib);
  EXPECT_NE(e.find("test.toml: adapt.score: expected \"mean\" unless world.terrain is a course"), std::string::npos) << e;
  e = error_of("[world]\nterrain = \"course:flat(1m),slope:20(3m)\"\n" + lib + "extra_terrains = [\"course:flat(1m),slope:5(1m)\", \"slope:5\"]\n");
  EXPECT_NE(e.find("test.toml: adapt.extra_terrains[1]: expected a course of at least two segments"), std::string::npos) << e;
  e = error_of("[world]\nterrain = \"course:flat(1m),slope:20(3m)\"\n[adapt]\nlibrary = \"lib.json\"\nentry = \"slope:20\"\nscore = \"most\"\n");
  EXPECT_NE(e.find("test.toml: adapt.score"), std::string::npos) << e;
  EXPECT_NE(e.find("crossed"), std::string::npos) << e << " (the choices)";
}

// Keys removed from [adapt] (docs/adaptive.md#removed-keys): a file from
// before loads; where a controller would use them (a run in the adaptive
// loop), another value than the one now built in is refused, naming the key;
// a run config written now has none.
TEST(Config, RemovedAdaptKeysLoadButOnlyAtTheirBuiltInValueWhereTheyWouldAct) {
  const RunConfig old =
      parse_config("[adapt]\nrough_floor_deg = 0.0\ndefault_baseline_deg = 0.7\nswitch_dwell_seconds = 0.0\n", "old.toml");
  EXPECT_TRUE(old.adapt.removed_keys_set.empty());
  const std::string text = config_to_toml(old);
  const std::string loop = "[world]\nterrain = \"slope:20\"\n[adapt]\nlibrary = \"lib.json\"\nentry = \"slope:20\"\n";
  for (const char* key : {"rough_floor_deg", "default_baseline_deg", "switch_dwell_seconds"}) {
    EXPECT_EQ(text.find(key), std::string::npos) << key << " is no longer written";
    const std::string set = std::string(key) + " = 0.2\n";
    const RunConfig plain = parse_config("[adapt]\n" + set, "plain.toml");  // a plain run: [adapt] does nothing
    ASSERT_EQ(plain.adapt.removed_keys_set.size(), 1u);
    EXPECT_EQ(plain.adapt.removed_keys_set[0], std::string(key) + " = 0.2");
    const std::string e = error_of(loop + set);
    EXPECT_NE(e.find(std::string("test.toml: adapt.") + key + ": expected no such key: it was removed"), std::string::npos) << e;
    EXPECT_NE(e.find("docs/adaptive.md#removed-keys"), std::string::npos) << e;
    EXPECT_NE(e.find(std::string("got ") + key + " = 0.2"), std::string::npos) << e;
  }
  EXPECT_NE(error_of("[adapt]\nrough_floor_deg = \"none\"\n").find("adapt.rough_floor_deg"), std::string::npos);
  const std::string unknown = error_of("[adapt]\nno_such_key = 1\n");  // the known keys it offers are today's
  EXPECT_NE(unknown.find("adapt.no_such_key: expected a known key of [adapt] (library,"), std::string::npos) << unknown;
  EXPECT_EQ(unknown.find("switch_dwell_seconds"), std::string::npos) << unknown;
}

TEST(Config, BadAdaptSectionNamesTheKey) {
  std::string e = error_of("[adapt]\nlibrary = \"lib.json\"\n");
  EXPECT_NE(e.find("test.toml: adapt.entry: expected the candidate's label"), std::string::npos) << e;
  e = error_of("[adapt]\nlibrary = \"lib.json\"\nentry = \"course:flat(1m),slope:5(1m)\"\n");
  EXPECT_NE(e.find("test.toml: adapt.entry: expected a terrain spec without a course"), std::string::npos) << e;
  e = error_of("[adapt]\nlibrary = \"lib.json\"\nentry = \"slope:banana\"\n");
  EXPECT_NE(e.find("adapt.entry"), std::string::npos) << e;
  e = error_of("[adapt]\nslope_enter_deg = 3.0\nslope_exit_deg = 4.0\n");
  EXPECT_NE(e.find("test.toml: adapt.slope_exit_deg: expected at most adapt.slope_enter_deg"), std::string::npos) << e;
  e = error_of("[adapt]\nrough_exit_factor = 2.0\n");
  EXPECT_NE(e.find("test.toml: adapt.rough_exit_factor"), std::string::npos) << e;
  e = error_of("[adapt]\nblend_seconds = -1.0\n");
  EXPECT_NE(e.find("test.toml: adapt.blend_seconds"), std::string::npos) << e;
  e = error_of("[adapt]\nhandover = \"warm\"\n");
  EXPECT_NE(e.find("test.toml: adapt.handover: expected shared, fresh or running, got 'warm'"), std::string::npos) << e;
  e = error_of("[adapt]\ncrest_to_gentler_slope = true\n");
  EXPECT_NE(e.find("test.toml: adapt.crest_to_gentler_slope: expected false without adapt.hold_steeper_slope"),
            std::string::npos) << e;
  e = error_of("[adapt]\ncrest_hold_seconds = 8.0\n");
  EXPECT_NE(e.find("test.toml: adapt.crest_hold_seconds: expected 0 without adapt.hold_steeper_slope"), std::string::npos)
      << e;
  e = error_of("[adapt]\nhold_steeper_slope = true\ncrest_hold_seconds = 61.0\n");
  EXPECT_NE(e.find("test.toml: adapt.crest_hold_seconds"), std::string::npos) << e;
  e = error_of("[adapt]\nstand_before_steeper_seconds = 11.0\n");
  EXPECT_NE(e.find("test.toml: adapt.stand_before_steeper_seconds"), std::string::npos) << e;
  e = error_of("[adapt]\nstand_on_pitch_deg = 10.0\n");
  EXPECT_NE(e.find("test.toml: adapt.stand_on_pitch_deg: expected 0 without adapt.stand_before_steeper_seconds"),
            std::string::npos) << e;
  e = error_of("[adapt]\nstand_before_steeper_seconds = 1.5\nstand_on_pitch_deg = 91.0\n");
  EXPECT_NE(e.find("test.toml: adapt.stand_on_pitch_deg"), std::string::npos) << e;
  e = error_of("[adapt]\nstand_crouch_rad = -0.1\n");
  EXPECT_NE(e.find("test.toml: adapt.stand_crouch_rad"), std::string::npos) << e;
  e = error_of("[adapt]\nhold_steeper = true\n");
  EXPECT_NE(e.find("test.toml: adapt.hold_steeper"), std::string::npos) << e;
  EXPECT_NE(e.find("hold_steeper_slope"), std::string::npos) << e << " (the keys it could be)";
  e = error_of("[adapt]\nextra_terrains = [\"slope:5\"]\n");
  EXPECT_NE(e.find("test.toml: adapt.extra_terrains: expected empty without adapt.library"), std::string::npos) << e;
  e = error_of("[adapt]\nlibrary = \"lib.json\"\nentry = \"slope:20\"\nextra_terrains = [\"slope:5\", 3]\n");
  EXPECT_NE(e.find("test.toml: adapt.extra_terrains[1]: expected a string"), std::string::npos) << e;
  e = error_of("[adapt]\nlibrary = \"lib.json\"\nentry = \"slope:20\"\nextra_terrains = \"slope:5\"\n");
  EXPECT_NE(e.find("test.toml: adapt.extra_terrains: expected an array of strings"), std::string::npos) << e;
  e = error_of("[adapt]\nlibrary = \"lib.json\"\nentry = \"slope:20\"\nextra_terrains = [\"slope:5\", \"bumpy\"]\n");
  EXPECT_NE(e.find("test.toml: adapt.extra_terrains[1]"), std::string::npos) << e;
}

}  // namespace
}  // namespace quadevo
