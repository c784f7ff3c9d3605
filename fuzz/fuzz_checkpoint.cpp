// checkpoint.json, as `quadevo evolve --resume` reads it, for a run of 2
// bacteria and 2 generations (tests/data/bad/fixtures/tiny_run.toml).
#include "rundir/checkpoint.hpp"
#include "fuzz/fuzz_target.hpp"

void quadevo::fuzz::parse(const std::string& bytes) {
  static const RunConfig config = [] {
    RunConfig c;
    c.bp.individuals = 2;
    c.bp.generations = 2;
    return c;
  }();
  (void)checkpoint_from_text(bytes, "checkpoint.json", config);
}
