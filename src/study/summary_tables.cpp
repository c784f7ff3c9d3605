#include "study/summary_tables.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>

#include "core/files.hpp"
#include "report/replay.hpp"
#include "report/tools.hpp"
#include "study/rank_test.hpp"

namespace quadevo::summary {

std::string num(double x) { return std::isnan(x) ? "" : format_double(x); }

double quantile(std::vector<double> v, double q) {
  v.erase(std::remove_if(v.begin(), v.end(), [](double x) { return !std::isfinite(x); }), v.end());
  if (v.empty()) return NAN;
  std::sort(v.begin(), v.end());
  const double at = q * static_cast<double>(v.size() - 1);
  const auto lo = static_cast<std::size_t>(std::floor(at));
  const std::size_t hi = std::min(lo + 1, v.size() - 1);
  return v[lo] + (at - static_cast<double>(lo)) * (v[hi] - v[lo]);
}


namespace {

// ---- statistics ------------------------------------------------------------

struct Stats {
  int n = 0;
  double mean = NAN, sd = NAN, min = NAN, max = NAN;
};
Stats stats_of(const std::vector<double>& xs) {
  Stats s;
  std::vector<double> v;
  for (double x : xs)
    if (std::isfinite(x)) v.push_back(x);
  s.n = static_cast<int>(v.size());
  if (v.empty()) return s;
  double sum = 0.0;
  for (double x : v) sum += x;
  s.mean = sum / s.n;
  double ss = 0.0;
  for (double x : v) ss += (x - s.mean) * (x - s.mean);
  s.sd = s.n > 1 ? std::sqrt(ss / (s.n - 1)) : 0.0;
  s.min = *std::min_element(v.begin(), v.end());
  s.max = *std::max_element(v.begin(), v.end());
  return s;
}

std::string fmt(const char* f, double x) { return std::isfinite(x) ? format_number(f, x) : "–"; }

// "mean ± sd [min–max]" with printf format f; "–" without data.
std::string stat_text(const Stats& s, const char* f) {
  if (s.n == 0) return "–";
  if (s.n == 1) return fmt(f, s.mean);
  return fmt(f, s.mean) + " ± " + fmt(f, s.sd) + " [" + fmt(f, s.min) + "–" + fmt(f, s.max) + "]";
}


}  // namespace

std::string markdown_table(const Table& t) {
  std::string out;
  for (std::size_t r = 0; r < t.size(); ++r) {
    out += "|";
    for (const auto& cell : t[r]) out += " " + cell + " |";
    out += "\n";
    if (r == 0) {
      out += "|";
      for (std::size_t c = 0; c < t[0].size(); ++c) out += " --- |";
      out += "\n";
    }
  }
  return out;
}

std::string html_table(const Table& t) {
  std::string out = "<table>\n";
  for (std::size_t r = 0; r < t.size(); ++r) {
    out += "<tr>";
    for (const auto& cell : t[r]) out += (r == 0 ? "<th>" : "<td>") + report::html_escape(cell) + (r == 0 ? "</th>" : "</td>");
    out += "</tr>\n";
  }
  return out + "</table>\n";
}

namespace {

std::vector<std::string> group_order(const std::vector<SummaryRow>& rows) {
  std::vector<std::string> order;
  for (const auto& r : rows)
    if (std::find(order.begin(), order.end(), r.group) == order.end()) order.push_back(r.group);
  return order;
}

std::vector<const SummaryRow*> measured_rows(const std::vector<SummaryRow>& rows, const std::string& group) {
  std::vector<const SummaryRow*> out;
  for (const auto& r : rows)
    if (r.group == group && r.generations_done >= 0) out.push_back(&r);
  return out;
}

template <class F>
Stats stat(const std::vector<const SummaryRow*>& rows, F f) {
  std::vector<double> v;
  for (const SummaryRow* r : rows) v.push_back(f(*r));
  return stats_of(v);
}

}  // namespace

Table groups_table(const std::vector<SummaryRow>& rows) {
  Table t = {{"group", "terrain", "coupling", "engine", "budget (N_ind × N_gen)", "runs finished", "best fitness",
              "distance (m)", "tilt (°)", "falls", "joints", "neurons (4 legs)", "neurons / 24", "multiply-adds / conventional",
              "oscillates open loop", "walking bests that walk in the other engine (≥ 70 % of the distance)"}};
  for (const std::string& g : group_order(rows)) {
    const auto rs = measured_rows(rows, g);
    const SummaryRow* first = nullptr;
    int total = 0, finished = 0;
    for (const auto& r : rows)
      if (r.group == g) {
        if (!first) first = &r;
        ++total;
        finished += r.status == "finished";
      }
    int falls = 0, osc = 0, walking = 0, keeps = 0;
    for (const SummaryRow* r : rs) {
      falls += r->fell;
      osc += r->open_loop_oscillates;
      walking += is_walking_gait(r->distance, r->fell, r->episode_seconds);
      keeps += keeps_walking_in_other_engine(*r);
    }
    const std::string n = std::to_string(rs.size());
    t.push_back({g, first->terrain, first->coupling, first->engine,
                 first->budget > 0 ? std::to_string(first->budget) + " episodes (" + first->algorithm + ", population " +
                                         std::to_string(first->individuals) + ")"
                                   : std::to_string(first->individuals) + " × " + std::to_string(first->generations),
                 std::to_string(finished) + " of " + std::to_string(total),
                 stat_text(stat(rs, [](const SummaryRow& r) { return r.best_fitness; }), "%.2f"),
                 stat_text(stat(rs, [](const SummaryRow& r) { return r.distance; }), "%.2f"),
                 stat_text(stat(rs, [](const SummaryRow& r) { return r.tilt; }), "%.1f"),
                 rs.empty() ? "–" : std::to_string(falls) + " of " + n,
                 stat_text(stat(rs, [](const SummaryRow& r) { return static_cast<double>(r.joints); }), "%.1f"),
                 stat_text(stat(rs, [](const SummaryRow& r) { return static_cast<double>(r.total_neurons); }), "%.1f"),
                 stat_text(stat(rs, [](const SummaryRow& r) { return r.cost_neurons; }), "%.2f"),
                 stat_text(stat(rs, [](const SummaryRow& r) { return r.cost_multiply_adds; }), "%.2f"),
                 rs.empty() ? "–" : std::to_string(osc) + " of " + n,
                 rs.empty() ? "–" : std::to_string(keeps) + " of " + std::to_string(walking)});
  }
  return t;
}

std::string opt_text(const std::optional<double>& x, const char* f) { return x ? fmt(f, *x) : "–"; }

namespace {
// "ODE: 0.42 m, fell" for a MuJoCo run's best replayed in ODE; MuJoCo's for an ODE run.
std::string other_engine_text(const SummaryRow& r) {
  const auto other = other_engine_replay(r);
  if (!other) return "–";
  return std::string(r.engine == "mujoco" ? "ODE: " : "MuJoCo: ") + fmt("%.2f m", other->first) + (other->second ? ", fell" : "");
}
}  // namespace

Table runs_table(const std::vector<SummaryRow>& rows) {
  Table t = {{"run", "status", "generations", "episodes (simulated)", "wall", "best fitness", "structure", "distance (m)",
              "tilt (°)", "fell", "phase P1–P3, P2–P4, P1–P2 (cycles)", "in the other engine"}};
  for (const auto& r : rows) {
    if (r.generations_done < 0) {
      t.push_back({r.run, r.status, "–", "–", "–", "–", "–", "–", "–", "–", "–", "–"});
      continue;
    }
    const std::string generations = r.budget > 0 ? std::to_string(r.generations_done) + " (budget " +
                                                       std::to_string(r.budget) + " episodes)"
                                                 : std::to_string(r.generations_done) + " of " + std::to_string(r.generations);
    t.push_back({r.run, r.status, generations,
                 std::to_string(r.episodes) + " (" + std::to_string(r.simulated) + ")",
                 fmt("%.0f s", r.wall_seconds), fmt("%.3f", r.best_fitness),
                 std::to_string(r.joints) + " joints, " + r.neurons_per_joint + " (" + std::to_string(r.total_neurons) + ")",
                 fmt("%.2f", r.distance), fmt("%.1f", r.tilt), r.fell ? "yes" : "no",
                 opt_text(r.phase_p1_p3, "%.2f") + ", " + opt_text(r.phase_p2_p4, "%.2f") + ", " + opt_text(r.phase_p1_p2, "%.2f"),
                 other_engine_text(r)});
  }
  return t;
}

// The paper's findings, against the rows of the groups on their terrains.
Table claims_table(const std::vector<SummaryRow>& rows) {
  Table t = {{"paper's finding", "group", "measured (mean ± sd, n)", "verdict"}};
  auto share = [](int k, std::size_t n) { return std::to_string(k) + " of " + std::to_string(n); };
  // The strict rule (docs/study.md#the-findings-table): reproduced in at least
  // 4 of 5 runs, partly in 2-3 of 5, not in 0-1; for other n the same shares.
  auto verdict = [](int k, std::size_t n) {
    if (n == 0) return std::string("not run");
    const auto k5 = 5 * static_cast<std::size_t>(k);
    if (k5 >= 4 * n) return std::string("reproduced");
    return k5 >= 2 * n ? std::string("partly reproduced") : std::string("not reproduced");
  };
  for (const std::string& g : group_order(rows)) {
    const auto rs = measured_rows(rows, g);
    // The paper's claims are about what Bacterial Programming finds.
    if (rs.empty() || rs.front()->algorithm != "bacterial") continue;
    const std::string terrain = rs.front()->terrain;
    const std::size_t n = rs.size();
    if (terrain == "flat") {
      int two = 0, two_two = 0;
      for (const SummaryRow* r : rs) {
        two += r->joints == 2;
        two_two += r->neurons_per_joint == "2;2";
      }
      t.push_back({"flat: 2 joints per leg (hip-x, knee)", g,
                   stat_text(stat(rs, [](const SummaryRow& r) { return static_cast<double>(r.joints); }), "%.2f") +
                       " joints; 2 joints in " + share(two, n),
                   verdict(two, n)});
      t.push_back({"flat: 2 + 2 neurons, 16 in all", g,
                   stat_text(stat(rs, [](const SummaryRow& r) { return static_cast<double>(r.total_neurons); }), "%.1f") +
                       " neurons; 2;2 in " + share(two_two, n),
                   verdict(two_two, n)});
      int walk = 0;
      for (const SummaryRow* r : rs) {
        walk += r->phase_p1_p3 && r->phase_p2_p4 &&
                std::min(*r->phase_p1_p3, 1 - *r->phase_p1_p3) < 0.125 && std::min(*r->phase_p2_p4, 1 - *r->phase_p2_p4) < 0.125;
      }
      t.push_back({"flat: P1 and P3 in phase, P2 and P4 nearly so (Fig. 7)", g,
                   "within 1/8 cycle in " + share(walk, n), verdict(walk, n)});
    } else if (terrain.rfind("rough", 0) == 0 && terrain.find("slope") == std::string::npos) {
      int three = 0, sixteen = 0;
      for (const SummaryRow* r : rs) {
        three += r->joints == 3;
        sixteen += r->total_neurons == 16;
      }
      t.push_back({"rough: 3 joints per leg", g,
                   stat_text(stat(rs, [](const SummaryRow& r) { return static_cast<double>(r.joints); }), "%.2f") +
                       " joints; 3 in " + share(three, n),
                   verdict(three, n)});
      t.push_back({"rough: 16 motor neurons", g,
                   stat_text(stat(rs, [](const SummaryRow& r) { return static_cast<double>(r.total_neurons); }), "%.1f") +
                       " neurons; 16 in " + share(sixteen, n),
                   verdict(sixteen, n)});
      // Fig. 9: "every leg has 0.25 phase difference": P1-P2 a quarter cycle
      // (either way round), so P1-P3 and P2-P4 half a cycle, each within 1/8.
      auto near = [](double phase, double target) {
        const double d = std::abs(phase - target);
        return std::min(d, 1 - d) < 0.125;
      };
      int quarter = 0;
      for (const SummaryRow* r : rs)
        quarter += r->phase_p1_p2 && r->phase_p1_p3 && r->phase_p2_p4 &&
                   (near(*r->phase_p1_p2, 0.25) || near(*r->phase_p1_p2, 0.75)) && near(*r->phase_p1_p3, 0.5) &&
                   near(*r->phase_p2_p4, 0.5);
      t.push_back({"rough: legs a quarter cycle apart (Fig. 9)", g,
                   stat_text(stat(rs, [](const SummaryRow& r) { return r.phase_p1_p2.value_or(std::nan("")); }), "%.2f") +
                       " cycles P1–P2; P1–P2 within 1/8 of a quarter and P1–P3, P2–P4 of a half in " + share(quarter, n),
                   verdict(quarter, n)});
    }
    // On a course the distance also counts the ground before the slope, so
    // it is not the distance up the slope: a course group gets no slope row.
    if (terrain.find("slope") != std::string::npos && terrain.rfind("course:", 0) != 0) {
      int climbs = 0;
      // A walking gait, as the optimiser comparison counts one: a creep of a
      // few cm/s (a robot settling on the slope) is not the walk of Fig. 5.
      for (const SummaryRow* r : rs) climbs += is_walking_gait(r->distance, r->fell, r->episode_seconds);
      t.push_back({"walks up the slope (Fig. 5)", g, "≥ 0.2 m/s up (2 m in 10 s) without a fall in " + share(climbs, n),
                   verdict(climbs, n)});
      // The slopes issue's bar: in ODE, the paper's engine (a MuJoCo run's
      // best as replayed there), at least 5 cm/s up without a fall.
      int climbs_in_ode = 0;
      for (const SummaryRow* r : rs) {
        const bool ode = r->engine == "ode";
        const double d = ode ? r->distance : r->ode_distance.value_or(std::nan(""));
        const bool fell = ode ? r->fell : r->ode_fell.value_or(true);
        climbs_in_ode += !fell && std::isfinite(d) && d >= 0.05 * r->episode_seconds;
      }
      t.push_back({"climbs the slope in ODE (≥ 5 cm/s)", g,
                   "≥ 5 cm/s up (0.5 m in 10 s) in ODE without a fall (a MuJoCo run's best replayed in ODE) in " +
                       share(climbs_in_ode, n),
                   verdict(climbs_in_ode, n)});
    }
    // Fig. 11 (flat and rough ground): the tilt's Poincaré map has a stable fixed point.
    if (terrain == "flat" || (terrain.rfind("rough", 0) == 0 && terrain.find("slope") == std::string::npos)) {
      int stable = 0;
      for (const SummaryRow* r : rs) stable += r->pitch_return_slope && std::abs(*r->pitch_return_slope) < 1.0;
      t.push_back({"stable tilt: the return map of the pitch maxima contracts, slope in (−1, 1) (Fig. 11)", g,
                   stat_text(stat(rs, [](const SummaryRow& r) { return r.pitch_return_slope.value_or(std::nan("")); }),
                             "%.2f") +
                       " slope; in (−1, 1) in " + share(stable, n),
                   verdict(stable, n)});
    }
    int cheap = 0;
    for (const SummaryRow* r : rs) cheap += r->cost_neurons <= 0.67 + 1e-9;
    t.push_back({"cost reduced to 67 % (16 of 24 neurons)", g,
                 stat_text(stat(rs, [](const SummaryRow& r) { return r.cost_neurons; }), "%.2f") + " of 24 neurons; " +
                     stat_text(stat(rs, [](const SummaryRow& r) { return r.cost_multiply_adds; }), "%.2f") +
                     " of the conventional multiply-adds; ≤ 67 % of the neurons in " + share(cheap, n),
                 verdict(cheap, n)});
  }
  return t;
}

namespace {

// A row the transfer tables count: a finished run with the replays. An
// unfinished run's best is not yet its answer, and issue 38's bar is about
// the bests the runs end with.
bool counts_in_transfer(const SummaryRow& r) { return r.status == "finished" && transfer_cases_kept(r).has_value(); }

}  // namespace

bool has_battery(const std::vector<SummaryRow>& rows) {
  return std::any_of(rows.begin(), rows.end(), counts_in_transfer);
}

namespace {

const std::vector<std::string> kTransferColumns = {
    "runs", "walk in their own world", "walk in the other engine", "keep walking: delay 20 ms", "servo torque −30 %",
    "friction × 0.5", "torso +25 %", "tilt noise 3°", "the other engine", "keep walking in ≥ 5 of the 6"};

// The transfer table's counts over `rs` (runs with the replays), from "runs" on.
std::vector<std::string> transfer_counts(const std::vector<const SummaryRow*>& rs) {
  const std::string n = std::to_string(rs.size());
  auto count = [&](auto&& pred) {
    int k = 0;
    for (const SummaryRow* r : rs) k += pred(*r) ? 1 : 0;
    return std::to_string(k) + " of " + n;
  };
  std::vector<std::string> row = {
      n, count([](const SummaryRow& r) { return is_walking_gait(r.distance, r.fell, r.episode_seconds); }),
      count([](const SummaryRow& r) {
        const auto other = other_engine_replay(r);
        return other && is_walking_gait(other->first, other->second, r.episode_seconds);
      })};
  for (std::size_t k = 0; k < kBatteryCases.size(); ++k)
    row.push_back(count([k](const SummaryRow& r) {
      return keeps_walking(r, *r.battery_distance[k], r.battery_fell[k].value_or(true));
    }));
  row.push_back(count([](const SummaryRow& r) { return keeps_walking_in_other_engine(r); }));
  row.push_back(count([](const SummaryRow& r) { return *transfer_cases_kept(r) >= 5; }));
  return row;
}

std::vector<const SummaryRow*> with_battery(const std::vector<const SummaryRow*>& rs) {
  std::vector<const SummaryRow*> out;
  for (const SummaryRow* r : rs)
    if (counts_in_transfer(*r)) out.push_back(r);
  return out;
}

}  // namespace

Table transfer_table(const std::vector<SummaryRow>& rows) {
  Table t = {{"group"}};
  t[0].insert(t[0].end(), kTransferColumns.begin(), kTransferColumns.end());
  for (const std::string& g : group_order(rows)) {
    const std::vector<const SummaryRow*> rs = with_battery(measured_rows(rows, g));
    if (rs.empty()) continue;
    std::vector<std::string> row = {g};
    const std::vector<std::string> counts = transfer_counts(rs);
    row.insert(row.end(), counts.begin(), counts.end());
    t.push_back(std::move(row));
  }
  return t;
}

bool has_pools(const std::vector<SummaryRow>& rows) {
  for (const auto& r : rows)
    if (!r.pool.empty() && counts_in_transfer(r)) return true;
  return false;
}

std::vector<std::string> pools_of(const std::string& pool) {
  std::vector<std::string> out;
  for (std::size_t at = 0; at < pool.size();) {
    const std::size_t end = std::min(pool.find(';', at), pool.size());
    if (end > at) out.push_back(pool.substr(at, end - at));
    at = end + 1;
  }
  return out;
}

Table transfer_pool_table(const std::vector<SummaryRow>& rows) {
  Table t = {{"pool", "groups"}};
  t[0].insert(t[0].end(), kTransferColumns.begin(), kTransferColumns.end());
  std::vector<std::string> pools;  // in the order of their first group
  for (const std::string& g : group_order(rows))
    for (const SummaryRow& r : rows)
      if (r.group == g)
        for (const std::string& p : pools_of(r.pool))
          if (std::find(pools.begin(), pools.end(), p) == pools.end()) pools.push_back(p);
  for (const std::string& p : pools) {
    std::vector<const SummaryRow*> rs;
    std::string groups;
    for (const std::string& g : group_order(rows)) {
      const std::vector<const SummaryRow*> in = with_battery(measured_rows(rows, g));
      if (in.empty()) continue;
      const std::vector<std::string> of = pools_of(in.front()->pool);
      if (std::find(of.begin(), of.end(), p) == of.end()) continue;
      groups += (groups.empty() ? "" : ", ") + g;
      rs.insert(rs.end(), in.begin(), in.end());
    }
    if (rs.empty()) continue;
    std::vector<std::string> row = {p, groups};
    const std::vector<std::string> counts = transfer_counts(rs);
    row.insert(row.end(), counts.begin(), counts.end());
    t.push_back(std::move(row));
  }
  return t;
}

bool compares_optimisers(const std::vector<SummaryRow>& rows) {
  for (const auto& r : rows)
    if (r.algorithm != rows.front().algorithm) return true;
  return false;
}

Table optimiser_table(const std::vector<SummaryRow>& rows) {
  Table t = {{"terrain", "group", "algorithm", "runs", "budget (episodes)", "best fitness: median [IQR]",
              "best fitness: mean ± sd", "distance (m)", "tilt (°)", "falls", "replayed in ODE: distance (m), falls",
              "walking gaits", "episodes to a walking gait: median [min–max]", "U against bacterial", "p (two-sided)"}};
  auto median_iqr = [](const std::vector<double>& v) {
    if (std::isnan(quantile(v, 0.5))) return std::string("–");
    return fmt("%.2f", quantile(v, 0.5)) + " [" + fmt("%.2f", quantile(v, 0.25)) + "–" + fmt("%.2f", quantile(v, 0.75)) + "]";
  };
  auto fitness_of = [](const std::vector<const SummaryRow*>& rs) {
    std::vector<double> v;
    for (const SummaryRow* r : rs) v.push_back(r->best_fitness);
    return v;
  };
  std::vector<std::string> terrains;
  for (const auto& r : rows)
    if (std::find(terrains.begin(), terrains.end(), r.terrain) == terrains.end()) terrains.push_back(r.terrain);
  for (const std::string& terrain : terrains) {
    // The reference: the one Bacterial Programming group on this terrain.
    std::vector<std::string> groups, reference;
    for (const std::string& g : group_order(rows)) {
      const SummaryRow* first = nullptr;
      for (const auto& r : rows)
        if (r.group == g) first = first ? first : &r;
      if (first->terrain != terrain) continue;
      groups.push_back(g);
      if (first->algorithm == "bacterial") reference.push_back(g);
    }
    const std::vector<double> bp = reference.size() == 1 ? fitness_of(measured_rows(rows, reference[0])) : std::vector<double>{};
    for (const std::string& g : groups) {
      const auto rs = measured_rows(rows, g);
      const SummaryRow* first = nullptr;
      for (const auto& r : rows)
        if (r.group == g) first = first ? first : &r;
      int falls = 0, walking = 0, ode_falls = 0;
      std::vector<double> to_walk;
      std::vector<const SummaryRow*> in_ode;  // the runs whose best was replayed in ODE (MuJoCo searches)
      for (const SummaryRow* r : rs) {
        if (r->ode_distance) {
          in_ode.push_back(r);
          ode_falls += r->ode_fell && *r->ode_fell;
        }
        falls += r->fell;
        walking += is_walking_gait(r->distance, r->fell, r->episode_seconds);
        if (r->episodes_to_walk) to_walk.push_back(static_cast<double>(*r->episodes_to_walk));
      }
      const std::string n = std::to_string(rs.size());
      std::string to_walk_text = "never";
      if (!to_walk.empty()) {
        to_walk_text = fmt("%.0f", quantile(to_walk, 0.5)) + " [" + fmt("%.0f", quantile(to_walk, 0.0)) + "–" +
                       fmt("%.0f", quantile(to_walk, 1.0)) + "], in " + std::to_string(to_walk.size()) + " of " + n;
      }
      std::string u_text = "–", p_text = "–";
      if (!bp.empty() && g != reference[0] && !rs.empty()) {
        const RankTest test = mann_whitney(bp, fitness_of(rs));
        u_text = fmt("%.1f", test.u_a) + " of " + std::to_string(test.n_a * test.n_b);
        p_text = fmt("%.3f", test.p) + (test.exact ? " (exact)" : " (normal)");
      }
      t.push_back({terrain, g, first->algorithm, std::to_string(rs.size()),
                   first->budget > 0 ? std::to_string(first->budget) : "none", median_iqr(fitness_of(rs)),
                   stat_text(stat(rs, [](const SummaryRow& r) { return r.best_fitness; }), "%.2f"),
                   stat_text(stat(rs, [](const SummaryRow& r) { return r.distance; }), "%.2f"),
                   stat_text(stat(rs, [](const SummaryRow& r) { return r.tilt; }), "%.1f"),
                   rs.empty() ? "–" : std::to_string(falls) + " of " + n,
                   in_ode.empty() ? "–"
                                  : stat_text(stat(in_ode, [](const SummaryRow& r) { return *r.ode_distance; }), "%.2f") +
                                        "; " + std::to_string(ode_falls) + " of " + std::to_string(in_ode.size()) + " fell",
                   rs.empty() ? "–" : std::to_string(walking) + " of " + n, rs.empty() ? "–" : to_walk_text, u_text,
                   p_text});
    }
  }
  return t;
}

// ---- figures over the seeds --------------------------------------------------


}  // namespace quadevo::summary
