#include "core/json_text.hpp"

#include <set>
#include <vector>

#include "core/error.hpp"

namespace quadevo {

using nlohmann::json;

namespace {

// nlohmann keeps one value of a repeated object key silently; a genome file
// with two "weight"s is a mistake, so the parser callback rejects it.
class DuplicateKeyGuard {
 public:
  explicit DuplicateKeyGuard(const std::string& file) : file_(file) {}

  bool operator()(int depth, json::parse_event_t event, json& parsed) {
    switch (event) {
      case json::parse_event_t::object_start:
      case json::parse_event_t::array_start: {
        if (depth >= kMaxJsonDepth)
          throw_input_error(file_, path(), "at most " + std::to_string(kMaxJsonDepth) + " levels of nested arrays and objects",
                            "deeper");
        std::string label;
        if (!frames_.empty()) {
          Frame& parent = frames_.back();
          if (parent.array) {  // appended: GCC 12 warns falsely (-Wrestrict) on "[" + temporary
            label.append("[").append(std::to_string(parent.count++)).append("]");
          } else {
            label = parent.key;
          }
        }
        frames_.push_back({event == json::parse_event_t::array_start, 0, label, {}, {}});
        break;
      }
      case json::parse_event_t::object_end:
      case json::parse_event_t::array_end:
        if (!frames_.empty()) frames_.pop_back();
        break;
      case json::parse_event_t::key: {
        Frame& top = frames_.back();
        top.key = parsed.get<std::string>();
        if (!top.keys.insert(top.key).second)
          throw_input_error(file_, JsonFieldReader::child(path(), top.key), "each key once per object", "a repeated key");
        break;
      }
      case json::parse_event_t::value:
        if (!frames_.empty() && frames_.back().array) ++frames_.back().count;
        break;
    }
    return true;
  }

 private:
  struct Frame {
    bool array;
    std::size_t count;  // elements seen so far (arrays)
    std::string label;  // how the parent reaches this container
    std::string key;    // current key (objects)
    std::set<std::string> keys;
  };

  // Path of the innermost container.
  std::string path() const {
    std::string p;
    for (std::size_t i = 1; i < frames_.size(); ++i) {
      const std::string& label = frames_[i].label;
      if (!label.empty() && label.front() == '[')
        p += label;
      else
        p = JsonFieldReader::child(p, label);
    }
    return p;
  }

  std::string file_;
  std::vector<Frame> frames_;
};

}  // namespace

json parse_json_text(const std::string& text, const std::string& file) {
  try {
    return json::parse(text, DuplicateKeyGuard(file));
  } catch (const json::parse_error& e) {
    std::string what = e.what();
    // Drop nlohmann's "[json.exception.parse_error.101] " tag.
    if (const auto end = what.find("] "); !what.empty() && what.front() == '[' && end != std::string::npos)
      what = what.substr(end + 2);
    throw_input_error(file, "", "valid JSON", what + " (byte " + std::to_string(e.byte) + ")");
  } catch (const json::exception& e) {
    std::string what = e.what();
    if (const auto end = what.find("] "); !what.empty() && what.front() == '[' && end != std::string::npos)
      what = what.substr(end + 2);
    throw_input_error(file, "", "valid JSON", what);
  }
}

std::string describe_json_value(const json& v) {
  std::string kind;
  switch (v.type()) {
    case json::value_t::null: return "null";
    case json::value_t::object: return "an object";
    case json::value_t::array: return "an array";
    case json::value_t::string: kind = "string "; break;
    case json::value_t::boolean: kind = "boolean "; break;
    case json::value_t::number_integer:
    case json::value_t::number_unsigned: kind = "integer "; break;
    case json::value_t::number_float: kind = "number "; break;
    default: return "an unsupported value";
  }
  std::string text = v.dump();
  if (text.size() > 40) text = text.substr(0, 37) + "...";
  return kind + text;
}

void JsonFieldReader::fail(const std::string& path, const std::string& expected, const std::string& got) const {
  throw_input_error(file_, path.empty() ? "(root)" : path, expected, got);
}

const json& JsonFieldReader::require(const json& obj, const std::string& path, const char* key,
                                     const std::string& expected) const {
  const auto it = obj.find(key);
  if (it == obj.end()) fail(child(path, key), expected, "nothing (the key is missing)");
  return *it;
}

void JsonFieldReader::require_object(const json& v, const std::string& path) const {
  if (!v.is_object()) fail(path, "an object", describe_json_value(v));
}

void JsonFieldReader::only_keys(const json& obj, const std::string& path, std::initializer_list<const char*> known) const {
  for (const auto& item : obj.items()) {
    bool found = false;
    for (const char* k : known) found = found || item.key() == k;
    if (found) continue;
    std::string list;
    for (const char* k : known) list += (list.empty() ? "" : ", ") + std::string(k);
    fail(child(path, item.key()), "one of the keys " + list, "an unknown key");
  }
}

}  // namespace quadevo
