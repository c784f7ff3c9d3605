#pragma once
// Walking a course set (adapt/course_set.hpp): one adaptive-controller
// episode per (course, seed), each exactly the episode of
// `quadevo adapt LIB --terrain T --seed S --seconds T` (its calibration walk
// included), run in this process or in forked worker processes (ODE's solver
// randomness is process-global, so processes, not threads), and summed up
// per course: crossings first, then distance, the order `adapt tune` ranks by.
#include <functional>
#include <string>
#include <vector>

#include "adapt/course_run.hpp"
#include "adapt/course_set.hpp"
#include "adapt/library.hpp"
#include "eval/world.hpp"

namespace quadevo {

// What one episode of a set gave (plain numbers, sent up a pipe by a worker).
struct CourseEpisodeScore {
  double distance = 0.0;     // m
  double tilt = 0.0;         // deg, eq. 9
  double fitness = 0.0;      // eq. 11
  double sim_seconds = 0.0;  // s
  double accuracy = 0.0;     // the estimator against the segment under the torso, all samples
  double mean_neurons = 0.0;
  int samples = 0;
  int switches = 0;
  bool fell = false;
  bool diverged = false;  // also: its worker process died twice on it
  bool crossed = false;   // eval/fitness.hpp's crossed_course
};

// One episode to run: a controller's settings on one episode of a set.
struct CourseJob {
  const AdaptOptions* options = nullptr;
  const CourseEpisode* episode = nullptr;
};

// Runs every job, in that order in the result. The world of an episode is
// make_world(episode) (its terrain, seed and length set); `workers` <= 1 runs
// them here, more forks that many processes (the result does not depend on it).
std::vector<CourseEpisodeScore> run_course_jobs(const std::vector<CourseJob>& jobs, const ControllerLibrary& library,
                                                const std::function<World(const CourseEpisode&)>& make_world, int workers);

// Runs every episode of set.episodes, in that order in the result. The
// world of an episode is make_world(episode) (its terrain, seed and length
// set); `workers` <= 1 runs them here, more forks that many processes.
std::vector<CourseEpisodeScore> run_course_set(const CourseSet& set, const ControllerLibrary& library,
                                               const AdaptOptions& options,
                                               const std::function<World(const CourseEpisode&)>& make_world,
                                               int workers);

struct CourseSummary {
  std::string name;
  int episodes = 0, crossed = 0, fell = 0;
  double mean_distance = 0.0, sd_distance = 0.0;  // m (sd: sample, 0 for one episode)
  double mean_switches = 0.0;
  double mean_accuracy = 0.0;
};
// Per course of the set, then the whole set (named "all") last.
std::vector<CourseSummary> summarize_course_set(const CourseSet& set, const std::vector<CourseEpisodeScore>& scores);

}  // namespace quadevo
