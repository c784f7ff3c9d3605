#include "cli/evaluator_option.hpp"

#include <signal.h>
#include <unistd.h>

#include <cstdio>
#include <cstring>

#include "core/error.hpp"

namespace quadevo::cli {

void add_evaluator_option(CLI::App* cmd, std::string& name) {
  cmd->add_option("--evaluator", name,
                  "Where episodes run: local (worker processes on this machine) or mpi (the ranks of "
                  "mpirun or srun; rank 0 runs the algorithm; docs/distributed.md)")
      ->check(CLI::IsMember({"local", "mpi"}))
      ->capture_default_str();
}

std::unique_ptr<MpiSession> join_evaluator(const std::string& name, int workers_flag) {
  if (name != "mpi") return nullptr;
  if (workers_flag > 0)
    throw_input_error("--workers", "", "no --workers with --evaluator mpi (the MPI ranks are the workers: mpirun -np N)",
                      std::to_string(workers_flag));
  return std::make_unique<MpiSession>("--evaluator mpi");
}

std::function<std::unique_ptr<BatchEvaluator>(const RunConfig&)> evaluator_factory(MpiSession* session) {
  if (session == nullptr) return {};
  return [session](const RunConfig& c) { return session->make_evaluator(c); };
}

namespace {
char g_termination_message[1024];

extern "C" void on_mpi_sigterm(int sig) {
  ssize_t ignored = ::write(STDERR_FILENO, g_termination_message, std::strlen(g_termination_message));
  (void)ignored;
  ::signal(sig, SIG_DFL);
  ::raise(sig);
}
}  // namespace

void explain_mpi_termination(const std::string& resume_command) {
  std::snprintf(g_termination_message, sizeof g_termination_message,
                "\nquadevo: the MPI job was ended (a rank was lost, or mpirun was stopped); the last whole "
                "generation is saved; continue with: %s\n",
                resume_command.c_str());
  ::signal(SIGTERM, on_mpi_sigterm);
}

}  // namespace quadevo::cli
