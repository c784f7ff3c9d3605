#include "bp/evaluator.hpp"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <chrono>
#include <cmath>
#include <cstring>
#include <stdexcept>
#include <string>
#include <thread>
#include <utility>

#include "core/fd_io.hpp"
#include "genome/expand.hpp"
#include "genome/json.hpp"

namespace quadevo {

GenomeLimits widest_genome_limits() {
  GenomeLimits l;
  l.joints_min = 1;
  l.joints_max = kMaxEvolvedJoints;
  l.neurons_min = 1;
  l.neurons_max = 1 << 20;
  l.weight_min = l.sensor_min = -1e300;
  l.weight_max = l.sensor_max = 1e300;
  return l;
}

int default_worker_count() {
  const unsigned n = std::thread::hardware_concurrency();
  return n == 0 ? 1 : static_cast<int>(n);
}

namespace {

class SerialEvaluator final : public BatchEvaluator {
 public:
  SerialEvaluator(const World& world, const GenomeEpisodeFactory& factory) : episode_(make_genome_episode(world, factory)) {}
  void evaluate(const std::vector<const Genome*>& genomes, std::vector<EpisodeResult>& out) override {
    out.resize(genomes.size());
    for (std::size_t k = 0; k < genomes.size(); ++k) out[k] = episode_->run(*genomes[k]);
    episodes_ += static_cast<std::int64_t>(genomes.size());
  }
  void evaluate_bounded(const std::vector<const Genome*>& genomes, const std::vector<double>& bounds,
                        std::vector<EpisodeResult>& out) override {
    out.resize(genomes.size());
    for (std::size_t k = 0; k < genomes.size(); ++k) out[k] = episode_->run_bounded(*genomes[k], bounds[k]);
    episodes_ += static_cast<std::int64_t>(genomes.size());
  }
  int workers() const override { return 1; }

 private:
  std::unique_ptr<GenomeEpisode> episode_;
};

// Test hook: with $QUADEVO_TEST_WORKER_STOP=FIFO, the one worker that first
// creates FIFO.taken writes its pid into FIFO (the test blocks reading it)
// and stops itself (SIGSTOP) holding its job, so that a test can kill a
// worker in the middle of a batch (tests/cli/test_faults.cpp).
void stop_if_worker_test_hook() {
  static const char* const fifo = std::getenv("QUADEVO_TEST_WORKER_STOP");
  if (!fifo || !*fifo) return;
  const std::string taken = std::string(fifo) + ".taken";
  const int fd = ::open(taken.c_str(), O_CREAT | O_EXCL | O_WRONLY | O_CLOEXEC, 0644);
  if (fd < 0) return;  // another worker took it
  ::close(fd);
  const int out = ::open(fifo, O_WRONLY | O_CLOEXEC);
  if (out >= 0) {
    const std::string pid = std::to_string(::getpid()) + "\n";
    if (::write(out, pid.data(), pid.size()) < 0) {
    }
    ::close(out);
  }
  ::raise(SIGSTOP);
}

[[noreturn]] void worker_main(const World& world, const GenomeEpisodeFactory& factory, int job_fd, int result_fd) {
  ::signal(SIGINT, SIG_IGN);  // the parent decides when to stop
  ::signal(SIGTERM, SIG_DFL);
  const std::unique_ptr<GenomeEpisode> episode = make_genome_episode(world, factory);
  const GenomeLimits limits = widest_genome_limits();
  std::string text;
  for (;;) {
    double bound = 0.0;  // +inf: no bound (the whole episode)
    std::uint32_t len = 0;
    if (!read_all(job_fd, &bound, sizeof bound) || !read_all(job_fd, &len, sizeof len)) ::_exit(0);
    text.resize(len);
    if (!read_all(job_fd, text.data(), len)) ::_exit(0);
    stop_if_worker_test_hook();
    const Genome g = genome_from_text(text, "worker job", limits);
    const EpisodeResult r = std::isinf(bound) ? episode->run(g) : episode->run_bounded(g, bound);
    if (!write_all(result_fd, &r, sizeof r)) ::_exit(0);
  }
}

class ProcessEvaluator final : public BatchEvaluator {
 public:
  ProcessEvaluator(const World& world, int workers, GenomeEpisodeFactory factory)
      : world_(world), factory_(std::move(factory)) {
    workers_.resize(static_cast<std::size_t>(workers <= 0 ? default_worker_count() : workers));
    for (auto& w : workers_) spawn(w);
  }

  ~ProcessEvaluator() override {
    for (auto& w : workers_) stop(w);
  }

  int workers() const override { return static_cast<int>(workers_.size()); }

  void evaluate(const std::vector<const Genome*>& genomes, std::vector<EpisodeResult>& out) override {
    run_batch(genomes, nullptr, out);
  }
  void evaluate_bounded(const std::vector<const Genome*>& genomes, const std::vector<double>& bounds,
                        std::vector<EpisodeResult>& out) override {
    run_batch(genomes, &bounds, out);
  }

