#pragma once
// From a command's parsed options to the shared WorldFlags
// (config/world_flags.hpp): a flag counts only when it was given, so an
// unset flag leaves the configuration's value.
#include <optional>

#include <CLI/CLI.hpp>

namespace quadevo::cli {

template <class T>
std::optional<T> given(const CLI::App* cmd, const char* flag, const T& value) {
  return cmd->count(flag) ? std::optional<T>(value) : std::nullopt;
}

}  // namespace quadevo::cli
