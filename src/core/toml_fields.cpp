#include "core/toml_fields.hpp"

#include <algorithm>
#include <cmath>

#include "core/error.hpp"
#include "core/files.hpp"
#include "core/toml_text.hpp"

namespace quadevo {

toml::table parse_toml(const std::string& text, const std::string& file) {
  try {
    return toml::parse(text, file);
  } catch (const toml::parse_error& e) {
    throw InputError(file + ":" + std::to_string(e.source().begin.line) + ":" + std::to_string(e.source().begin.column) +
                     ": expected valid TOML: " + std::string(e.description()));
  }
}

void check_toml_keys(const toml::table& table, const std::set<std::string>& known, const std::string& file,
                     const std::string& where) {
  for (auto&& [k, unused] : table) {
    (void)unused;
    const std::string key(k.str());
    if (known.count(key)) continue;
    std::string list;
    for (const auto& s : known) list += (list.empty() ? "" : ", ") + s;
    throw_input_error(file, where + key, "a known key (" + list + ")", "an unknown key");
  }
}

std::string describe_toml_node(const toml::node& n) {
  switch (n.type()) {
    case toml::node_type::string: return "the string \"" + std::string(*n.value<std::string_view>()) + "\"";
    case toml::node_type::integer: return std::to_string(*n.value<std::int64_t>());
    case toml::node_type::floating_point: return format_double(*n.value<double>());
    case toml::node_type::boolean: return *n.value<bool>() ? "true" : "false";
    case toml::node_type::table: return "a table";
    case toml::node_type::array: return "an array of " + std::to_string(n.as_array()->size());
    default: return "a date/time";
  }
}

std::string toml_float(double v) {
  std::string s = format_double(v);
  if (s.find_first_of(".eEn") == std::string::npos) s += ".0";  // keep it a TOML float
  return s;
}

namespace {

std::string range_text(double lo, double hi) { return "[" + format_double(lo) + ", " + format_double(hi) + "]"; }

// A TOML number as a double. Not node::value<double>(): it is empty for an
// integer that no double holds exactly (4444444444444444440, found by fuzz_robot).
double as_double(const toml::node& n) {
  return n.is_floating_point() ? n.as_floating_point()->get() : static_cast<double>(n.as_integer()->get());
}

std::string names_of(const std::vector<std::string>& choices) {
  std::string names;
  for (const auto& c : choices) names += (names.empty() ? "" : ", ") + c;
  return names;
}

}  // namespace

// ---- reader ------------------------------------------------------------------

TomlFieldReader::TomlFieldReader(const toml::table& root, std::string file, std::string docs)
    : root_(root), file_(std::move(file)), docs_(std::move(docs)) {}

void TomlFieldReader::section(const char* name, const char*) {
  section_ = name;
  sections_.insert(name);
  table_ = &root_;
  if (*name) {
    const toml::node* n = root_.get(name);
    table_ = nullptr;
    if (n) {
      if (!n->is_table()) throw_input_error(file_, name, "a table [" + std::string(name) + "]", describe_toml_node(*n));
      table_ = n->as_table();
    }
  }
}

void TomlFieldReader::integer(const char* key, int& out, int lo, int hi, const char*) {
  const toml::node* n = find(key);
  if (!n) return;
  const std::string expected = "an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
  if (!n->is_integer()) throw_input_error(file_, path(key), expected, describe_toml_node(*n));
  const std::int64_t x = *n->value<std::int64_t>();
  if (x < lo || x > hi) throw_input_error(file_, path(key), expected, std::to_string(x));
  out = static_cast<int>(x);
}

void TomlFieldReader::u64(const char* key, std::uint64_t& out, const char*) {
  const toml::node* n = find(key);
  if (!n) return;
  const char* expected = "a non-negative integer";
  if (!n->is_integer()) throw_input_error(file_, path(key), expected, describe_toml_node(*n));
  const std::int64_t x = *n->value<std::int64_t>();
  if (x < 0) throw_input_error(file_, path(key), expected, std::to_string(x));
  out = static_cast<std::uint64_t>(x);
}

void TomlFieldReader::real(const char* key, double& out, double lo, double hi, const char*) {
  const toml::node* n = find(key);
  if (!n) return;
  const std::string expected = "a number in " + range_text(lo, hi);
  if (!n->is_number()) throw_input_error(file_, path(key), expected, describe_toml_node(*n));
  const double x = as_double(*n);
  if (!std::isfinite(x) || x < lo || x > hi) throw_input_error(file_, path(key), expected, format_double(x));
  out = x;
}

void TomlFieldReader::number(const char* key, double& out, const char*) {
  const toml::node* n = find(key);
  if (!n) return;
  if (!n->is_number()) throw_input_error(file_, path(key), "a number", describe_toml_node(*n));
  out = as_double(*n);
}

void TomlFieldReader::numbers(const char* key, double* out, std::size_t count, const char*) {
  const toml::node* n = find(key);
  if (!n) return;
  const toml::array* a = n->as_array();
  if (!a || a->size() != count)
    throw_input_error(file_, path(key), "an array of " + std::to_string(count) + " numbers", describe_toml_node(*n));
  for (std::size_t i = 0; i < count; ++i) {
    const toml::node& e = *a->get(i);
    if (!e.is_number())
      throw_input_error(file_, path(key) + "[" + std::to_string(i) + "]", "a number", describe_toml_node(e));
    out[i] = as_double(e);
  }
}

void TomlFieldReader::boolean(const char* key, bool& out, const char*) {
  const toml::node* n = find(key);
  if (!n) return;
  if (!n->is_boolean()) throw_input_error(file_, path(key), "true or false", describe_toml_node(*n));
  out = *n->value<bool>();
}

void TomlFieldReader::string(const char* key, std::string& out, const char*) {
  const toml::node* n = find(key);
  if (!n) return;
  if (!n->is_string()) throw_input_error(file_, path(key), "a string", describe_toml_node(*n));
  out = std::string(*n->value<std::string_view>());
}

void TomlFieldReader::strings(const char* key, std::vector<std::string>& out, const char*) {
  const toml::node* n = find(key);
  if (!n) return;
  const toml::array* a = n->as_array();
  if (!a) throw_input_error(file_, path(key), "an array of strings", describe_toml_node(*n));
  std::vector<std::string> got;
  for (std::size_t i = 0; i < a->size(); ++i) {
    const toml::node& e = *a->get(i);
    if (!e.is_string())
      throw_input_error(file_, path(key) + "[" + std::to_string(i) + "]", "a string", describe_toml_node(e));
    got.emplace_back(*e.value<std::string_view>());
  }
  out = std::move(got);
}

void TomlFieldReader::choice(const char* key, std::string& out, const std::vector<std::string>& choices, const char* doc) {
  std::string text;
  string(key, text, doc);
  if (text.empty() && !find(key)) return;
  if (std::find(choices.begin(), choices.end(), text) == choices.end())
    throw_input_error(file_, path(key), "one of " + names_of(choices), "the string \"" + text + "\"");
  out = text;
}

void TomlFieldReader::retired(const char* key, double built_in, std::vector<std::string>& set_otherwise) {
  seen_.insert(path(key));  // read, but not offered as a known key (find() would list it)
  const toml::node* n = table_ ? table_->get(key) : nullptr;
  if (!n) return;
  if (!n->is_number())
    throw_input_error(file_, path(key), "no such key (it was removed), or the number it had", describe_toml_node(*n));
  const double x = as_double(*n);
  if (x != built_in) set_otherwise.push_back(std::string(key) + " = " + format_double(x));
}

void TomlFieldReader::finish() {
  for (auto&& [k, node] : root_) {
    const std::string key(k.str());
    if (node.is_table()) {
      if (!sections_.count(key))
        throw_input_error(file_, key, "a known section (" + section_list() + "; " + docs_ + ")", "an unknown table");
      for (auto&& [k2, unused] : *node.as_table()) {
        (void)unused;
        const std::string full = key + "." + std::string(k2.str());
        if (!seen_.count(full))
          throw_input_error(file_, full, "a known key of [" + key + "] (" + keys_of(key) + "; " + docs_ + ")",
                            "an unknown key");
      }
    } else if (!seen_.count(key)) {
      throw_input_error(file_, key, "a known top-level key (" + keys_of("") + ") or section (" + docs_ + ")",
                        "an unknown key");
    }
  }
}

const toml::node* TomlFieldReader::find(const char* key) {
  seen_.insert(path(key));
  auto& keys = keys_[section_];
  if (std::find(keys.begin(), keys.end(), key) == keys.end()) keys.push_back(key);
  return table_ ? table_->get(key) : nullptr;
}

std::string TomlFieldReader::path(const char* key) const { return section_.empty() ? key : section_ + "." + key; }

std::string TomlFieldReader::section_list() const {
  std::string s;
  for (const auto& name : sections_)
    if (!name.empty()) s += (s.empty() ? "" : ", ") + name;
  return s;
}

std::string TomlFieldReader::keys_of(const std::string& section) const {
  std::string s;
  auto it = keys_.find(section);
  if (it != keys_.end())
    for (const auto& k : it->second) s += (s.empty() ? "" : ", ") + k;
  return s;
}

// ---- writer ------------------------------------------------------------------

void TomlFieldWriter::section(const char* name, const char* doc) {
  if (!*name) return;
  out_ << "\n[" << name << "]";
  if (comments_) out_ << "  # " << doc;
  out_ << "\n";
}

void TomlFieldWriter::integer(const char* key, int& v, int lo, int hi, const char* doc) {
  line(key, std::to_string(v), std::string(doc) + "; [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
}

void TomlFieldWriter::u64(const char* key, std::uint64_t& v, const char* doc) { line(key, std::to_string(v), doc); }

void TomlFieldWriter::real(const char* key, double& v, double lo, double hi, const char* doc) {
  line(key, toml_float(v), std::string(doc) + "; " + range_text(lo, hi));
}

void TomlFieldWriter::number(const char* key, double& v, const char* doc) { line(key, toml_float(v), doc); }

void TomlFieldWriter::numbers(const char* key, double* v, std::size_t n, const char* doc) {
  std::string s = "[";
  for (std::size_t i = 0; i < n; ++i) s += (i ? ", " : "") + toml_float(v[i]);
  line(key, s + "]", doc);
}

void TomlFieldWriter::boolean(const char* key, bool& v, const char* doc) { line(key, v ? "true" : "false", doc); }

void TomlFieldWriter::string(const char* key, std::string& v, const char* doc) { line(key, quoted(v), doc); }

void TomlFieldWriter::strings(const char* key, std::vector<std::string>& v, const char* doc) {
  std::string s = "[";
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (i) s += ", ";
    s += quoted(v[i]);
  }
  line(key, s + "]", doc);
}

void TomlFieldWriter::choice(const char* key, std::string& v, const std::vector<std::string>& choices, const char* doc) {
  line(key, quoted(v), std::string(doc) + "; one of " + names_of(choices));
}

std::string TomlFieldWriter::quoted(const std::string& s) { return toml_basic_string(s); }

void TomlFieldWriter::line(const char* key, const std::string& value, const std::string& doc) {
  out_ << key << " = " << value;
  if (comments_) out_ << "  # " << doc;
  out_ << "\n";
}

}  // namespace quadevo
