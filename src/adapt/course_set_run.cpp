#include "adapt/course_set_run.hpp"

#include <poll.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <type_traits>

#include "core/fd_io.hpp"
#include "eval/fitness.hpp"

namespace quadevo {

namespace {

static_assert(std::is_trivially_copyable_v<CourseEpisodeScore>, "sent up a pipe as bytes");

CourseEpisodeScore score_episode(const CourseEpisode& ep, const ControllerLibrary& library, const AdaptOptions& options,
                                 const std::function<World(const CourseEpisode&)>& make_world) {
  const World world = make_world(ep);
  AdaptRunner runner(world, library, options);
  const AdaptResult r = runner.run();
  CourseEpisodeScore s;
  s.distance = r.episode.distance;
  s.tilt = r.episode.tilt;
  s.fitness = r.episode.fitness;
  s.sim_seconds = r.episode.sim_seconds;
  s.accuracy = r.accuracy();
  s.mean_neurons = r.mean_neurons;
  s.samples = r.episode.samples;
  s.switches = static_cast<int>(r.switches.size());
  s.fell = r.episode.fell;
  s.diverged = r.episode.diverged;
  s.crossed = is_course(world.terrain) && crossed_course(world.terrain, r.episode);
  return s;
}

struct Child {
  pid_t pid = -1;
  int fd = -1;  // its results: (std::int64_t index, CourseEpisodeScore) records
};

// Forks a process that scores the jobs `picked` (indices into `jobs`) and exits.
Child fork_child(const std::vector<CourseJob>& jobs, const std::vector<std::size_t>& picked, const ControllerLibrary& library,
                 const std::function<World(const CourseEpisode&)>& make_world, const std::vector<Child>& siblings) {
  int fds[2];
  if (::pipe(fds) != 0) throw std::runtime_error(std::string("adapt: pipe failed: ") + std::strerror(errno));
  const pid_t pid = ::fork();
  if (pid < 0) throw std::runtime_error(std::string("adapt: fork failed: ") + std::strerror(errno));
  if (pid == 0) {
    ::close(fds[0]);
    for (const Child& c : siblings)
      if (c.fd >= 0) ::close(c.fd);
    for (std::size_t i : picked) {
      const CourseEpisodeScore s = score_episode(*jobs[i].episode, library, *jobs[i].options, make_world);
      const auto index = static_cast<std::int64_t>(i);
      if (!write_all(fds[1], &index, sizeof index) || !write_all(fds[1], &s, sizeof s)) ::_exit(1);
    }
    ::_exit(0);
  }
  ::close(fds[1]);
  return {pid, fds[0]};
}

// Collects every child's records into `out` (marking `done`), then reaps them.
void collect(std::vector<Child>& children, std::vector<CourseEpisodeScore>& out, std::vector<bool>& done) {
  std::vector<pollfd> polls;
  for (;;) {
    polls.clear();
    for (const Child& c : children)
      if (c.fd >= 0) polls.push_back({c.fd, POLLIN, 0});
    if (polls.empty()) break;
    if (::poll(polls.data(), polls.size(), -1) < 0) {
      if (errno == EINTR) continue;
      throw std::runtime_error(std::string("adapt: poll failed: ") + std::strerror(errno));
    }
    for (const pollfd& p : polls) {
      if (!(p.revents & (POLLIN | POLLHUP | POLLERR))) continue;
      for (Child& c : children) {
        if (c.fd != p.fd) continue;
        std::int64_t index = -1;
        CourseEpisodeScore s;
        if (read_all(c.fd, &index, sizeof index) && read_all(c.fd, &s, sizeof s) && index >= 0 &&
            static_cast<std::size_t>(index) < out.size()) {
          out[static_cast<std::size_t>(index)] = s;
          done[static_cast<std::size_t>(index)] = true;
        } else {
          ::close(c.fd);
          c.fd = -1;
        }
      }
    }
  }
  for (Child& c : children) {
    int status = 0;
    if (c.pid > 0) ::waitpid(c.pid, &status, 0);
    c.pid = -1;
  }
}

}  // namespace

std::vector<CourseEpisodeScore> run_course_jobs(const std::vector<CourseJob>& jobs, const ControllerLibrary& library,
                                                const std::function<World(const CourseEpisode&)>& make_world, int workers) {
  std::vector<CourseEpisodeScore> out(jobs.size());
  if (workers <= 1) {
    for (std::size_t i = 0; i < jobs.size(); ++i) out[i] = score_episode(*jobs[i].episode, library, *jobs[i].options, make_world);
    return out;
  }
  std::vector<bool> done(jobs.size(), false);
  std::vector<Child> children;
  for (int k = 0; k < workers && static_cast<std::size_t>(k) < jobs.size(); ++k) {
    std::vector<std::size_t> picked;
    for (std::size_t i = static_cast<std::size_t>(k); i < jobs.size(); i += static_cast<std::size_t>(workers)) picked.push_back(i);
    children.push_back(fork_child(jobs, picked, library, make_world, children));
  }
  collect(children, out, done);
  // A worker that died left episodes unscored: each runs once more in a
  // process of its own; one that kills that one too scores as diverged.
  for (std::size_t i = 0; i < jobs.size(); ++i) {
    if (done[i]) continue;
    std::vector<Child> again{fork_child(jobs, {i}, library, make_world, {})};
    collect(again, out, done);
    if (!done[i]) {
      out[i] = CourseEpisodeScore{};
      out[i].diverged = true;
      out[i].fell = true;
    }
  }
  return out;
}

std::vector<CourseEpisodeScore> run_course_set(const CourseSet& set, const ControllerLibrary& library,
                                               const AdaptOptions& options,
                                               const std::function<World(const CourseEpisode&)>& make_world,
                                               int workers) {
  std::vector<CourseJob> jobs;
  for (const CourseEpisode& e : set.episodes) jobs.push_back({&options, &e});
  return run_course_jobs(jobs, library, make_world, workers);
}

std::vector<CourseSummary> summarize_course_set(const CourseSet& set, const std::vector<CourseEpisodeScore>& scores) {
  const std::vector<CourseEpisode>& episodes = set.episodes;
  if (episodes.size() != scores.size()) throw std::logic_error("summarize_course_set: one score per episode expected");
  std::vector<CourseSummary> out(set.courses.size() + 1);
  for (std::size_t c = 0; c < set.courses.size(); ++c) out[c].name = set.courses[c].name;
  out.back().name = "all";
  auto add = [](CourseSummary& s, const CourseEpisodeScore& e) {
    ++s.episodes;
    s.crossed += e.crossed ? 1 : 0;
    s.fell += e.fell ? 1 : 0;
    s.mean_distance += e.distance;
    s.mean_switches += e.switches;
    s.mean_accuracy += e.accuracy;
  };
  for (std::size_t i = 0; i < scores.size(); ++i) {
    add(out[static_cast<std::size_t>(episodes[i].course)], scores[i]);
    add(out.back(), scores[i]);
  }
  for (CourseSummary& s : out) {
    if (s.episodes == 0) continue;
    s.mean_distance /= s.episodes;
    s.mean_switches /= s.episodes;
    s.mean_accuracy /= s.episodes;
  }
  // The sample standard deviation of the distance, in a second pass.
  std::vector<double> squares(out.size(), 0.0);
  for (std::size_t i = 0; i < scores.size(); ++i) {
    for (std::size_t k : {static_cast<std::size_t>(episodes[i].course), out.size() - 1}) {
      const double d = scores[i].distance - out[k].mean_distance;
      squares[k] += d * d;
    }
  }
  for (std::size_t k = 0; k < out.size(); ++k)
    out[k].sd_distance = out[k].episodes > 1 ? std::sqrt(squares[k] / (out[k].episodes - 1)) : 0.0;
  return out;
}

}  // namespace quadevo
