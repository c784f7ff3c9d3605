#include "deploy/robustness.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/files.hpp"
#include "eval/episode.hpp"
#include "eval/gait_measures.hpp"

namespace quadevo {

namespace {

std::string num(double x) { return format_number("%g", x); }

}  // namespace

std::vector<RobustnessCase> robustness_cases(const World& nominal) {
  std::vector<RobustnessCase> out;
  const auto add = [&](const std::string& name, const std::string& what, auto&& change, bool stochastic = false) {
    RobustnessCase c{name, what, nominal, stochastic};
    change(c.world);
    out.push_back(std::move(c));
  };
  add("nominal", "the run's own world", [](World&) {});
  for (double deg : {1.0, 3.0})
    add("tilt_noise_" + num(deg) + "deg", "Gaussian noise of sigma " + num(deg) + " deg on pitch and roll",
        [deg](World& w) { w.episode.sensor_noise_deg = deg; }, true);
  for (double p : {0.02, 0.10})
    add("contact_errors_" + num(100 * p) + "pct", num(100 * p) + " % of foot contact readings flipped",
        [p](World& w) { w.episode.contact_error = p; }, true);
  for (int d : {1, 2, 4})
    add("delay_" + num(d * nominal.episode.control_dt * 1000.0) + "ms",
        "targets reach the servos " + std::to_string(d) + (d == 1 ? " control sample" : " control samples") + " late",
        [d](World& w) { w.episode.control_delay_samples = d; });
  add("payload_25pct", "torso 25 % heavier", [](World& w) { w.robot.torso_mass *= 1.25; });
  add("weak_servos", "servo torque limit 30 % lower", [](World& w) { w.robot.servo.max_torque *= 0.7; });
  add("slow_servos", "servo gain kp halved", [](World& w) { w.robot.servo.kp *= 0.5; });
  // A geared DC-motor servo (docs/robot.md#a-servo-closer-to-a-real-one), for
  // a robot file that does not model one already: the torque-speed curve at
  // the MX-64's ratio of no-load speed to speed limit (6.6 to 6.0 rad/s), and
  // first-order lags whose bandwidth no data sheet gives (round values).
  if (!(nominal.robot.servo.no_load_speed > 0.0))
    add("servo_curve",
        "torque falls linearly to 0 at " + num(1.1 * nominal.robot.servo.max_speed) +
            " rad/s (the DC-motor curve, 1.1 x the speed limit)",
        [](World& w) { w.robot.servo.no_load_speed = 1.1 * w.robot.servo.max_speed; });
  for (double hz : {10.0, 5.0})
    if (!(nominal.robot.servo.bandwidth_hz > 0.0 && nominal.robot.servo.bandwidth_hz <= hz))
      add("servo_lag_" + num(hz) + "hz", "commanded angle lags the target, first order at " + num(hz) + " Hz",
          [hz](World& w) { w.robot.servo.bandwidth_hz = hz; });
  // And the other way: a gait evolved on a servo model, on the ideal servo.
  if (nominal.robot.servo.no_load_speed > 0.0 || nominal.robot.servo.bandwidth_hz > 0.0)
    add("ideal_servo", "no torque-speed curve or lag (the ideal servo)", [](World& w) {
      w.robot.servo.no_load_speed = 0.0;
      w.robot.servo.bandwidth_hz = 0.0;
    });
  add("slippery", "ground friction halved", [](World& w) {
    w.terrain.friction *= 0.5;
    for (auto& s : w.terrain.course) s.friction *= 0.5;
  });
  if (!nominal.terrain.rough && nominal.terrain.course.empty())
    add("rough", "3 cm bumps every 15 cm (rough, seed 1) on the run's ground", [](World& w) {
      w.terrain.rough = true;
      w.terrain.rough_params = RoughSpec{};
    });
  // A rough world: the same roughness on heightfields no search saw, since
  // a real robot never walks the ground it was evolved on.
  if (has_rough_ground(nominal.terrain)) {
    RobustnessCase c{"other_ground",
                     "the same rough ground on other heightfields (terrain seed " +
                         std::to_string(kOtherGroundFirstSeed) + " + episode - 1)",
                     nominal, false};
    c.ground_seed_first = kOtherGroundFirstSeed;
    out.push_back(std::move(c));
  }
  // A world evolved under a reality gap (docs/deploy.md#robustness): the same
  // gait on the ideal robot, which it may not walk on at all.
  if (nominal.episode.sensor_noise_deg > 0.0 || nominal.episode.contact_error > 0.0 ||
      nominal.episode.control_delay_samples > 0)
    add("no_gap", "no tilt noise, contact errors or delay (the ideal robot)", [](World& w) {
      w.episode.sensor_noise_deg = 0.0;
      w.episode.contact_error = 0.0;
      w.episode.control_delay_samples = 0;
    });
  const bool ode = nominal.episode.engine == PhysicsEngine::kOde;
  add(ode ? "mujoco" : "ode", ode ? "simulated in MuJoCo instead of ODE" : "simulated in ODE instead of MuJoCo",
      [ode](World& w) { w.episode.engine = ode ? PhysicsEngine::kMuJoCo : PhysicsEngine::kOde; });
  return out;
}

std::vector<RobustnessCase> transfer_cases(const World& nominal) {
  const std::vector<RobustnessCase> all = robustness_cases(nominal);
  const std::string delay = "delay_" + num(2 * nominal.episode.control_dt * 1000.0) + "ms";
  const std::string other = nominal.episode.engine == PhysicsEngine::kOde ? "mujoco" : "ode";
  std::vector<RobustnessCase> out;
  for (const std::string& name : {delay, std::string("weak_servos"), std::string("slippery"), std::string("payload_25pct"),
                                  std::string("tilt_noise_3deg"), other})
    for (const RobustnessCase& c : all)
      if (c.name == name) out.push_back(c);
  return out;
}

std::vector<RobustnessResult> run_robustness(const Network& net, const std::vector<RobustnessCase>& cases, int seeds) {
  std::vector<RobustnessResult> out;
  for (const RobustnessCase& c : cases) {
    RobustnessResult r;
    r.name = c.name;
    r.what = c.what;
    World w = c.world;
    const int n = c.stochastic || c.ground_seed_first != 0 ? std::max(1, seeds) : 1;
    double work = 0.0, weight_distance = 0.0;  // J, N*m
    for (int s = 1; s <= n; ++s) {
      if (c.stochastic) w.episode.seed = static_cast<std::uint64_t>(s);
      if (c.ground_seed_first != 0) set_rough_seed(w.terrain, c.ground_seed_first + static_cast<std::uint64_t>(s - 1));
      EpisodeRunner runner(w);
      GaitMeasures g;
      GaitMeasuresRecorder recorder(w, g);
      EpisodeObserver* observers[] = {&recorder};
      const EpisodeResult e = runner.run_observed(net, nullptr, observers);
      r.stride_hz += g.stride_hz / n;
      r.duty_factor += g.duty_factor / n;
      r.slip_share += g.slip_share / n;
      if (std::isfinite(g.cost_of_transport)) {  // pooled: the episodes' work over m g times their distances
        work += g.energy;
        weight_distance += g.mass * kGravity * g.distance;
      }
      r.distance_mean += e.distance / n;
      r.distance_min = s == 1 ? e.distance : std::min(r.distance_min, e.distance);
      r.tilt_mean += e.tilt / n;
      r.fitness_mean += e.fitness / n;
      r.falls += e.fell;
      r.diverged += e.diverged;
      ++r.episodes;
    }
    if (weight_distance > 0.0) r.cost_of_transport = work / weight_distance;
    out.push_back(r);
  }
  return out;
}

}  // namespace quadevo
