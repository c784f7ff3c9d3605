#pragma once
// JSON text as every quadevo reader takes it: valid JSON, each key at most
// once per object (nlohmann would keep one of two silently).
#include <string>

#include <nlohmann/json.hpp>

namespace quadevo {

// Deeper JSON is refused while it is parsed: no quadevo file nests beyond 8
// levels, and copying or printing a tree 100,000 deep overflows the stack.
constexpr int kMaxJsonDepth = 64;

// Throws InputError "<file>: expected valid JSON, got ..." or
// "<file>: <path>: expected each key once per object, got a repeated key".
nlohmann::json parse_json_text(const std::string& text, const std::string& file);

}  // namespace quadevo
