#pragma once
// The study summary's tables (summary.md and index.html), made from the rows
// of summary.csv alone: per group, per run, and the paper's claims checked.
#include <string>
#include <vector>

#include "study/summary.hpp"

namespace quadevo::summary {

using Table = std::vector<std::vector<std::string>>;  // first row: header

std::string markdown_table(const Table& t);
std::string html_table(const Table& t);
Table groups_table(const std::vector<SummaryRow>& rows);
Table runs_table(const std::vector<SummaryRow>& rows);
Table claims_table(const std::vector<SummaryRow>& rows);

// True when some finished run's row has the transfer cases (the study's `battery = true`).
bool has_battery(const std::vector<SummaryRow>& rows);
// Per group, of the finished runs with the transfer cases: how many bests walk
// (>= 0.2 m/s, no fall) in their own world and in the other engine, and how
// many keep walking (that, and >= 70 % of their own distance) in each of the
// six transfer cases and in at least five of them (docs/study.md#transfer).
Table transfer_table(const std::vector<SummaryRow>& rows);
// True when some finished run's row with the transfer cases has a pool (the study's group key `pool`).
bool has_pools(const std::vector<SummaryRow>& rows);
// The pools of a row's `pool`: its ';'-joined names, none for "".
std::vector<std::string> pools_of(const std::string& pool);
// The same counts per pool: every group of the pool together (one protocol
// across its terrains; a group may be in several), groups in study order.
Table transfer_pool_table(const std::vector<SummaryRow>& rows);

// True when the groups use more than one bp.algorithm: the study compares optimisers.
bool compares_optimisers(const std::vector<SummaryRow>& rows);
// Per terrain, each group's final best fitness, distance, tilt, falls and
// walking gaits, and the Mann–Whitney U test of the one bacterial group of that
// terrain against each other group (docs/optimisers.md#the-comparison).
Table optimiser_table(const std::vector<SummaryRow>& rows);

// A number for CSV (shortest round trip), "" for NaN.
std::string num(double x);

// The q-quantile of the finite values, linearly interpolated; NaN without any.
double quantile(std::vector<double> v, double q);

}  // namespace quadevo::summary
