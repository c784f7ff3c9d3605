#pragma once
// Deterministic random numbers. Every stochastic operator takes an Rng&
// explicitly; streams are derived from (seed, tags...) with SplitMix64, never
// from threads or the clock, so results do not depend on who ran what.
#include <cstdint>
#include <initializer_list>

namespace quadevo {

// SplitMix64 finalizer: a bijective 64-bit mix.
constexpr std::uint64_t mix64(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

// xoshiro256** generator. Distributions are implemented here (not with
// <random>'s distributions) so the same seed gives the same numbers with any
// standard library.
class Rng {
 public:
  explicit Rng(std::uint64_t seed = 0);

  // A stream for (seed, tag0, tag1, ...), e.g. (seed, generation, individual).
  static Rng stream(std::uint64_t seed, std::initializer_list<std::uint64_t> tags);

  std::uint64_t next();
  // Uniform in [0, 1), 53 random bits.
  double uniform();
  // Uniform in [lo, hi).
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  // Uniform integer in [0, n), n > 0, without modulo bias.
  std::uint64_t below(std::uint64_t n);
  // Uniform integer in [lo, hi] (inclusive).
  int range(int lo, int hi) { return lo + static_cast<int>(below(static_cast<std::uint64_t>(hi - lo + 1))); }
  bool chance(double p) { return uniform() < p; }
  // Standard normal (Box-Muller, one of the pair; uses std::log, sqrt, cos).
  double normal();

 private:
  std::uint64_t s_[4];
};

}  // namespace quadevo
