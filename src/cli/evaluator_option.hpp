#pragma once
// --evaluator local|mpi, shared by evolve, study and bench (docs/distributed.md).
// A command's callback joins the MPI job first thing; a worker rank then only
// serves episodes, and the master runs the command with the MPI evaluator:
//   auto mpi = join_evaluator(o->evaluator, o->workers);
//   if (mpi && !mpi->is_master()) { status = mpi->serve(); return; }
//   run.make_evaluator = evaluator_factory(mpi.get());
#include <functional>
#include <memory>
#include <string>

#include <CLI/CLI.hpp>

#include "distributed/mpi_session.hpp"

namespace quadevo::cli {

void add_evaluator_option(CLI::App* cmd, std::string& name);

// nullptr for "local". For "mpi", the session (InputError on a bad launch, or
// when `workers_flag` > 0: the ranks, not --workers, are the workers).
std::unique_ptr<MpiSession> join_evaluator(const std::string& name, int workers_flag);

// The RunOptions::make_evaluator of a session (empty for none: local processes).
std::function<std::unique_ptr<BatchEvaluator>(const RunConfig&)> evaluator_factory(MpiSession* session);

// On the master: when mpirun ends the job with SIGTERM (a rank was lost, or
// mpirun itself got a signal), say so and how to continue (`resume_command`)
// before dying of the signal, as a killed local run would.
void explain_mpi_termination(const std::string& resume_command);

}  // namespace quadevo::cli
