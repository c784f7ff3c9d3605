#include "study/rank_test.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace quadevo {

namespace {

std::vector<double> finite(const std::vector<double>& v) {
  std::vector<double> out;
  for (double x : v)
    if (std::isfinite(x)) out.push_back(x);
  return out;
}

// C(n, k) as a double (exact below 2^53, enough to compare with max_splits).
double choose(int n, int k) {
  double c = 1.0;
  for (int i = 1; i <= k; ++i) c = c * (n - k + i) / i;
  return std::round(c);
}

}  // namespace

RankTest mann_whitney(const std::vector<double>& a_in, const std::vector<double>& b_in, std::int64_t max_splits) {
  const std::vector<double> a = finite(a_in), b = finite(b_in);
  RankTest t;
  t.n_a = static_cast<int>(a.size());
  t.n_b = static_cast<int>(b.size());
  if (a.empty() || b.empty()) return t;
  const int n = t.n_a + t.n_b;

  // Pooled values ascending, with twice their midrank (an integer).
  std::vector<double> pooled(a);
  pooled.insert(pooled.end(), b.begin(), b.end());
  std::vector<int> order(static_cast<std::size_t>(n));
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int i, int j) { return pooled[i] < pooled[j]; });
  std::vector<std::int64_t> rank2(static_cast<std::size_t>(n));  // 2 x midrank, ranks from 1
  double tie_term = 0.0;                                          // sum of t^3 - t over tie groups
  for (int i = 0; i < n;) {
    int j = i;
    while (j + 1 < n && pooled[order[j + 1]] == pooled[order[i]]) ++j;
    for (int k = i; k <= j; ++k) rank2[static_cast<std::size_t>(order[k])] = (i + 1) + (j + 1);
    const double size = j - i + 1;
    tie_term += size * size * size - size;
    i = j + 1;
  }

  // 2 U_a = 2 n_a n_b - (2 R_a - n_a (n_a + 1)): pairs where a is the lower.
  const std::int64_t na = t.n_a, nb = t.n_b;
  auto twice_u = [&](std::int64_t twice_rank_sum) { return 2 * na * nb - (twice_rank_sum - na * (na + 1)); };
  std::int64_t r2 = 0;
  for (int i = 0; i < t.n_a; ++i) r2 += rank2[static_cast<std::size_t>(i)];
  const std::int64_t u2 = twice_u(r2);
  t.u_a = static_cast<double>(u2) / 2.0;
  const std::int64_t centre2 = na * nb;  // 2 x (n_a n_b / 2)
  const std::int64_t observed = std::llabs(u2 - centre2);

  if (choose(n, t.n_a) <= static_cast<double>(max_splits)) {
    // Every split of the pooled values into n_a and n_b, in lexicographic order.
    std::vector<int> pick(static_cast<std::size_t>(t.n_a));
    std::iota(pick.begin(), pick.end(), 0);
    std::int64_t as_far = 0, total = 0;
    while (true) {
      std::int64_t s = 0;
      for (int i : pick) s += rank2[static_cast<std::size_t>(i)];
      ++total;
      if (std::llabs(twice_u(s) - centre2) >= observed) ++as_far;
      int k = t.n_a - 1;
      while (k >= 0 && pick[static_cast<std::size_t>(k)] == n - t.n_a + k) --k;
      if (k < 0) break;
      ++pick[static_cast<std::size_t>(k)];
      for (int m = k + 1; m < t.n_a; ++m) pick[static_cast<std::size_t>(m)] = pick[static_cast<std::size_t>(m - 1)] + 1;
    }
    t.p = static_cast<double>(as_far) / static_cast<double>(total);
    t.exact = true;
    return t;
  }

  const double nn = n;
  const double variance = static_cast<double>(na * nb) / 12.0 * ((nn + 1.0) - tie_term / (nn * (nn - 1.0)));
  if (variance <= 0.0) return t;  // every value equal: no evidence either way
  const double z = std::max(0.0, static_cast<double>(observed) / 2.0 - 0.5) / std::sqrt(variance);
  t.p = std::min(1.0, std::erfc(z / std::sqrt(2.0)));
  return t;
}

}  // namespace quadevo
