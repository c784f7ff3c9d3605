#pragma once
// TOML text quadevo writes (a run's config.toml, its embedded robot).
#include <string>
#include <string_view>

namespace quadevo {

// `s` as a TOML basic string, quotes included: quotes, backslashes and
// control characters escaped, so that whatever a reader accepted is written
// back as TOML that reads again (fuzz_robot found a raw \f that did not).
std::string toml_basic_string(std::string_view s);

}  // namespace quadevo
