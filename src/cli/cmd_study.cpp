// `quadevo study STUDY.toml --out DIR [--workers N]`, `quadevo study --resume DIR`
// `quadevo study summarize DIR` and `quadevo study status DIR [--json]` (docs/study.md).
#include <unistd.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <csignal>
#include <cstdio>
#include <map>
#include <memory>
#include <string>

#include <nlohmann/json.hpp>

#include "cli/commands.hpp"
#include "cli/evaluator_option.hpp"
#include "core/error.hpp"
#include "study/study.hpp"
#include "study/summary.hpp"

namespace quadevo::cli {

namespace {

std::atomic<bool> g_study_stop{false};
extern "C" void on_study_sigint(int) { g_study_stop.store(true); }

struct StudyCliOptions {
  std::string file, out, resume, summarize_dir, status_dir;
  bool status_json = false;
  std::string evaluator = "local";
  int workers = 0;
};

std::string hms(double seconds) {
  const long s = seconds < 0 ? 0 : static_cast<long>(seconds + 0.5);
  char buf[32];
  std::snprintf(buf, sizeof buf, "%ld:%02ld:%02ld", s / 3600, (s / 60) % 60, s % 60);
  return buf;
}

void print_progress(const StudyProgress& p) {
  if (p.current.empty()) {
    std::fprintf(stderr, "study: %d of %d runs done\n", p.runs_done, p.runs);
  } else {
    const GenerationReport& g = p.generation;
    std::fprintf(stderr, "study: %d of %d runs done | %s %s best %.4f (%d joints, %s) | left %s\n", p.runs_done,
                 p.runs, p.current.c_str(), progress_text(g).c_str(), g.best_fitness, g.best_joints,
                 g.best_neurons_per_joint.c_str(), p.seconds_left >= 0 ? hms(p.seconds_left).c_str() : "?");
  }
  std::fflush(stderr);
}

std::string hours(double seconds) {
  char buf[48];
  if (seconds < 3600) std::snprintf(buf, sizeof buf, "%.0f min", seconds / 60);
  else std::snprintf(buf, sizeof buf, "%.1f h", seconds / 3600);
  return buf;
}

void print_status(const StudyStatus& s, const std::string& dir) {
  std::printf("study %s (%s): %d of %zu runs finished\n", s.name.c_str(), dir.c_str(), s.finished, s.cells.size());
  // Per group, in the order the groups first run: finished, unfinished, not started.
  std::vector<std::string> order;
  std::map<std::string, std::array<int, 3>> counts;
  for (const StudyCellStatus& c : s.cells) {
    if (!counts.count(c.group)) order.push_back(c.group);
    auto& n = counts[c.group];
    ++n[c.state == "finished" ? 0 : c.state == "unfinished" ? 1 : 2];
  }
  std::size_t width = 5;
  for (const std::string& g : order) width = std::max(width, g.size());
  std::printf("  %-*s  finished  unfinished  not started\n", static_cast<int>(width), "group");
  for (const std::string& g : order)
    std::printf("  %-*s  %8d  %10d  %11d\n", static_cast<int>(width), g.c_str(), counts[g][0], counts[g][1], counts[g][2]);
  for (const StudyCellStatus& c : s.cells)
    if (c.state == "unfinished")
      std::printf("unfinished: %s at %s, %.0f s so far (it resumes from its checkpoint)\n", c.name.c_str(),
                  c.progress.empty() ? "its start" : c.progress.c_str(), c.wall_seconds);
  for (const StudyCellStatus& c : s.cells)
    if (c.state == "not started") {
      std::printf("next: %s\n", c.name.c_str());
      break;
    }
  if (s.finished == static_cast<int>(s.cells.size()))
    std::printf("every run is finished; tables: quadevo study summarize %s\n", dir.c_str());
  else if (s.seconds_left < 0)
    std::printf("time left: unknown until a run has finished or written a generation\n");
  else
    std::printf("time left: about %s on this machine (each run not started: the median wall time of its group's "
                "finished runs, else of all; each unfinished run: its pace so far)\n", hours(s.seconds_left).c_str());
}

}  // namespace

void add_study_command(CLI::App& app, int& status) {
  auto o = std::make_shared<StudyCliOptions>();
  CLI::App* cmd = app.add_subcommand(
      "study", "Run a grid of evolutions (groups x seeds) into one directory, or summarize one (docs/study.md)");
  cmd->add_option("file", o->file, "Study file (TOML), e.g. studies/paper.toml");
  auto* out_opt = cmd->add_option("--out", o->out, "Study directory to create");
  auto* resume_opt = cmd->add_option("--resume", o->resume, "Continue the study in this directory");
  cmd->add_option("--workers", o->workers, "Worker processes per run (default: the study's, else one per core)")
      ->check(CLI::Range(1, 1024));
  add_evaluator_option(cmd, o->evaluator);
  resume_opt->excludes(out_opt);
  CLI::App* summarize = cmd->add_subcommand(
      "summarize", "Write DIR/summary.csv (one row per run, from its files and a replay of its best genome), "
                   "DIR/summary.md and DIR/index.html");
  summarize->add_option("dir", o->summarize_dir, "Study directory")->required();
  summarize->callback([o, &status] {
    write_study_summary(o->summarize_dir);
    std::fprintf(stderr, "wrote %s/summary.csv, summary.md and index.html\n", o->summarize_dir.c_str());
    status = 0;
  });
  CLI::App* status_cmd = cmd->add_subcommand(
      "status", "Where a study stands, from its directory: runs finished, unfinished and not started per group, "
                "and the time left (a study may be running meanwhile)");
  status_cmd->add_option("dir", o->status_dir, "Study directory")->required();
  status_cmd->add_flag("--json", o->status_json, "One JSON object: study, dir, runs, finished, seconds_left, cells");
  status_cmd->callback([o, &status] {
    const StudyStatus s = study_status(o->status_dir);
    if (o->status_json) std::printf("%s\n", study_status_json(s, o->status_dir).dump(1).c_str());
    else print_status(s, o->status_dir);
    status = 0;
  });
  cmd->callback([o, &status, cmd, summarize, status_cmd] {
    if (summarize->parsed() || status_cmd->parsed()) return;
    const std::unique_ptr<MpiSession> mpi = join_evaluator(o->evaluator, o->workers);
    if (mpi && !mpi->is_master()) {
      status = mpi->serve();
      return;
    }
    StudyOptions opts;
    opts.make_evaluator = evaluator_factory(mpi.get());
    if (mpi) explain_mpi_termination("quadevo study --resume " + (o->resume.empty() ? o->out : o->resume) +
                                     " (add --evaluator mpi under mpirun)");
    opts.workers = o->workers;
    opts.stop = &g_study_stop;
    opts.on_progress = print_progress;
    std::signal(SIGINT, on_study_sigint);
    RunOutcome outcome;
    std::string dir;
    if (!o->resume.empty()) {
      if (!o->file.empty()) throw_input_error("study", o->file, "no study file with --resume (DIR/study.toml is used)");
      dir = o->resume;
      opts.dir = dir;
      outcome = resume_study(opts);
    } else {
      if (o->file.empty()) throw_input_error("study", "STUDY.toml", "a study file (quadevo study STUDY.toml --out DIR)");
      if (o->out.empty()) throw_input_error("--out", "", "a study directory (quadevo study STUDY.toml --out DIR)");
      dir = o->out;
      opts.dir = dir;
      outcome = start_study(o->file, opts);
    }
    if (outcome == RunOutcome::kInterrupted) {
      std::fprintf(stderr, "\ninterrupted: every run's last whole generation is saved in %s\n"
                   "continue with: quadevo study --resume %s\n", dir.c_str(), dir.c_str());
      status = 130;
      return;
    }
    std::fprintf(stderr, "done: every run is in %s/runs/; tables: quadevo study summarize %s\n", dir.c_str(), dir.c_str());
    status = 0;
    (void)cmd;
  });
}

}  // namespace quadevo::cli
