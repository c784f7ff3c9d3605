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

// A number for CSV (shortest round trip), "" for NaN.
std::string num(double x);

}  // namespace quadevo::summary
