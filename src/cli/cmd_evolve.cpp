// `quadevo evolve (--config FILE | --preset NAME) --out DIR [--workers N]
//  [--seed S] [--terrain SPEC]` and `quadevo evolve --resume DIR`.
#include <unistd.h>

#include <atomic>
#include <csignal>
#include <cstdio>
#include <iostream>
#include <memory>
#include <string>

#include "config/run_config.hpp"
#include "adapt/entry_episode.hpp"
#include "bp/run.hpp"
#include "cli/commands.hpp"
#include "cli/evaluator_option.hpp"
#include "core/output_error.hpp"
#include "core/error.hpp"

namespace quadevo::cli {

namespace {

std::atomic<bool> g_stop{false};
extern "C" void on_sigint(int) { g_stop.store(true); }

struct EvolveOptions {
  std::string config_file, preset, out, resume, terrain;
  std::string evaluator = "local";
  int workers = 0;
  std::uint64_t seed = 0;
  bool seed_given = false;
};

std::string clock_text(double seconds) {
  const long s = seconds < 0 ? 0 : static_cast<long>(seconds + 0.5);
  char buf[32];
  std::snprintf(buf, sizeof buf, "%ld:%02ld:%02ld", s / 3600, (s / 60) % 60, s % 60);
  return buf;
}

// On a terminal one line is redrawn as a bar; on a pipe one line per generation.
void print_progress(const GenerationReport& r, bool tty) {
  const double done = fraction_done(r);
  const double rate = r.wall_seconds > 0 ? static_cast<double>(r.total_evaluations) / r.wall_seconds : 0.0;
  const double left = r.generation > 0 ? r.wall_seconds * (1.0 - done) / done : 0.0;
  char line[256];
  std::snprintf(line, sizeof line, "%s  best %.4f  (%d joints, %s neurons)  %.1f eval/s  left %s",
                progress_text(r).c_str(), r.best_fitness, r.best_joints, r.best_neurons_per_joint.c_str(), rate,
                r.generation > 0 ? clock_text(left).c_str() : "?");
  if (tty) {
    const int width = 24;
    const int filled = static_cast<int>(done * width);
    std::string bar(static_cast<std::size_t>(filled), '#');
    bar.resize(width, '.');
    std::fprintf(stderr, "\r[%s] %s\033[K", bar.c_str(), line);
    if (done >= 1.0) std::fputc('\n', stderr);
  } else {
    std::fprintf(stderr, "%s\n", line);
  }
  std::fflush(stderr);
}

}  // namespace

void add_evolve_command(CLI::App& app, int& status) {
  auto o = std::make_shared<EvolveOptions>();
  CLI::App* cmd = app.add_subcommand("evolve", "Evolve a gait with Bacterial Programming (the main job)");
  auto* config_opt = cmd->add_option("--config", o->config_file, "Run configuration TOML (docs/config.md)");
  auto* preset_opt = cmd->add_option("--preset", o->preset,
                                     "Built-in configuration: paper-flat, paper-rough, paper-slope-5, paper-slope-14, "
                                     "paper-slope-20, quick");
  auto* out_opt = cmd->add_option("--out", o->out, "Run directory to create");
  auto* resume_opt = cmd->add_option("--resume", o->resume, "Continue the run in this directory");
  cmd->add_option("--workers", o->workers, "Worker processes (default: one per core)")->check(CLI::Range(1, 1024));
  add_evaluator_option(cmd, o->evaluator);
  auto* seed_opt = cmd->add_option("--seed", o->seed, "Master random seed (overrides the config)");
  auto* terrain_opt = cmd->add_option("--terrain", o->terrain, "Terrain spec (overrides the config), e.g. rough+slope:14");
  config_opt->excludes(preset_opt);
  resume_opt->excludes(config_opt)->excludes(preset_opt)->excludes(out_opt)->excludes(seed_opt)->excludes(terrain_opt);
  cmd->callback([o, &status, seed_opt] {
    const std::unique_ptr<MpiSession> mpi = join_evaluator(o->evaluator, o->workers);
    if (mpi && !mpi->is_master()) {
      status = mpi->serve();
      return;
    }
    RunOptions run;
    run.make_evaluator = evaluator_factory(mpi.get());
    run.make_episode = [](const RunConfig& c) { return episode_factory(c, "config"); };
    if (mpi) explain_mpi_termination("quadevo evolve --resume " + (o->resume.empty() ? o->out : o->resume) +
                                     " (add --evaluator mpi under mpirun)");
    run.stop = &g_stop;
    const bool tty = ::isatty(STDERR_FILENO) != 0;
    run.on_generation = [tty](const GenerationReport& r) { print_progress(r, tty); };
    if (tty) {
      // Inside a long generation, keep the line alive with the episode count.
      run.on_batch = [](int generation, std::int64_t in_generation, std::int64_t total, double wall) {
        std::fprintf(stderr, "\r  generation %d: %lld episodes so far  %.1f eval/s\033[K", generation,
                     static_cast<long long>(in_generation), wall > 0 ? static_cast<double>(total) / wall : 0.0);
        std::fflush(stderr);
      };
    }
    std::signal(SIGINT, on_sigint);

    RunOutcome outcome = RunOutcome::kFinished;
    std::string dir;
    try {
    if (!o->resume.empty()) {
      dir = o->resume;
      run.dir = dir;
      outcome = resume_run(run, o->workers);
    } else {
      if (o->out.empty()) throw_input_error("--out", "", "a run directory (quadevo evolve --preset quick --out DIR)");
      if (o->config_file.empty() && o->preset.empty())
        throw_input_error("evolve", "--config/--preset", "a configuration file or a preset name");
      RunConfig config = o->config_file.empty() ? preset_config(o->preset) : load_config_file(o->config_file);
      if (*seed_opt) config.seed = o->seed;
      if (o->workers > 0) config.workers = o->workers;
      if (!o->terrain.empty()) {
        config.terrain = o->terrain;
        resolve_robot_and_terrain(config, "--terrain");
      }
      if (mpi) mpi->check_rank_count(config);  // before the run directory exists
      dir = o->out;
      run.dir = dir;
      outcome = start_run(config, run);
    }
    } catch (const OutputError& e) {
      // A full disk or an unwritable directory: what was in place stays.
      if (dir.empty() || !is_run_directory(dir)) throw;
      throw OutputError(std::string(e.what()) + "\n  the last whole generation is kept in " + dir +
                        "; once it can be written again, continue with: quadevo evolve --resume " + dir);
    }
    if (outcome == RunOutcome::kInterrupted) {
      std::fprintf(stderr, "\ninterrupted: the last whole generation is saved in %s\n"
                   "continue with: quadevo evolve --resume %s\n", dir.c_str(), dir.c_str());
      status = 130;
      return;
    }
    std::fprintf(stderr, "done: best genome in %s/best.json (replay: quadevo simulate %s/best.json --config %s/config.toml)\n",
                 dir.c_str(), dir.c_str(), dir.c_str());
    status = 0;
  });
}

}  // namespace quadevo::cli
