#pragma once
// One episode: the oscillator closed in a loop with the simulated robot, scored
// by eqs. (9)-(11). An EpisodeRunner is per-worker mutable state; it builds its
// engine once and resets it for every episode.
#include <memory>
#include <string>
#include <vector>

#include "cpg/network.hpp"
#include "eval/world.hpp"

namespace quadevo {

struct EpisodeResult {
  double fitness = 0.0;    // f = alpha1*tilt + alpha2*remaining (+ penalties); lower is better
  double tilt = 0.0;       // beta-bar: mean |pitch| + |roll| (deg), eq. 9
  double remaining = 0.0;  // upsilon-bar: Upsilon - mean forward speed (cm/s), eq. 10
  double distance = 0.0;   // forward displacement of the body (m)
  bool fell = false;
  bool diverged = false;
  int samples = 0;         // control samples run
  double sim_seconds = 0.0;
  // The oscillator's inner states stayed bounded (OscillatorState::bounded):
  // only such a result may stand for another genome of the same phenotype key.
  bool network_bounded = true;
};

// Optional per-sample recording for `simulate --trace` and the report.
struct Trace {
  std::vector<std::string> columns;
  std::vector<std::vector<double>> rows;
  std::string to_csv() const;
};

// Optional per-sample poses of every rigid body, for the 3D replay: frame k
// is the state at times[k], the same instants as the trace rows, plus one
// last frame at the episode's end (after the last step, or the fall).
struct BodyTrajectory {
  std::vector<BodyShape> bodies;             // shapes, in the engine's body order
  std::vector<double> times;                 // s
  std::vector<std::vector<BodyPose>> poses;  // [frame][body]
};

class Engine;

// Empty `trajectory`, take the engine's body shapes and make room for `frames`.
void begin_body_trajectory(const Engine& engine, int frames, BodyTrajectory& trajectory);
// Append the engine's current poses as the frame at time t (s).
void add_body_frame(const Engine& engine, double t, BodyTrajectory& trajectory);

class EpisodeRunner {
 public:
  explicit EpisodeRunner(const World& world);
  ~EpisodeRunner();
  EpisodeRunner(const EpisodeRunner&) = delete;
  EpisodeRunner& operator=(const EpisodeRunner&) = delete;

  // Run one episode of `net` in the world. Deterministic: the same world and
  // network give bit-identical results. Never throws on a numerical blow-up:
  // that returns diverged = true with the worst fitness.
  EpisodeResult run(const Network& net, Trace* trace = nullptr);
  // The same episode, also recording every body's pose when `bodies` is set.
  EpisodeResult run(const Network& net, Trace* trace, BodyTrajectory* bodies);

  // The engine (e.g. its ground_height() to draw the terrain).
  const Engine& engine() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace quadevo
