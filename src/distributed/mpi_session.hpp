#pragma once
// Evaluation over MPI ranks (docs/distributed.md). Every rank runs the same
// command line; rank 0, the master, runs the algorithm and alone touches the
// run directory, and every other rank simulates the episodes the master sends
// it, one at a time, in its own process (ODE's solver state is per process).
// Results go back by batch index, so the run is the same bytes for any number
// of ranks and any order of arrival.
#include <memory>
#include <string>

#include "bp/evaluator.hpp"
#include "config/run_config.hpp"

namespace quadevo {

// True when this quadevo was built with MPI (CMake found it).
bool mpi_built_in();

class MpiSession {
 public:
  // MPI_Init, then every worker rank says hello with its version, so that a
  // node with another build is refused. Throws InputError naming `flag` when
  // the process was not started by mpirun or srun, when there is only one
  // rank, when a rank runs another build, or when built without MPI.
  explicit MpiSession(const std::string& flag);
  // The master ends the worker ranks' serve(); every rank calls MPI_Finalize.
  ~MpiSession();
  MpiSession(const MpiSession&) = delete;
  MpiSession& operator=(const MpiSession&) = delete;

  bool is_master() const;
  int worker_ranks() const;  // ranks that simulate: all but the master

  // A worker rank: simulate the master's episodes until it ends the session.
  // Returns the process exit status.
  int serve();

  // The master: an evaluator whose episodes run on the worker ranks, in the
  // world of `config` (sent to them as config TOML, robot embedded). Throws
  // InputError when there are more worker ranks than the run's largest
  // batch (bp.individuals x bp.clones): the rest would never get an episode.
  std::unique_ptr<BatchEvaluator> make_evaluator(const RunConfig& config);
  // The same check on its own, before a run directory is created.
  void check_rank_count(const RunConfig& config) const;

  struct State;  // MPI's handles, only in the .cpp

 private:
  std::unique_ptr<State> state_;
};

}  // namespace quadevo
