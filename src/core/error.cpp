#include "core/error.hpp"

namespace quadevo {

std::string input_error_message(const std::string& file, const std::string& field,
                                const std::string& expected, const std::string& got) {
  std::string msg = file.empty() ? std::string("input") : file;
  if (!field.empty()) msg += ": " + field;
  msg += ": expected " + expected;
  if (!got.empty()) msg += ", got " + got;
  return msg;
}

void throw_input_error(const std::string& file, const std::string& field,
                       const std::string& expected, const std::string& got) {
  throw InputError(input_error_message(file, field, expected, got));
}

}  // namespace quadevo
