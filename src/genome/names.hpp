#pragma once
// The spelling of genome enums in files and messages (docs/formats.md).
#include <optional>
#include <string_view>

#include "genome/genome.hpp"

namespace quadevo {

// "same", "lateral", "front_back", "diagonal"; "?" for a value out of range.
const char* leg_relation_name(LegRelation r);
std::optional<LegRelation> parse_leg_relation(std::string_view name);

// "pitch", "roll", "own_foot", "lateral_foot", "front_back_foot", "diagonal_foot".
const char* sensor_source_name(SensorSource s);
std::optional<SensorSource> parse_sensor_source(std::string_view name);

// Joint operator J: "+" (+1), "-" (-1), "0" (0); "?" for any other value.
const char* op_name(int op);
std::optional<int> parse_op(std::string_view name);

}  // namespace quadevo
