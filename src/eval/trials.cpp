#include "eval/trials.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <sstream>

#include "core/error.hpp"
#include "core/files.hpp"
#include "core/rng.hpp"
#include "genome/expand.hpp"

namespace quadevo {

namespace {

// Stream tags: "trials" and "trial-episode" as numbers.
constexpr std::uint64_t kDrawTag = 0x747269616c73ULL;
constexpr std::uint64_t kEpisodeTag = 0x747269616c2d6570ULL;

bool parse_number(const std::string& text, double& out) {
  if (text.empty()) return false;
  char* end = nullptr;
  out = std::strtod(text.c_str(), &end);
  return end && *end == '\0' && std::isfinite(out);
}

bool parse_whole(const std::string& text, std::uint64_t& out) {
  if (text.empty() || text.find_first_not_of("0123456789") != std::string::npos || text.size() > 19) return false;
  out = std::strtoull(text.c_str(), nullptr, 10);
  return true;
}

}  // namespace

const char* to_string(TrialAggregate aggregate) { return aggregate == TrialAggregate::kWorst ? "worst" : "mean"; }

TrialAggregate parse_trial_aggregate(const std::string& text, const std::string& where) {
  if (text == "mean") return TrialAggregate::kMean;
  if (text == "worst") return TrialAggregate::kWorst;
  throw_input_error(where, "", "one of mean, worst", "\"" + text + "\"");
}

TrialWorld parse_trial_world(const std::string& spec, const std::string& where) {
  TrialWorld t;
  if (spec == "nominal") return t;
  if (spec.empty()) throw_input_error(where, "", "a trial world, e.g. \"engine=mujoco,friction=0.5\" or \"nominal\"", "\"\"");
  std::stringstream parts(spec);
  std::string part;
  while (std::getline(parts, part, ',')) {
    const auto eq = part.find('=');
    const std::string key = part.substr(0, eq), value = eq == std::string::npos ? "" : part.substr(eq + 1);
    auto fail = [&](const std::string& expected) { throw_input_error(where, key, expected, "\"" + value + "\" in \"" + spec + "\""); };
    double x = 0.0;
    auto scale = [&](double& out) {
      if (!parse_number(value, x) || x <= 0.0 || x > 100.0) fail("a scale in (0, 100]");
      out = x;
    };
    if (eq == std::string::npos) {
      throw_input_error(where, part, "KEY=VALUE with a key of engine, torso_mass, servo_torque, servo_gain, friction, delay, "
                        "tilt_noise, contact_error, terrain_seed", "\"" + part + "\" in \"" + spec + "\"");
    } else if (key == "engine") {
      t.engine = parse_engine(value, where + ": engine");
    } else if (key == "torso_mass") {
      scale(t.torso_mass);
    } else if (key == "servo_torque") {
      scale(t.servo_torque);
    } else if (key == "servo_gain") {
      scale(t.servo_gain);
    } else if (key == "friction") {
      scale(t.friction);
    } else if (key == "delay") {
      std::uint64_t n = 0;
      if (!parse_whole(value, n) || n > 100) fail("a whole number of control samples in [0, 100]");
      t.delay = static_cast<int>(n);
    } else if (key == "tilt_noise") {
      if (!parse_number(value, x) || x < 0.0 || x > 90.0) fail("a noise sigma in [0, 90] deg");
      t.tilt_noise = x;
    } else if (key == "contact_error") {
      if (!parse_number(value, x) || x < 0.0 || x > 1.0) fail("a chance in [0, 1]");
      t.contact_error = x;
    } else if (key == "terrain_seed") {
      std::uint64_t n = 0;
      if (!parse_whole(value, n)) fail("a whole number >= 0");
      t.terrain_seed = n;
    } else {
      throw_input_error(where, key, "one of engine, torso_mass, servo_torque, servo_gain, friction, delay, tilt_noise, "
                        "contact_error, terrain_seed", "\"" + key + "\" in \"" + spec + "\"");
    }
  }
  return t;
}

std::string to_string(const TrialWorld& t) {
  std::string s;
  auto add = [&](const std::string& part) { s += (s.empty() ? "" : ",") + part; };
  if (t.engine) add(std::string("engine=") + to_string(*t.engine));
  if (t.torso_mass != 1.0) add("torso_mass=" + format_double(t.torso_mass));
  if (t.servo_torque != 1.0) add("servo_torque=" + format_double(t.servo_torque));
  if (t.servo_gain != 1.0) add("servo_gain=" + format_double(t.servo_gain));
  if (t.friction != 1.0) add("friction=" + format_double(t.friction));
  if (t.delay != 0) add("delay=" + std::to_string(t.delay));
  if (t.tilt_noise != 0.0) add("tilt_noise=" + format_double(t.tilt_noise));
  if (t.contact_error != 0.0) add("contact_error=" + format_double(t.contact_error));
  if (t.terrain_seed) add("terrain_seed=" + std::to_string(*t.terrain_seed));
  return s.empty() ? "nominal" : s;
}

std::uint64_t trial_episode_seed(std::uint64_t run_seed, int index) {
  return Rng::stream(run_seed, {kEpisodeTag, static_cast<std::uint64_t>(index)}).next();
}

std::vector<TrialWorld> trial_worlds(const TrialsParams& p, std::uint64_t run_seed, const std::string& where) {
  std::vector<TrialWorld> out;
  for (std::size_t i = 0; i < p.worlds.size(); ++i)
    out.push_back(parse_trial_world(p.worlds[i], where + ": trials.worlds[" + std::to_string(i) + "]"));
  std::vector<PhysicsEngine> engines;
  for (std::size_t i = 0; i < p.engines.size(); ++i)
    engines.push_back(parse_engine(p.engines[i], where + ": trials.engines[" + std::to_string(i) + "]"));
  std::vector<std::uint64_t> seeds;
  for (std::size_t i = 0; i < p.terrain_seeds.size(); ++i) {
    std::uint64_t n = 0;
    if (!parse_whole(p.terrain_seeds[i], n))
      throw_input_error(where, "trials.terrain_seeds[" + std::to_string(i) + "]", "a whole number >= 0 (as a string)",
                        "\"" + p.terrain_seeds[i] + "\"");
    seeds.push_back(n);
  }
  for (int k = 0; k < p.count; ++k) {
    // Every range is drawn, in this order, whether it is wide or not: a
    // range changed later does not shift the others' draws.
    Rng r = Rng::stream(run_seed, {kDrawTag, static_cast<std::uint64_t>(k)});
    TrialWorld t;
    t.torso_mass = r.uniform(p.torso_mass.min, p.torso_mass.max);
    t.servo_torque = r.uniform(p.servo_torque.min, p.servo_torque.max);
    t.servo_gain = r.uniform(p.servo_gain.min, p.servo_gain.max);
    t.friction = r.uniform(p.friction.min, p.friction.max);
    t.delay = r.range(p.delay_min, p.delay_max);
    t.tilt_noise = r.uniform(p.tilt_noise.min, p.tilt_noise.max);
    t.contact_error = r.uniform(p.contact_error.min, p.contact_error.max);
    if (!engines.empty()) t.engine = engines[static_cast<std::size_t>(k) % engines.size()];
    if (!seeds.empty()) t.terrain_seed = seeds[static_cast<std::size_t>(k) % seeds.size()];
    out.push_back(t);
  }
  return out;
}

World apply_trial(const World& base, const TrialWorld& t, std::uint64_t episode_seed) {
  World w = base;
  if (t.engine) w.episode.engine = *t.engine;
  w.robot.torso_mass *= t.torso_mass;
  w.robot.servo.max_torque *= t.servo_torque;
  w.robot.servo.kp *= t.servo_gain;
  w.terrain.friction *= t.friction;
  for (CourseSegment& s : w.terrain.course) s.friction *= t.friction;
  w.episode.control_delay_samples += t.delay;
  w.episode.sensor_noise_deg += t.tilt_noise;
  w.episode.contact_error = std::min(1.0, w.episode.contact_error + t.contact_error);
  if (t.terrain_seed) set_rough_seed(w.terrain, *t.terrain_seed);
  w.episode.seed = episode_seed;
  return w;
}

TrialSet make_trial_set(const World& base, const TrialsParams& params, std::uint64_t run_seed, const std::string& where) {
  TrialSet set;
  set.specs = trial_worlds(params, run_seed, where);
  set.aggregate = params.aggregate;
  set.racing = params.racing;
  for (std::size_t i = 0; i < set.specs.size(); ++i) {
    set.worlds.push_back(apply_trial(base, set.specs[i], trial_episode_seed(run_seed, static_cast<int>(i))));
    validate_world(set.worlds.back(), where + ": trial " + std::to_string(i) + " (" + to_string(set.specs[i]) + ")");
  }
  for (const PhysicsEngine first : {PhysicsEngine::kMuJoCo, PhysicsEngine::kOde})
    for (std::size_t i = 0; i < set.worlds.size(); ++i)
      if (set.worlds[i].episode.engine == first) set.order.push_back(static_cast<int>(i));
  return set;
}

EpisodeResult aggregate_trials(std::span<const EpisodeResult> trials, TrialAggregate aggregate) {
  if (trials.empty()) return EpisodeResult{};
  if (aggregate == TrialAggregate::kWorst) {
    // The largest f; the first of equals, so that the choice is the same in any order.
    const EpisodeResult* worst = &trials.front();
    for (const EpisodeResult& r : trials)
      if (r.fitness > worst->fitness || std::isnan(r.fitness)) worst = &r;
    EpisodeResult out = *worst;
    out.samples = 0;
    out.sim_seconds = 0.0;
    for (const EpisodeResult& r : trials) {
      out.network_bounded = out.network_bounded && r.network_bounded;
      out.samples += r.samples;
      out.sim_seconds += r.sim_seconds;
    }
    return out;
  }
  EpisodeResult out;
  const double n = static_cast<double>(trials.size());
  for (const EpisodeResult& r : trials) {
    out.fitness += r.fitness / n;
    out.tilt += r.tilt / n;
    out.remaining += r.remaining / n;
    out.distance += r.distance / n;
    out.fell = out.fell || r.fell;
    out.diverged = out.diverged || r.diverged;
    out.samples += r.samples;
    out.sim_seconds += r.sim_seconds;
    out.network_bounded = out.network_bounded && r.network_bounded;
  }
  return out;
}

TrialsEpisode::TrialsEpisode(TrialSet set)
    : set_(std::move(set)), results_(set_.worlds.size()), ran_(set_.worlds.size()) {
  // set_.worlds never changes size again: each runner keeps its world's address.
  for (const World& w : set_.worlds) runners_.push_back(std::make_unique<EpisodeRunner>(w));
}

TrialsEpisode::~TrialsEpisode() = default;

std::vector<EpisodeResult> TrialsEpisode::run_each(const Genome& genome) {
  const Network net = expand(genome);
  for (const int i : set_.order) results_[static_cast<std::size_t>(i)] = runners_[static_cast<std::size_t>(i)]->run(net);
  return results_;
}

EpisodeResult TrialsEpisode::run(const Genome& genome) {
  run_each(genome);
  return aggregate_trials(results_, set_.aggregate);
}

EpisodeResult TrialsEpisode::run_bounded(const Genome& genome, double bound) {
  if (set_.aggregate != TrialAggregate::kWorst || !set_.racing) return run(genome);
  const Network net = expand(genome);
  std::size_t done = 0;
  for (const int i : set_.order) {
    const EpisodeResult& r = results_[static_cast<std::size_t>(i)] = runners_[static_cast<std::size_t>(i)]->run(net);
    ran_[done++] = r;
    // NaN ranks as the worst (bp/bacterial.cpp's better()): it cannot beat the bound either.
    if (done < set_.order.size() && (r.fitness >= bound || std::isnan(r.fitness))) {
      EpisodeResult out = aggregate_trials(std::span<const EpisodeResult>(ran_.data(), done), set_.aggregate);
      out.raced = true;
      return out;
    }
  }
  return aggregate_trials(results_, set_.aggregate);  // every trial ran: the exact score, as run() gives it
}

GenomeEpisodeFactory trials_episode_factory(TrialSet set) {
  return [set = std::move(set)](const World&) { return std::make_unique<TrialsEpisode>(set); };
}

}  // namespace quadevo
