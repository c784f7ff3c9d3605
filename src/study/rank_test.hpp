#pragma once
// The Mann–Whitney U test between two samples of final fitness (lower is
// better), as the optimiser comparison reports it (docs/optimisers.md).
#include <cstdint>
#include <vector>

namespace quadevo {

struct RankTest {
  int n_a = 0, n_b = 0;  // finite values used
  // Pairs (a_i, b_j) in which a is better (lower), ties counted 1/2: from 0
  // (b always better) to n_a * n_b (a always better).
  double u_a = 0.0;
  double p = 1.0;        // two-sided; 1 when either sample is empty
  bool exact = false;    // p from every split of the pooled values, else the normal approximation
};

// Two-sided p: the share of the splits of the pooled values into n_a and n_b
// whose U lies as far from n_a n_b / 2 as u_a or further (exact, ties
// included), when there are at most `max_splits` of them; otherwise the
// normal approximation with the tie and continuity corrections.
// Non-finite values are left out.
RankTest mann_whitney(const std::vector<double>& a, const std::vector<double>& b,
                      std::int64_t max_splits = 1'000'000);

}  // namespace quadevo
