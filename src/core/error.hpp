#pragma once
// Errors that the CLI turns into exit statuses.
#include <stdexcept>
#include <string>

namespace quadevo {

// Bad input from the user: a file, a field or a flag that is not what was
// expected. The CLI prints what() to stderr and exits with status 2.
// Compose messages as "<file>: <field>: expected <what>, got <value>".
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Build an InputError message of the house form.
std::string input_error_message(const std::string& file, const std::string& field,
                                const std::string& expected, const std::string& got = "");

[[noreturn]] void throw_input_error(const std::string& file, const std::string& field,
                                    const std::string& expected, const std::string& got = "");

}  // namespace quadevo
