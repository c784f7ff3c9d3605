#include "core/json_text.hpp"

#include <set>
#include <vector>

#include "core/error.hpp"

namespace quadevo {

using nlohmann::json;

namespace {

std::string child(const std::string& path, const std::string& key) { return path.empty() ? key : path + "." + key; }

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
          throw_input_error(file_, child(path(), top.key), "each key once per object", "a repeated key");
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
        p = child(p, label);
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

}  // namespace quadevo
