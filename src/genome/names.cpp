#include "genome/names.hpp"

#include <array>

namespace quadevo {

namespace {
constexpr std::array<const char*, 4> kRelationNames = {"same", "lateral", "front_back", "diagonal"};
constexpr std::array<const char*, kSensorSources> kSourceNames = {
    "pitch", "roll", "own_foot", "lateral_foot", "front_back_foot", "diagonal_foot"};
}  // namespace

const char* leg_relation_name(LegRelation r) {
  const auto i = static_cast<std::size_t>(r);
  return i < kRelationNames.size() ? kRelationNames[i] : "?";
}

std::optional<LegRelation> parse_leg_relation(std::string_view name) {
  for (std::size_t i = 0; i < kRelationNames.size(); ++i)
    if (name == kRelationNames[i]) return static_cast<LegRelation>(i);
  return std::nullopt;
}

const char* sensor_source_name(SensorSource s) {
  const auto i = static_cast<std::size_t>(s);
  return i < kSourceNames.size() ? kSourceNames[i] : "?";
}

std::optional<SensorSource> parse_sensor_source(std::string_view name) {
  for (std::size_t i = 0; i < kSourceNames.size(); ++i)
    if (name == kSourceNames[i]) return static_cast<SensorSource>(i);
  return std::nullopt;
}

const char* op_name(int op) {
  switch (op) {
    case 1: return "+";
    case -1: return "-";
    case 0: return "0";
    default: return "?";
  }
}

std::optional<int> parse_op(std::string_view name) {
  if (name == "+") return 1;
  if (name == "-") return -1;
  if (name == "0") return 0;
  return std::nullopt;
}

}  // namespace quadevo
