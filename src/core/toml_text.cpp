#include "core/toml_text.hpp"

#include <cstdio>

namespace quadevo {

std::string toml_basic_string(std::string_view s) {
  std::string out = "\"";
  for (char ch : s) {
    const auto c = static_cast<unsigned char>(ch);
    if (ch == '"' || ch == '\\') {
      out += '\\';
      out += ch;
    } else if (c < 0x20 || c == 0x7f) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\u%04x", static_cast<unsigned>(c));
      out += buf;
    } else {
      out += ch;  // UTF-8 passes as it is (the reader checked it)
    }
  }
  return out + "\"";
}

}  // namespace quadevo
