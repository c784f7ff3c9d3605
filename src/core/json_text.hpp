#pragma once
// JSON text as every quadevo reader takes it: valid JSON, each key at most
// once per object (nlohmann would keep one of two silently).
#include <initializer_list>
#include <string>

#include <nlohmann/json.hpp>

namespace quadevo {

// Deeper JSON is refused while it is parsed: no quadevo file nests beyond 8
// levels, and copying or printing a tree 100,000 deep overflows the stack.
constexpr int kMaxJsonDepth = 64;

// Throws InputError "<file>: expected valid JSON, got ..." or
// "<file>: <path>: expected each key once per object, got a repeated key".
nlohmann::json parse_json_text(const std::string& text, const std::string& file);

// A value as error messages show it: its JSON type and, when short, its text
// ("integer 3", "string \"x\"", "an object").
std::string describe_json_value(const nlohmann::json& v);

// The checks every JSON file reader shares (genome, library, checkpoint),
// each naming the file and the dotted path of the first defect:
// InputError "<file>: <path>: expected ..., got ...". The readers add their
// own typed fields on top.
class JsonFieldReader {
 public:
  explicit JsonFieldReader(std::string file) : file_(std::move(file)) {}

  [[noreturn]] void fail(const std::string& path, const std::string& expected, const std::string& got) const;
  // obj[key]; fails "nothing (the key is missing)" when it is absent.
  const nlohmann::json& require(const nlohmann::json& obj, const std::string& path, const char* key,
                                const std::string& expected) const;
  void require_object(const nlohmann::json& v, const std::string& path) const;
  // Fails on the first key of `obj` not in `known`, listing them.
  void only_keys(const nlohmann::json& obj, const std::string& path, std::initializer_list<const char*> known) const;
  // require_object, then only_keys.
  void object(const nlohmann::json& v, const std::string& path, std::initializer_list<const char*> known) const {
    require_object(v, path);
    only_keys(v, path, known);
  }

  static std::string child(const std::string& path, const std::string& key) { return path.empty() ? key : path + "." + key; }
  const std::string& file() const { return file_; }

 private:
  std::string file_;
};

}  // namespace quadevo
