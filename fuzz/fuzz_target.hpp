#pragma once
// One fuzz target per parser (issue 16, docs/reliability.md#fuzzing). Each
// feeds the bytes to the function the CLI uses; that function must return or
// throw InputError. Anything else (another exception, a crash, a sanitizer
// report, a hang) is a finding. Built by libFuzzer (-DQUADEVO_FUZZ=ON, clang)
// or, in every build, by fuzz/replay_main.cpp, which runs the committed
// regression inputs (tests/data/fuzz/) and the bad corpus as a ctest.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "core/error.hpp"

namespace quadevo::fuzz {

// The parser under test; defined by each fuzz_*.cpp.
void parse(const std::string& bytes);

// The canonical text of an accepted input must be accepted again: an
// InputError here is a finding, so it aborts.
template <class F>
void must_parse_again(F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    std::fprintf(stderr, "accepted input does not round-trip: %s\n", e.what());
    std::abort();
  }
}

}  // namespace quadevo::fuzz

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    quadevo::fuzz::parse(std::string(reinterpret_cast<const char*>(data), size));
  } catch (const quadevo::InputError&) {
    // the expected answer to bad input
  }
  return 0;
}