 private:
  void run_batch(const std::vector<const Genome*>& genomes, const std::vector<double>* bounds, std::vector<EpisodeResult>& out) {
    auto bound_of = [&](std::size_t k) { return bounds ? (*bounds)[k] : INFINITY; };
    out.assign(genomes.size(), EpisodeResult{});
    std::size_t next = 0, done = 0;
    const auto start = std::chrono::steady_clock::now();
    for (auto& w : workers_) {
      w.job = -1;
      w.attempts = 0;
      w.last_result = start;
    }
    std::vector<pollfd> fds(workers_.size());
    while (done < genomes.size()) {
      for (auto& w : workers_)
        if (w.job < 0 && next < genomes.size()) {
          send(w, static_cast<long>(next), *genomes[next], bound_of(next));
          ++next;
        }
      for (std::size_t k = 0; k < workers_.size(); ++k) fds[k] = {workers_[k].result_fd, POLLIN, 0};
      if (::poll(fds.data(), fds.size(), -1) < 0) {
        if (errno == EINTR) continue;
        throw std::runtime_error(std::string("evaluator: poll failed: ") + std::strerror(errno));
      }
      for (std::size_t k = 0; k < workers_.size(); ++k) {
        Worker& w = workers_[k];
        if (w.job < 0 || !(fds[k].revents & (POLLIN | POLLHUP | POLLERR))) continue;
        EpisodeResult r;
        const long job = w.job;
        if (!read_all(w.result_fd, &r, sizeof r)) {
          // The worker died inside this episode. Killed from outside (the OOM
          // killer, a user): the episode runs again in a fresh worker and
          // gives its own result. Died again: the episode itself kills a
          // worker (a physics library's abort), so it scores as a blow-up;
          // both ways the result does not depend on the accident.
          const int attempts = w.attempts;
          stop(w);
          spawn(w);
          if (attempts == 0) {
            w.attempts = 1;
            send(w, job, *genomes[static_cast<std::size_t>(job)], bound_of(static_cast<std::size_t>(job)));
            continue;
          }
          r = EpisodeResult{};
          r.diverged = true;
          r.fitness = world_.fitness.diverged_fitness;
        }
        out[static_cast<std::size_t>(job)] = r;
        w.job = -1;
        w.attempts = 0;
        w.last_result = std::chrono::steady_clock::now();
        ++done;
      }
    }
    episodes_ += static_cast<std::int64_t>(genomes.size());
    const auto end = std::chrono::steady_clock::now();
    for (const auto& w : workers_) idle_worker_seconds_ += std::chrono::duration<double>(end - w.last_result).count();
  }

  struct Worker {
    pid_t pid = -1;
    int job_fd = -1;
    int result_fd = -1;
    long job = -1;  // index of the genome it works on, -1 when idle
    int attempts = 0;  // earlier workers that died on this job
    std::chrono::steady_clock::time_point last_result;  // in the current batch
  };

  void spawn(Worker& w) {
    // Jobs go down a socket (a dead worker must show up as EPIPE, not kill
    // us with SIGPIPE, without ignoring SIGPIPE for the whole process);
    // results come back up a pipe.
    int jobs[2], results[2];
    if (::socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, jobs) != 0 || ::pipe(results) != 0)
      throw std::runtime_error(std::string("evaluator: socketpair or pipe failed: ") + std::strerror(errno));
    const pid_t pid = ::fork();
    if (pid < 0) throw std::runtime_error(std::string("evaluator: fork failed: ") + std::strerror(errno));
    if (pid == 0) {
      ::close(jobs[1]);
      ::close(results[0]);
      for (const auto& other : workers_) {  // don't hold the siblings' pipes open
        if (other.job_fd >= 0) ::close(other.job_fd);
        if (other.result_fd >= 0) ::close(other.result_fd);
      }
      worker_main(world_, factory_, jobs[0], results[1]);
    }
    ::close(jobs[0]);
    ::close(results[1]);
    w.pid = pid;
    w.job_fd = jobs[1];
    w.result_fd = results[0];
    w.job = -1;
  }

  // A job: the bound (+inf for none), the genome text's length, the text.
  void send(Worker& w, long job, const Genome& g, double bound) {
    const std::string text = genome_to_json(g).dump();
    const auto len = static_cast<std::uint32_t>(text.size());
    w.job = job;
    if (!write_all(w.job_fd, &bound, sizeof bound, true) || !write_all(w.job_fd, &len, sizeof len, true) ||
        !write_all(w.job_fd, text.data(), len, true)) {
      // The worker is gone; its result pipe reports EOF and the job is scored then.
    }
  }

  void stop(Worker& w) {
    if (w.job_fd >= 0) ::close(w.job_fd);
    if (w.result_fd >= 0) ::close(w.result_fd);
    if (w.pid > 0) {
      int status = 0;
      ::waitpid(w.pid, &status, 0);
    }
    w = Worker{};
  }

  const World& world_;
  GenomeEpisodeFactory factory_;  // called in each worker after the fork
  std::vector<Worker> workers_;
};

}  // namespace

std::unique_ptr<BatchEvaluator> make_serial_evaluator(const World& world, const GenomeEpisodeFactory& episode) {
  return std::make_unique<SerialEvaluator>(world, episode);
}

std::unique_ptr<BatchEvaluator> make_process_evaluator(const World& world, int workers, GenomeEpisodeFactory episode) {
  return std::make_unique<ProcessEvaluator>(world, workers, std::move(episode));
}

}  // namespace quadevo
