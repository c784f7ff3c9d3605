#pragma once
// One field list, read and written: a file's keys are a function
// visit(Struct&, V&) that calls V's methods below in the file's order, and
// TomlFieldReader and TomlFieldWriter are the two Vs. The run configuration
// (config/run_config.cpp) and the robot file (sim/robot.cpp) are both made
// this way, so a reader and its writer cannot disagree about a key.
#include <cstddef>
#include <cstdint>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <toml++/toml.h>

namespace quadevo {

// What a TOML value is, for an error message: `the string "x"`, `4`, `a table`.
std::string describe_toml_node(const toml::node& node);

// `text` parsed, or InputError "<file>:<line>:<column>: expected valid TOML: ...".
toml::table parse_toml(const std::string& text, const std::string& file);

// InputError "<file>: <where><key>: expected a known key (...)" for a key of
// `table` not in `known`: a typo must not be ignored.
void check_toml_keys(const toml::table& table, const std::set<std::string>& known, const std::string& file,
                     const std::string& where);

// Reads a parsed TOML table. Every method takes the key's destination and
// leaves it as it is when the key is absent (the struct holds the defaults).
// Errors are InputError "<file>: <section.key>: expected ..., got ...".
class TomlFieldReader {
 public:
  // `docs`: where the keys are documented, named when a key is unknown.
  TomlFieldReader(const toml::table& root, std::string file, std::string docs);

  // The keys after this call are in [name]; "" is the top level.
  void section(const char* name, const char* doc);
  void integer(const char* key, int& out, int lo, int hi, const char* doc);
  void u64(const char* key, std::uint64_t& out, const char* doc);
  void real(const char* key, double& out, double lo, double hi, const char* doc);  // finite, in [lo, hi]
  // Any TOML number (integer or float), range checks left to the caller.
  void number(const char* key, double& out, const char* doc);
  // An array of exactly n numbers, as number() takes each.
  void numbers(const char* key, double* out, std::size_t n, const char* doc);
  void boolean(const char* key, bool& out, const char* doc);
  void string(const char* key, std::string& out, const char* doc);
  // An array of strings, of any length (replaces `out` when the key is present).
  void strings(const char* key, std::vector<std::string>& out, const char* doc);
  void choice(const char* key, std::string& out, const std::vector<std::string>& choices, const char* doc);
  // A string turned into an enum by parse(text, where), which throws for a bad name.
  template <class E, class Parse, class Name>
  void named(const char* key, E& out, Parse parse, Name, const char* doc) {
    std::string text;
    string(key, text, doc);
    if (!text.empty()) out = parse(text, file_ + ": " + path(key));
  }

  // A key removed from quadevo whose behaviour is now fixed at `built_in`:
  // files written before its removal still load. A number other than
  // `built_in` is appended to `set_otherwise` as "key = value", for the
  // caller to refuse where the key would have mattered; a non-number is an error.
  void retired(const char* key, double built_in, std::vector<std::string>& set_otherwise);

  // Unknown sections and keys are errors: a typo must not be ignored.
  void finish();

 private:
  const toml::node* find(const char* key);
  std::string path(const char* key) const;
  std::string section_list() const;
  std::string keys_of(const std::string& section) const;

  const toml::table& root_;
  std::string file_, docs_;
  std::string section_;
  const toml::table* table_ = nullptr;
  std::set<std::string> sections_, seen_;
  std::map<std::string, std::vector<std::string>> keys_;
};

// Writes the same field list as TOML that TomlFieldReader reads back to the
// same values (shortest round-trip numbers; floats keep a '.').
class TomlFieldWriter {
 public:
  // comments: each section and key followed by "  # doc" (and the key's range).
  explicit TomlFieldWriter(bool comments) : comments_(comments) {}

  void section(const char* name, const char* doc);
  void integer(const char* key, int& v, int lo, int hi, const char* doc);
  void u64(const char* key, std::uint64_t& v, const char* doc);
  void real(const char* key, double& v, double lo, double hi, const char* doc);
  void number(const char* key, double& v, const char* doc);
  void numbers(const char* key, double* v, std::size_t n, const char* doc);
  void boolean(const char* key, bool& v, const char* doc);
  void string(const char* key, std::string& v, const char* doc);
  void strings(const char* key, std::vector<std::string>& v, const char* doc);
  void choice(const char* key, std::string& v, const std::vector<std::string>& choices, const char* doc);
  void retired(const char*, double, std::vector<std::string>&) {}  // not written: the key is gone
  template <class E, class Parse, class Name>
  void named(const char* key, E& v, Parse, Name name, const char* doc) {
    line(key, quoted(name(v)), doc);
  }

  std::string str() const { return out_.str(); }

 private:
  static std::string quoted(const std::string& s);
  void line(const char* key, const std::string& value, const std::string& doc);
  bool comments_;
  std::ostringstream out_;
};

// A double as a TOML float: the shortest round-trip text, with ".0" added
// to an integral value so that it stays a float.
std::string toml_float(double v);

}  // namespace quadevo
