// The exported C controller (deploy/export_c.hpp, docs/deploy.md): compiled
// with the system's C compiler, fed the sensor readings of a recorded
// closed-loop episode, it must send the joint targets the simulator's
// controller sent, bit for bit.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "config/run_config.hpp"
#include "cli/cli_util.hpp"
#include "core/error.hpp"
#include "deploy/export_c.hpp"
#include "deploy/robustness.hpp"
#include "eval/gait_measures.hpp"
#include "eval/episode.hpp"
#include "genome/examples.hpp"
#include "genome/expand.hpp"
#include "genome/json.hpp"

namespace quadevo {
namespace {

namespace fs = std::filesystem;

fs::path scratch(const std::string& name) { return test::scratch_dir("deploy_" + name); }
using test::slurp;

int run(const std::string& cmd) {
  const int raw = std::system(cmd.c_str());
  return WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
}

// A driver that reads 6 sensor values per line (hex floats) and prints the
// 16 targets of every step as hex floats.
std::string driver_source(const std::string& name) {
  return "#include <stdio.h>\n#include <stdlib.h>\n#include \"gait.h\"\n"
         "int main(void) {\n"
         "  " + name + "_state st;\n  double s[6], t[4][4];\n  char line[4096];\n"
         "  " + name + "_reset(&st);\n"
         "  while (fgets(line, sizeof line, stdin)) {\n"
         "    char *p = line;\n    int k, leg, j;\n"
         "    for (k = 0; k < 6; ++k) s[k] = strtod(p, &p);\n"
         "    " + name + "_step(&st, s, t);\n"
         "    for (leg = 0; leg < 4; ++leg) for (j = 0; j < 4; ++j) printf(\"%a \", t[leg][j]);\n"
         "    printf(\"\\n\");\n"
         "  }\n  return 0;\n}\n";
}

std::string hex(double x) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%a", x);
  return buf;
}

std::size_t column(const Trace& t, const std::string& name) {
  for (std::size_t c = 0; c < t.columns.size(); ++c)
    if (t.columns[c] == name) return c;
  ADD_FAILURE() << "no trace column " << name;
  return 0;
}

// Writes gait.h and driver.c into `dir` and compiles them with `compiler` (no
// FMA contraction, so the C arithmetic is the simulator's); returns the binary's
// path, or "" after a test failure if it does not compile.
std::string build_driver(const fs::path& dir, const std::string& compiler, const std::string& header,
                         const std::string& driver) {
  {
    std::ofstream(dir / "gait.h") << header;
    std::ofstream(dir / "driver.c") << driver;
  }
  const std::string bin = (dir / "driver").string();
  const int cc = run(compiler + " -O2 -ffp-contract=off -Wall -Wextra -Werror -I" + dir.string() + " " +
                     (dir / "driver.c").string() + " -o " + bin + " -lm 2>" + (dir / "cc.txt").string());
  EXPECT_EQ(cc, 0) << compiler << ":\n" << slurp(dir / "cc.txt");
  return cc == 0 ? bin : std::string();
}

struct Compared {
  int samples = 0;
  int mismatches = 0;
  std::string first_mismatch;
};

// Episode of `genome` in `world` (traced), the header exported from the same
// network, compiled as `compiler` and run on the trace's sensors.
Compared compare_with_simulator(const Genome& genome, const World& world, const std::string& compiler,
                                const std::string& tag) {
  const fs::path dir = scratch(tag);
  const Network net = expand(genome);
  EpisodeRunner runner(world);
  Trace trace;
  runner.run(net, &trace);
  ExportOptions o;
  o.name = "qg_" + tag;
  const std::string bin = build_driver(dir, compiler, export_c_controller(net, world, o), driver_source(o.name));
  Compared out;
  if (bin.empty()) return out;

  const std::size_t pitch = column(trace, "pitch"), roll = column(trace, "roll");
  {
    std::ofstream in(dir / "sensors.txt");
    for (const auto& row : trace.rows) {
      in << hex(row[pitch]) << " " << hex(row[roll]);
      for (int leg = 0; leg < kLegs; ++leg) in << " " << hex(row[column(trace, std::string(leg_name(leg)) + ".contact")]);
      in << "\n";
    }
  }
  EXPECT_EQ(run(bin + " <" + (dir / "sensors.txt").string() + " >" + (dir / "targets.txt").string()), 0);
  std::istringstream got(slurp(dir / "targets.txt"));
  std::string line;
  for (const auto& row : trace.rows) {
    if (!std::getline(got, line)) {
      ++out.mismatches;
      break;
    }
    std::istringstream fields(line);
    for (int leg = 0; leg < kLegs; ++leg)
      for (int j = 0; j < kJointsPerLeg; ++j) {
        std::string v;
        fields >> v;
        const double want = row[column(trace, std::string(leg_name(leg)) + "." + phys_joint_name(j) + ".target")];
        if (v != hex(want)) {
          if (out.mismatches++ == 0)
            out.first_mismatch = "sample " + std::to_string(out.samples) + " " + leg_name(leg) + "." + phys_joint_name(j) +
                                 ": exported " + v + ", simulator " + hex(want);
        }
      }
    ++out.samples;
  }
  fs::remove_all(dir);
  return out;
}

// Four evolved joints (hip_y and ankle driven), (+, -) pairs, sensory synapses.
Genome four_joint_genome() {
  Genome g;
  for (int j = 0; j < 4; ++j) {
    JointNode joint;
    for (int k = 0; k < 2; ++k) {
      NeuronNode n;
      n.op = k == 0 ? 1 : -1;
      n.motor.push_back({LegRelation::kSame, j, 1 - k, 2.0});
      n.motor.push_back({LegRelation::kDiagonal, 0, k, 0.3 + 0.1 * j});
      n.sensory.push_back({k == 0 ? SensorSource::kPitch : SensorSource::kRoll, 0.4});
      n.sensory.push_back({SensorSource::kOwnFoot, -0.2});
      joint.neurons.push_back(n);
    }
    g.joints.push_back(joint);
  }
  return g;
}

const Genome& evolved_genome() {
  static const Genome g =
      load_genome_file(QUADEVO_SOURCE_DIR "/tests/data/golden/paper-flat-reduced/best.json", file_limits());
  return g;
}

TEST(Export, EvolvedGaitGivesTheSimulatorsTargetsBitForBitInC) {
  // The golden paper-flat gait: 2 joints, 24 neurons, walking 10 s.
  const RunConfig c = load_config_file(QUADEVO_SOURCE_DIR "/tests/data/golden/paper-flat-reduced/config.toml");
  const Compared r = compare_with_simulator(evolved_genome(), c.world, "cc -std=c99 -pedantic", "c99");
  EXPECT_EQ(r.samples, c.world.episode.sample_count());
  EXPECT_EQ(r.mismatches, 0) << r.first_mismatch;
}

TEST(Export, FourJointInhibitoryControllerMatchesOnRoughGroundAsCpp) {
  // Every joint evolved (no fallbacks), the inhibitory coupling, rough ground,
  // compiled as C++: the header is also valid C++17.
  World w = default_world(parse_terrain("rough", "test"));
  w.cpg.coupling = CouplingMode::kInhibitory;
  w.episode.seconds = 4.0;
  const Compared r = compare_with_simulator(four_joint_genome(), w, "c++ -std=c++17 -pedantic -x c++", "cxx");
  EXPECT_GT(r.samples, 10);
  EXPECT_EQ(r.mismatches, 0) << r.first_mismatch;
}

TEST(Export, ReferenceGaitWithFallbacksMatches) {
  World w = default_world(parse_terrain("slope:5", "test"));
  w.episode.seconds = 5.0;
  const Compared r = compare_with_simulator(reference_walking_genome(), w, "cc -std=c99 -pedantic", "ref");
  EXPECT_EQ(r.samples, 500);
  EXPECT_EQ(r.mismatches, 0) << r.first_mismatch;
}

TEST(Export, ReflexOnlyControllerWithoutMotorSynapsesMatches) {
  // The quick preset often evolves this: no motor synapse at all (C forbids
  // empty arrays, so the header pads them).
  Genome g;
  for (int j = 0; j < 2; ++j) {
    JointNode joint;
    NeuronNode n;
    n.op = j == 0 ? 1 : -1;
    n.sensory.push_back({SensorSource::kOwnFoot, 0.8});
    n.sensory.push_back({SensorSource::kPitch, -0.5});
    joint.neurons.push_back(n);
    g.joints.push_back(joint);
  }
  ASSERT_EQ(expand(g).motor_synapse_count(), 0);
  World w = default_world();
  w.episode.seconds = 3.0;
  const Compared r = compare_with_simulator(g, w, "cc -std=c99 -pedantic", "reflex");
  EXPECT_GT(r.samples, 10);
  EXPECT_EQ(r.mismatches, 0) << r.first_mismatch;
}

// Compiles `main_body` (C99) against the header of `net` in `world`; returns its stdout.
std::string run_c_driver(const Network& net, const World& world, const std::string& tag, const std::string& main_body) {
  const fs::path dir = scratch(tag);
  ExportOptions o;
  o.name = "qg";
  const std::string bin =
      build_driver(dir, "cc -std=c99 -pedantic", export_c_controller(net, world, o),
                   "#include <math.h>\n#include <stdio.h>\n#include \"gait.h\"\nint main(void) {\n" + main_body +
                       "  return 0;\n}\n");
  if (bin.empty()) return std::string();
  EXPECT_EQ(run(bin + " >" + (dir / "out.txt").string()), 0);
  const std::string out = slurp(dir / "out.txt");
  fs::remove_all(dir);
  return out;
}

TEST(Export, ClampTurnsNonFiniteTargetsIntoTheStanceAndCountsThem) {
  // NaN compares false against both limits, so a plain clamp would pass it to the servo.
  const World w = default_world();
  const std::string out = run_c_driver(expand(evolved_genome()), w, "clamp",
                                       "  double t[4][4] = {{0}};\n  int leg, j, n;\n"
                                       "  t[0][0] = NAN; t[1][1] = HUGE_VAL; t[2][2] = -HUGE_VAL; t[3][3] = 1e6; t[3][2] = -1e6;\n"
                                       "  n = qg_clamp(t);\n  printf(\"%d\\n\", n);\n"
                                       "  for (leg = 0; leg < 4; ++leg) for (j = 0; j < 4; ++j) printf(\"%a\\n\", t[leg][j]);\n");
  std::istringstream in(out);
  int not_finite = -1;
  in >> not_finite;
  EXPECT_EQ(not_finite, 3) << out;
  for (int leg = 0; leg < kLegs; ++leg)
    for (int j = 0; j < kJointsPerLeg; ++j) {
      std::string v;
      in >> v;
      const JointLimit& lim = w.robot.limits[static_cast<std::size_t>(j)];
      const bool was_finite = !(leg == j && leg < 3);
      const double given = leg == 3 && j == 3 ? 1e6 : leg == 3 && j == 2 ? -1e6 : 0.0;
      const double want = was_finite ? std::clamp(given, lim.lo, lim.hi) : w.robot.stance[static_cast<std::size_t>(j)];
      EXPECT_EQ(v, hex(want)) << leg_name(leg) << "." << phys_joint_name(j);
    }
}

TEST(Export, GrowingNetworkOverflowsAndTheClampReportsItWithSafeTargets) {
  // A committed slope best whose state grows without bound (tests/data/golden/slope-growing-s2),
  // stepped on the stance's sensor readings (pitch 20 deg, every foot down): within 60 s its state
  // overflows; from then on every call reports it, and every target it sends is the stance.
  const std::string run_dir = QUADEVO_SOURCE_DIR "/tests/data/golden/slope-growing-s2";
  const RunConfig c = load_config_file(run_dir + "/config.toml");
  const Network net = expand(load_genome_file(run_dir + "/best.json", file_limits()));
  const std::string out = run_c_driver(
      net, c.world, "growth",
      "  qg_state st;\n  double s[6] = {0.3490658503988659, 0.0, 1.0, 1.0, 1.0, 1.0}, t[4][4];\n"
      "  int step, first = -1, later_ok = 1, leg, j, n;\n"
      "  qg_reset(&st);\n"
      "  for (step = 0; step < 6000; ++step) {\n"
      "    qg_step(&st, s, t);\n    n = qg_clamp(t);\n"
      "    if (n > 0 && first < 0) first = step;\n"
      "    if (first >= 0 && n == 0) later_ok = 0;\n"
      "    for (leg = 0; leg < 4; ++leg) for (j = 0; j < 4; ++j)\n"
      "      if (!(t[leg][j] >= qg_limit_lo[j] && t[leg][j] <= qg_limit_hi[j])) later_ok = 0;\n"
      "  }\n"
      "  printf(\"%d %d\\n\", first, later_ok);\n");
  std::istringstream in(out);
  int first = -2, ok = -1;
  in >> first >> ok;
  EXPECT_GT(first, 0) << "the network overflows within 6000 steps (60 s), and not at once: " << out;
  EXPECT_EQ(ok, 1) << "every target stays within the limits, and the overflow is reported at every later step";
}

TEST(Export, HeaderIsSelfContainedAndNamesAreChecked) {
  const Network net = expand(evolved_genome());
  const std::string h = export_c_controller(net, default_world(), ExportOptions{});
  EXPECT_EQ(h.find("#include"), std::string::npos) << "the header must need nothing";
  for (const char* banned : {"malloc", "free(", "new ", "static double", "static int "}) {
    EXPECT_EQ(h.find(banned), std::string::npos) << banned << ": no allocation, no mutable globals";
  }
  EXPECT_NE(h.find("#define QUADEVO_GAIT_NEURONS 24"), std::string::npos);
  EXPECT_NE(h.find("coupling \"paper\""), std::string::npos);
  ExportOptions bad;
  bad.name = "9lives";
  EXPECT_THROW(export_c_controller(net, default_world(), bad), InputError);
  bad.name = "my-gait";
  EXPECT_THROW(export_c_controller(net, default_world(), bad), InputError);
}

TEST(Export, CommandLine) {
  const fs::path dir = scratch("cli");
  const std::string out = (dir / "gait.h").string();
  const std::string best = QUADEVO_SOURCE_DIR "/tests/data/golden/paper-flat-reduced/best.json";
  const std::string cfg = QUADEVO_SOURCE_DIR "/tests/data/golden/paper-flat-reduced/config.toml";
  const auto ok = test::run_quadevo("export " + best + " --config " + cfg + " --out " + out);
  EXPECT_EQ(ok.status, 0) << ok.err;
  EXPECT_NE(ok.out.find("\"neurons\":24"), std::string::npos) << ok.out;
  EXPECT_NE(slurp(out).find("quadevo_gait_step"), std::string::npos);
  const auto bad = test::run_quadevo("export " + best + " --out " + out + " --name 'bad name'");
  EXPECT_EQ(bad.status, 2);
  EXPECT_NE(bad.err.find("--name: expected a C identifier"), std::string::npos) << bad.err;
  EXPECT_EQ(test::run_quadevo("export " + (dir / "none.json").string() + " --out " + out).status, 2);
  fs::remove_all(dir);
}

TEST(Robustness, BatteryStartsNominalAndEachCaseChangesWhatItSays) {
  const World nominal = default_world();
  const auto cases = robustness_cases(nominal);
  ASSERT_GE(cases.size(), 10u);
  EXPECT_EQ(cases[0].name, "nominal");
  auto find = [&](const std::string& name) -> const RobustnessCase& {
    for (const auto& c : cases)
      if (c.name == name) return c;
    ADD_FAILURE() << "no case " << name;
    return cases[0];
  };
  EXPECT_EQ(find("delay_20ms").world.episode.control_delay_samples, 2);
  EXPECT_EQ(find("tilt_noise_3deg").world.episode.sensor_noise_deg, 3.0);
  EXPECT_TRUE(find("tilt_noise_3deg").stochastic);
  EXPECT_EQ(find("payload_25pct").world.robot.torso_mass, 1.25 * nominal.robot.torso_mass);
  EXPECT_EQ(find("weak_servos").world.robot.servo.max_torque, 0.7 * nominal.robot.servo.max_torque);
  EXPECT_EQ(find("slippery").world.terrain.friction, 0.5 * nominal.terrain.friction);
  EXPECT_TRUE(find("rough").world.terrain.rough);
  EXPECT_EQ(find("servo_curve").world.robot.servo.no_load_speed, 1.1 * nominal.robot.servo.max_speed);
  EXPECT_EQ(find("servo_lag_10hz").world.robot.servo.bandwidth_hz, 10.0);
  EXPECT_EQ(find("servo_lag_5hz").world.robot.servo.bandwidth_hz, 5.0);
  EXPECT_EQ(find("mujoco").world.episode.engine, PhysicsEngine::kMuJoCo);
  // Everything else is the nominal world.
  World w = find("delay_20ms").world;
  w.episode.control_delay_samples = 0;
  EXPECT_EQ(w.robot, nominal.robot);
  EXPECT_EQ(w.terrain, nominal.terrain);
}

// A robot file that models its servo's curve or lag already gets no case
// that would be no harsher than its own world.
TEST(Robustness, ServoCasesOnlyWhereTheRobotIsIdealer) {
  const auto names = [](const World& w) {
    std::vector<std::string> out;
    for (const RobustnessCase& c : robustness_cases(w)) out.push_back(c.name);
    return out;
  };
  const auto has = [](const std::vector<std::string>& v, const char* name) {
    return std::find(v.begin(), v.end(), name) != v.end();
  };
  World w = default_world();
  w.robot.servo.no_load_speed = 6.6;
  w.robot.servo.bandwidth_hz = 8.0;
  std::vector<std::string> n = names(w);
  EXPECT_FALSE(has(n, "servo_curve"));
  EXPECT_FALSE(has(n, "servo_lag_10hz"));
  EXPECT_TRUE(has(n, "servo_lag_5hz"));
  w.robot.servo.bandwidth_hz = 4.0;
  n = names(w);
  EXPECT_FALSE(has(n, "servo_lag_5hz"));
  EXPECT_TRUE(has(n, "mujoco"));
  // Such a robot gets the ideal servo as a case instead, and the ideal one does not.
  for (const RobustnessCase& c : robustness_cases(w))
    if (c.name == "ideal_servo") {
      EXPECT_EQ(c.world.robot.servo.no_load_speed, 0.0);
      EXPECT_EQ(c.world.robot.servo.bandwidth_hz, 0.0);
    }
  EXPECT_TRUE(has(n, "ideal_servo"));
  EXPECT_FALSE(has(names(default_world()), "ideal_servo"));
}

// The ideal robot is a case only for a world with a reality gap, and has none.
TEST(Robustness, NoGapCaseOnlyForAWorldWithAGap) {
  World w = default_world();
  for (const RobustnessCase& c : robustness_cases(w)) EXPECT_NE(c.name, "no_gap");
  w.episode.sensor_noise_deg = 1.0;
  w.episode.contact_error = 0.02;
  w.episode.control_delay_samples = 1;
  const auto cases = robustness_cases(w);
  const auto it = std::find_if(cases.begin(), cases.end(), [](const RobustnessCase& c) { return c.name == "no_gap"; });
  ASSERT_NE(it, cases.end());
  EXPECT_EQ(it->world.episode.sensor_noise_deg, 0.0);
  EXPECT_EQ(it->world.episode.contact_error, 0.0);
  EXPECT_EQ(it->world.episode.control_delay_samples, 0);
  EXPECT_EQ(it->world.robot, w.robot);
}

TEST(Robustness, NominalCaseIsTheEpisodeAndNoisyCasesRunEverySeed) {
  World w = default_world();
  w.episode.seconds = 3.0;
  Genome g = reference_walking_genome();
  g.joints[0].neurons[0].sensory.push_back({SensorSource::kPitch, 0.5});  // tilt noise reaches it
  const Network net = expand(g);
  auto cases = robustness_cases(w);
  cases.resize(3);  // nominal, tilt noise 1 deg, tilt noise 3 deg
  const auto r = run_robustness(net, cases, 3);
  EpisodeRunner runner(w);
  const EpisodeResult e = runner.run(net, nullptr);
  EXPECT_EQ(r[0].episodes, 1);
  EXPECT_EQ(r[0].distance_mean, e.distance);
  EXPECT_EQ(r[0].tilt_mean, e.tilt);
  // Each case's gait measures: the nominal one's are the episode's.
  GaitMeasures gait;
  GaitMeasuresRecorder recorder(w, gait);
  EpisodeObserver* observers[] = {&recorder};
  EpisodeRunner(w).run_observed(net, nullptr, observers);
  EXPECT_EQ(r[0].stride_hz, gait.stride_hz);
  EXPECT_EQ(r[0].duty_factor, gait.duty_factor);
  EXPECT_EQ(r[0].cost_of_transport, gait.cost_of_transport);
  EXPECT_EQ(r[0].slip_share, gait.slip_share);
  EXPECT_GT(r[1].stride_hz, 0.0);
  EXPECT_EQ(r[1].episodes, 3);
  EXPECT_LE(r[1].distance_min, r[1].distance_mean);
  EXPECT_NE(r[1].distance_mean, e.distance);
}

// Rough ground gets the same roughness on unseen heightfields, one per
// episode: episode s is the plain episode on terrain seed 70001 + s - 1.
TEST(Robustness, OtherGroundWalksUnseenHeightfieldsOnlyOnRoughGround) {
  for (const RobustnessCase& c : robustness_cases(default_world())) EXPECT_NE(c.name, "other_ground");
  World w = default_world(parse_terrain("rough+slope:5", "test"));
  w.episode.seconds = 2.0;
  const auto cases = robustness_cases(w);
  const auto it = std::find_if(cases.begin(), cases.end(), [](const RobustnessCase& c) { return c.name == "other_ground"; });
  ASSERT_NE(it, cases.end());
  EXPECT_EQ(it->world.terrain, w.terrain) << "the case changes the ground per episode, not its world";
  EXPECT_EQ(it->world.robot, w.robot);
  EXPECT_FALSE(it->stochastic);
  EXPECT_EQ(it->ground_seed_first, kOtherGroundFirstSeed);
  const Network net = expand(reference_walking_genome());
  const auto r = run_robustness(net, {cases[0], *it}, 2);
  ASSERT_EQ(r.size(), 2u);
  EXPECT_EQ(r[1].episodes, 2);
  double mean = 0.0, least = 1e9;
  for (std::uint64_t seed : {kOtherGroundFirstSeed, kOtherGroundFirstSeed + 1}) {
    World other = w;
    other.terrain.rough_params.seed = seed;
    const EpisodeResult e = EpisodeRunner(other).run(net, nullptr);
    mean += e.distance / 2.0;
    least = std::min(least, e.distance);
  }
  EXPECT_DOUBLE_EQ(r[1].distance_mean, mean);
  EXPECT_EQ(r[1].distance_min, least);
  EXPECT_NE(r[1].distance_mean, r[0].distance_mean) << "other heightfields, other distances";
  // A course with a rough segment gets the case too.
  World course = default_world(parse_terrain("course:flat(2m),rough(2m)", "test"));
  bool found = false;
  for (const RobustnessCase& c : robustness_cases(course)) found = found || c.name == "other_ground";
  EXPECT_TRUE(found);
}

TEST(Robustness, CommandLine) {
  const std::string best = QUADEVO_SOURCE_DIR "/tests/data/golden/paper-flat-reduced/best.json";
  const std::string cfg = QUADEVO_SOURCE_DIR "/tests/data/golden/paper-flat-reduced/config.toml";
  const auto r = test::run_quadevo("robustness " + best + " --config " + cfg + " --seeds 2");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("\"name\":\"nominal\""), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("\"name\":\"delay_20ms\""), std::string::npos) << r.out;
  // The nominal case is the run's recorded episode (5.66 m, its best.json),
  // bit for bit: the distance best.json's meta recorded when it was evolved.
  const nlohmann::json out = nlohmann::json::parse(r.out);
  const nlohmann::json meta = nlohmann::json::parse(test::slurp(best))["meta"];
  ASSERT_EQ(out["cases"][0]["name"], "nominal");
  EXPECT_EQ(out["cases"][0]["episodes"], 1);
  EXPECT_EQ(out["cases"][0]["distance_mean"].get<double>(), meta["result"]["distance"].get<double>()) << r.out;
  EXPECT_EQ(out["cases"][0]["distance_min"].get<double>(), meta["result"]["distance"].get<double>()) << r.out;
  EXPECT_EQ(out["cases"][0]["tilt_mean"].get<double>(), meta["result"]["tilt"].get<double>()) << r.out;
  EXPECT_EQ(out["cases"][0]["fitness_mean"].get<double>(), meta["result"]["fitness"].get<double>()) << r.out;
  for (const auto& c : out["cases"]) {
    SCOPED_TRACE(c["name"].get<std::string>());
    ASSERT_TRUE(c.contains("gait"));
    for (const char* key : {"stride_hz", "duty_factor", "cost_of_transport", "slip_share"}) EXPECT_TRUE(c["gait"].contains(key)) << key;
  }
  EXPECT_GT(out["cases"][0]["gait"]["stride_hz"].get<double>(), 0.0);
  const auto md = test::run_quadevo("robustness " + best + " --config " + cfg + " --seeds 1 --markdown");
  ASSERT_EQ(md.status, 0) << md.err;
  EXPECT_NE(md.out.find("| stride (Hz) | duty factor | cost of transport | slip share |"), std::string::npos) << md.out;
  const auto bad = test::run_quadevo("robustness " + best + " --seeds 0");
  EXPECT_EQ(bad.status, 2);
  EXPECT_NE(bad.err.find("--seeds: expected an integer in 1..1000"), std::string::npos) << bad.err;
  // --cases: those, after the nominal one, with the numbers of the whole battery.
  const auto some = test::run_quadevo("robustness " + best + " --config " + cfg + " --cases servo_lag_5hz,delay_20ms");
  ASSERT_EQ(some.status, 0) << some.err;
  const nlohmann::json picked = nlohmann::json::parse(some.out);
  ASSERT_EQ(picked["cases"].size(), 3u) << some.out;
  EXPECT_EQ(picked["cases"][0], out["cases"][0]);
  EXPECT_EQ(picked["cases"][1]["name"], "delay_20ms");  // the battery's order
  EXPECT_EQ(picked["cases"][2]["name"], "servo_lag_5hz");
  for (const auto& c : out["cases"])
    if (c["name"] == "delay_20ms") EXPECT_EQ(picked["cases"][1], c);
  const auto unknown = test::run_quadevo("robustness " + best + " --config " + cfg + " --cases servo_lag_4hz");
  EXPECT_EQ(unknown.status, 2);
  EXPECT_NE(unknown.err.find("--cases: expected comma-separated case names of this world's battery (nominal, "),
            std::string::npos)
      << unknown.err;
  EXPECT_NE(unknown.err.find("got servo_lag_4hz"), std::string::npos) << unknown.err;
  const auto empty = test::run_quadevo("robustness " + best + " --config " + cfg + " --cases servo_curve,");
  EXPECT_EQ(empty.status, 2);
  EXPECT_NE(empty.err.find("got an empty name"), std::string::npos) << empty.err;
}

}  // namespace
}  // namespace quadevo
