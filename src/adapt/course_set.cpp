#include "adapt/course_set.hpp"

#include <cmath>
#include <filesystem>
#include <set>

#include <toml++/toml.h>

#include "core/error.hpp"
#include "core/files.hpp"
#include "core/toml_fields.hpp"
#include "sim/terrain.hpp"

namespace quadevo {

namespace {

// `seeds = [1, 2, 3]` or `seeds = { first = 20001, count = 40 }`.
std::vector<std::uint64_t> read_seeds(const toml::node& n, const std::string& file, const std::string& field) {
  const char* expected = "a non-empty array of distinct non-negative integers, or { first = S, count = N }";
  std::vector<std::uint64_t> seeds;
  if (const toml::table* t = n.as_table()) {
    check_toml_keys(*t, {"first", "count"}, file, field + ".");
    const auto first = t->get("first") ? t->get("first")->value<std::int64_t>() : std::nullopt;
    const auto count = t->get("count") ? t->get("count")->value<std::int64_t>() : std::nullopt;
    if (!first || *first < 0) throw_input_error(file, field + ".first", "a non-negative integer", t->get("first") ? describe_toml_node(*t->get("first")) : "none");
    if (!count || *count < 1 || *count > 100000)
      throw_input_error(file, field + ".count", "an integer in [1, 100000]", t->get("count") ? describe_toml_node(*t->get("count")) : "none");
    for (std::int64_t i = 0; i < *count; ++i) seeds.push_back(static_cast<std::uint64_t>(*first + i));
    return seeds;
  }
  if (!n.is_array() || n.as_array()->empty()) throw_input_error(file, field, expected, describe_toml_node(n));
  std::set<std::uint64_t> seen;
  for (const toml::node& e : *n.as_array()) {
    if (!e.is_integer() || *e.value<std::int64_t>() < 0) throw_input_error(file, field, expected, "an element " + describe_toml_node(e));
    const auto s = static_cast<std::uint64_t>(*e.value<std::int64_t>());
    if (!seen.insert(s).second) throw_input_error(file, field, expected, "seed " + std::to_string(s) + " twice");
    seeds.push_back(s);
  }
  return seeds;
}

// One set's keys, from the top level or a [NAME] table.
CourseSet read_set(const toml::table& t, const std::string& file, const std::string& prefix, const std::string& name) {
  check_toml_keys(t, {"set", "description", "seconds", "course"}, file, prefix);
  CourseSet set;
  set.file = file;
  set.name = name;
  if (const toml::node* n = t.get("set")) {
    if (!n->is_string() || n->value<std::string>()->empty()) throw_input_error(file, prefix + "set", "the set's name, a non-empty string", describe_toml_node(*n));
    set.name = *n->value<std::string>();
  }
  if (const toml::node* n = t.get("description"); n && !n->is_string())
    throw_input_error(file, prefix + "description", "a string", describe_toml_node(*n));
  if (const toml::node* n = t.get("seconds")) {
    const auto s = n->value<double>();
    if (!(n->is_number() && s && std::isfinite(*s) && *s > 0.0 && *s <= 3600.0))
      throw_input_error(file, prefix + "seconds", "the episode length in s, in (0, 3600]", describe_toml_node(*n));
    set.seconds = *s;
  }
  const toml::node* courses = t.get("course");
  if (!courses || !courses->is_array_of_tables() || courses->as_array()->empty())
    throw_input_error(file, prefix + "course", "at least one [[course]] table (name, terrain, seeds)",
                      courses ? describe_toml_node(*courses) : "none");
  std::set<std::string> names;
  std::size_t i = 0;
  for (const toml::node& node : *courses->as_array()) {
    const toml::table& c = *node.as_table();
    const std::string where = prefix + "course[" + std::to_string(i++) + "].";
    check_toml_keys(c, {"name", "terrain", "seeds"}, file, where);
    Course course;
    const toml::node* nn = c.get("name");
    if (!nn || !nn->is_string() || nn->value<std::string>()->empty())
      throw_input_error(file, where + "name", "the course's name, a non-empty string", nn ? describe_toml_node(*nn) : "none");
    course.name = *nn->value<std::string>();
    if (!names.insert(course.name).second) throw_input_error(file, where + "name", "a name no other course of the set has", "\"" + course.name + "\" twice");
    const toml::node* tn = c.get("terrain");
    if (!tn || !tn->is_string())
      throw_input_error(file, where + "terrain", "a terrain spec with {seed} where the seed goes", tn ? describe_toml_node(*tn) : "none");
    course.terrain = *tn->value<std::string>();
    const toml::node* sn = c.get("seeds");
    if (!sn) throw_input_error(file, where + "seeds", "the course's terrain seeds", "none");
    course.seeds = read_seeds(*sn, file, where + "seeds");
    set.courses.push_back(std::move(course));
  }
  // Every episode now, so a bad template is an input error before any episode runs.
  for (std::size_t c = 0; c < set.courses.size(); ++c)
    for (std::uint64_t seed : set.courses[c].seeds) {
      const std::string where = file + ": " + prefix + "course[" + std::to_string(c) + "].terrain";
      set.episodes.push_back({static_cast<int>(c), seed,
                              to_string(parse_terrain(fill_course_seed(set.courses[c].terrain, seed, where), where)),
                              set.seconds});
    }
  return set;
}

}  // namespace

std::string fill_course_seed(const std::string& text, std::uint64_t seed, const std::string& where) {
  std::string out;
  std::size_t at = 0;
  while (at < text.size()) {
    const std::size_t open = text.find('{', at);
    if (open == std::string::npos) {
      out += text.substr(at);
      break;
    }
    out += text.substr(at, open - at);
    const std::size_t close = text.find('}', open);
    if (close == std::string::npos) throw InputError(where + ": expected '}' after '{' in \"" + text + "\", got none");
    const std::string inner = text.substr(open + 1, close - open - 1);
    std::uint64_t value = seed;
    bool ok = inner == "seed";
    if (!ok && inner.rfind("seed+", 0) == 0 && inner.size() > 5 && inner.size() <= 5 + 12 &&
        inner.find_first_not_of("0123456789", 5) == std::string::npos) {
      value = seed + std::stoull(inner.substr(5));
      ok = true;
    }
    if (!ok) throw InputError(where + ": expected {seed} or {seed+N} in \"" + text + "\", got {" + inner + "}");
    out += std::to_string(value);
    at = close + 1;
  }
  return out;
}

CourseSet load_course_set(const std::string& file_and_set) {
  const std::size_t hash = file_and_set.rfind('#');
  const std::string file = hash == std::string::npos ? file_and_set : file_and_set.substr(0, hash);
  const std::string wanted = hash == std::string::npos ? "" : file_and_set.substr(hash + 1);
  const std::string text = read_file(file);
  const toml::table root = parse_toml(text, file);
  const std::string stem = std::filesystem::path(file).stem().string();
  if (root.get("course")) {  // one set in the file
    CourseSet set = read_set(root, file, "", stem);
    if (!wanted.empty() && wanted != set.name)
      throw_input_error(file, "set", "\"" + wanted + "\", the set that #" + wanted + " asks for (the file holds one set)",
                        "\"" + set.name + "\"");
    return set;
  }
  std::vector<std::string> names;
  for (auto&& [k, node] : root) {
    if (!node.is_table()) throw_input_error(file, std::string(k.str()), "a [SET] table of courses, or top-level [[course]] tables", describe_toml_node(node));
    names.emplace_back(k.str());
  }
  std::string list;
  for (const auto& n : names) list += (list.empty() ? "" : ", ") + n;
  if (names.empty()) throw_input_error(file, "course", "[[course]] tables, or [SET] tables of them", "none");
  if (wanted.empty() && names.size() > 1)
    throw_input_error(file_and_set, "", "FILE#SET naming one of the file's sets (" + list + ")", "no #SET");
  const std::string pick = wanted.empty() ? names.front() : wanted;
  const toml::table* t = root.get_as<toml::table>(pick);
  if (!t) throw_input_error(file, pick, "one of the file's sets (" + list + ")", "no such set");
  return read_set(*t, file, pick + ".", pick);
}

}  // namespace quadevo
