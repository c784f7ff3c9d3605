#include "tune/tune.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <set>
#include <stdexcept>

#include "adapt/course_set_run.hpp"
#include "bp/batch_cmaes.hpp"
#include "core/error.hpp"
#include "core/files.hpp"
#include "core/json_text.hpp"
#include "core/rng.hpp"

namespace quadevo {

namespace fs = std::filesystem;

namespace {

constexpr std::uint64_t kTunePhase = 31;  // Rng::stream(seed, {kTunePhase, generation, candidate})
constexpr double kOffBelow = 0.25;        // kOptional: u below this is the key's off value

// The fields behind the tuned keys, in tuned_keys()' order.
struct Field {
  double* real = nullptr;
  bool* flag = nullptr;
  Handover* handover = nullptr;
};
std::vector<Field> fields_of(AdaptOptions& o) {
  EstimatorParams& e = o.estimator;
  SwitchParams& s = o.switching;
  return {{&e.incline_window_seconds}, {&e.rough_window_seconds}, {&e.slope_enter_deg}, {&e.slope_exit_deg},
          {&e.rough_enter_factor},     {&e.rough_exit_factor},    {&e.dwell_seconds},
          {&e.rough_exit_dwell_seconds}, {&e.slope_from_rough_dwell_seconds},
          {&s.blend_seconds},          {&s.min_hold_seconds},     {&s.slope_margin_deg}, {&s.slope_tolerance_deg},
          {nullptr, &s.hold_steeper_slope}, {nullptr, &s.crest_to_gentler_slope}, {&s.crest_hold_seconds},
          {&s.stand_before_steeper_seconds}, {&s.stand_on_pitch_deg}, {&s.stand_crouch_rad},
          {nullptr, nullptr, &s.handover}};
}

// Only-with keys off when the key they act with is.
void settle_dependents(AdaptOptions& o) {
  SwitchParams& s = o.switching;
  if (!s.hold_steeper_slope) {
    s.crest_to_gentler_slope = false;
    s.crest_hold_seconds = 0.0;
  }
  if (!(s.stand_before_steeper_seconds > 0.0)) {
    s.stand_on_pitch_deg = 0.0;
    s.stand_crouch_rad = 0.0;
  }
}

std::string hex(double x) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%a", x);
  return buf;
}

double unhex(const nlohmann::json& v, const std::string& file, const std::string& field) {
  if (!v.is_string()) throw_input_error(file, field, "a hex float string", describe_json_value(v));
  const std::string text = v.get<std::string>();
  char* end = nullptr;
  const double x = std::strtod(text.c_str(), &end);
  if (end == text.c_str() || *end != '\0') throw_input_error(file, field, "a hex float string", "\"" + text + "\"");
  return x;
}

// One candidate of the search, as the checkpoint keeps it.
struct Candidate {
  int generation = 0, index = 0;
  std::vector<double> u;
  double score = 0.0;
  int crossed = 0, episodes = 0;
  double mean_distance = 0.0;
  std::vector<int> course_crossed;  // per course of the training set
};

nlohmann::ordered_json candidate_json(const Candidate& c) {
  nlohmann::ordered_json u = nlohmann::ordered_json::array();
  for (double x : c.u) u.push_back(hex(x));
  return {{"generation", c.generation}, {"index", c.index}, {"u", u}, {"score", hex(c.score)}, {"crossed", c.crossed},
          {"episodes", c.episodes}, {"mean_distance", hex(c.mean_distance)}, {"course_crossed", c.course_crossed}};
}

Candidate candidate_from_json(const nlohmann::json& j, const std::string& file, const std::string& where, std::size_t dim) {
  Candidate c;
  try {
    c.generation = j.at("generation").get<int>();
    c.index = j.at("index").get<int>();
    c.crossed = j.at("crossed").get<int>();
    c.episodes = j.at("episodes").get<int>();
    c.course_crossed = j.at("course_crossed").get<std::vector<int>>();
    if (!j.at("u").is_array() || j.at("u").size() != dim) throw_input_error(file, where + ".u", std::to_string(dim) + " coordinates", describe_json_value(j.at("u")));
    for (std::size_t k = 0; k < dim; ++k) c.u.push_back(unhex(j["u"][k], file, where + ".u[" + std::to_string(k) + "]"));
    c.score = unhex(j.at("score"), file, where + ".score");
    c.mean_distance = unhex(j.at("mean_distance"), file, where + ".mean_distance");
  } catch (const nlohmann::json::exception& e) {
    throw_input_error(file, where, "a candidate (generation, index, u, score, crossed, episodes, mean_distance, course_crossed)", e.what());
  }
  return c;
}

// Several settings on every episode of a set, as one batch: per settings, its
// summary (per course, then "all").
std::vector<std::vector<CourseSummary>> walk_set(const CourseSet& set, const std::vector<AdaptOptions>& settings, const ControllerLibrary& library,
                   const std::function<World(const CourseEpisode&)>& make_world, int workers) {
  const std::vector<CourseEpisode>& episodes = set.episodes;
  std::vector<CourseJob> jobs;
  for (const AdaptOptions& o : settings)
    for (const CourseEpisode& e : episodes) jobs.push_back({&o, &e});
  const std::vector<CourseEpisodeScore> scores = run_course_jobs(jobs, library, make_world, workers);
  std::vector<std::vector<CourseSummary>> out;
  for (std::size_t k = 0; k < settings.size(); ++k) {
    const std::vector<CourseEpisodeScore> mine(scores.begin() + static_cast<long>(k * episodes.size()),
                                               scores.begin() + static_cast<long>((k + 1) * episodes.size()));
    out.push_back(summarize_course_set(set, mine));
  }
  return out;
}

// One walk of the validation set as finished.json keeps it: per course, then "all".
nlohmann::ordered_json validation_json(const std::vector<CourseSummary>& summaries) {
  nlohmann::ordered_json per = nlohmann::ordered_json::array();
  for (const CourseSummary& s : summaries)
    per.push_back({{"course", s.name}, {"crossed", s.crossed}, {"episodes", s.episodes}, {"fell", s.fell},
                   {"mean_distance", s.mean_distance}});
  return per;
}

std::string csv_header(const std::string& first) {
  std::string h = first + ",score,crossed,episodes,mean_distance";
  for (const TunedKey& k : tuned_keys()) h += std::string(",") + k.key;
  return h + "\n";
}

std::string settings_cells(const AdaptOptions& o) {
  std::string row;
  AdaptOptions copy = o;
  const std::vector<Field> f = fields_of(copy);
  for (const Field& x : f) {
    row += ",";
    if (x.real) row += format_double(*x.real);
    else if (x.flag) row += *x.flag ? "true" : "false";
    else row += to_string(*x.handover);
  }
  return row;
}

// Test hook: with $QUADEVO_TEST_TUNE_EXIT_AFTER=G the process ends as if
// killed right after generation G was saved (tests/cli/test_adapt_cli.cpp).
void exit_if_test_hook(int generation) {
  static const char* const after = std::getenv("QUADEVO_TEST_TUNE_EXIT_AFTER");
  if (after && *after && std::atoi(after) == generation) std::_Exit(137);
}

}  // namespace

const std::vector<TunedKey>& tuned_keys() {
  static const std::vector<TunedKey> keys = {
      {"incline_window_seconds", TunedKind::kReal, 0.05, 3.0},
      {"rough_window_seconds", TunedKind::kReal, 0.5, 4.0},
      {"slope_enter_deg", TunedKind::kReal, 0.5, 8.0},
      {"slope_exit_deg", TunedKind::kFraction, 0.3, 1.0},
      {"rough_enter_factor", TunedKind::kReal, 1.05, 3.0},
      {"rough_exit_factor", TunedKind::kFraction, 0.5, 1.0},
      {"dwell_seconds", TunedKind::kReal, 0.0, 1.5},
      {"rough_exit_dwell_seconds", TunedKind::kReal, 0.0, 8.0},
      {"slope_from_rough_dwell_seconds", TunedKind::kReal, 0.0, 4.0},
      {"blend_seconds", TunedKind::kReal, 0.05, 1.5},
      {"min_hold_seconds", TunedKind::kReal, 0.2, 3.0},
      {"slope_margin_deg", TunedKind::kReal, 0.0, 6.0},
      {"slope_tolerance_deg", TunedKind::kReal, 1.0, 12.0},
      {"hold_steeper_slope", TunedKind::kBool, 0.0, 1.0},
      {"crest_to_gentler_slope", TunedKind::kBool, 0.0, 1.0},
      {"crest_hold_seconds", TunedKind::kOptional, 1.0, 15.0},
      {"stand_before_steeper_seconds", TunedKind::kOptional, 0.2, 3.0},
      {"stand_on_pitch_deg", TunedKind::kOptional, 3.0, 30.0},
      {"stand_crouch_rad", TunedKind::kReal, 0.0, 0.3},
      {"handover", TunedKind::kHandover, 0.0, 1.0},
  };
  return keys;
}

AdaptOptions decode_tuned(const std::vector<double>& u, const AdaptOptions& base) {
  const std::vector<TunedKey>& keys = tuned_keys();
  if (u.size() != keys.size()) throw std::logic_error("decode_tuned: one coordinate per tuned key expected");
  AdaptOptions o = base;
  const std::vector<Field> f = fields_of(o);
  for (std::size_t k = 0; k < keys.size(); ++k) {
    const TunedKey& key = keys[k];
    const double x = std::clamp(u[k], 0.0, 1.0);
    switch (key.kind) {
      case TunedKind::kReal: *f[k].real = key.lo + x * (key.hi - key.lo); break;
      case TunedKind::kOptional:
        *f[k].real = x < kOffBelow ? 0.0 : key.lo + (x - kOffBelow) / (1.0 - kOffBelow) * (key.hi - key.lo);
        break;
      case TunedKind::kFraction: *f[k].real = (key.lo + x * (key.hi - key.lo)) * *f[k - 1].real; break;
      case TunedKind::kBool: *f[k].flag = x >= 0.5; break;
      case TunedKind::kHandover:
        *f[k].handover = x < 1.0 / 3.0 ? Handover::kShared : x < 2.0 / 3.0 ? Handover::kFresh : Handover::kRunning;
        break;
    }
  }
  settle_dependents(o);
  return o;
}

std::vector<double> encode_tuned(const AdaptOptions& options) {
  const std::vector<TunedKey>& keys = tuned_keys();
  AdaptOptions o = options;
  const std::vector<Field> f = fields_of(o);
  std::vector<double> u(keys.size());
  const auto unit = [](double v, double lo, double hi) { return std::clamp((v - lo) / (hi - lo), 0.0, 1.0); };
  for (std::size_t k = 0; k < keys.size(); ++k) {
    const TunedKey& key = keys[k];
    switch (key.kind) {
      case TunedKind::kReal: u[k] = unit(*f[k].real, key.lo, key.hi); break;
      case TunedKind::kOptional:
        u[k] = *f[k].real > 0.0 ? kOffBelow + (1.0 - kOffBelow) * unit(*f[k].real, key.lo, key.hi) : kOffBelow / 2;
        break;
      case TunedKind::kFraction: {
        const double of = *f[k - 1].real;
        u[k] = unit(of > 0.0 ? *f[k].real / of : key.hi, key.lo, key.hi);
        break;
      }
      case TunedKind::kBool: u[k] = *f[k].flag ? 0.75 : 0.25; break;
      case TunedKind::kHandover:
        u[k] = *f[k].handover == Handover::kShared ? 1.0 / 6.0 : *f[k].handover == Handover::kFresh ? 0.5 : 5.0 / 6.0;
        break;
    }
  }
  return u;
}

std::string tuned_adapt_toml(const AdaptOptions& options, const std::string& comment) {
  std::string out;
  std::size_t at = 0;
  while (at < comment.size()) {
    const std::size_t nl = comment.find('\n', at);
    out += "# " + comment.substr(at, nl == std::string::npos ? std::string::npos : nl - at) + "\n";
    if (nl == std::string::npos) break;
    at = nl + 1;
  }
  out += "[adapt]\n";
  AdaptOptions o = options;
  const std::vector<Field> f = fields_of(o);
  const std::vector<TunedKey>& keys = tuned_keys();
  for (std::size_t k = 0; k < keys.size(); ++k) {
    out += std::string(keys[k].key) + " = ";
    if (f[k].real) {
      std::string v = format_double(*f[k].real);
      if (v.find_first_of(".eEn") == std::string::npos) v += ".0";  // a TOML float, not an integer
      out += v;
    } else if (f[k].flag) {
      out += *f[k].flag ? "true" : "false";
    } else {
      out += std::string("\"") + to_string(*f[k].handover) + "\"";
    }
    out += "\n";
  }
  return out;
}

nlohmann::ordered_json tuned_json(const AdaptOptions& options) {
  nlohmann::ordered_json j;
  AdaptOptions o = options;
  const std::vector<Field> f = fields_of(o);
  const std::vector<TunedKey>& keys = tuned_keys();
  for (std::size_t k = 0; k < keys.size(); ++k) {
    if (f[k].real) j[keys[k].key] = *f[k].real;
    else if (f[k].flag) j[keys[k].key] = *f[k].flag;
    else j[keys[k].key] = to_string(*f[k].handover);
  }
  return j;
}

const char* to_string(ChooseBy rule) { return rule == ChooseBy::kAll ? "all" : "every-course"; }

bool at_least_as_good(const CourseSummary& a, const CourseSummary& b) {
  return a.crossed > b.crossed || (a.crossed == b.crossed && a.mean_distance >= b.mean_distance);
}

double course_set_score(int crossed, double mean_distance) {
  // A crossing outweighs any distance: the mean distance of a 12 m course is below 100 m.
  return -(static_cast<double>(crossed) + mean_distance / 100.0);
}

nlohmann::ordered_json run_tune(const TuneSettings& settings, const fs::path& dir,
                                const std::function<World(const CourseEpisode&)>& make_world, int workers,
                                const std::function<void(const TuneProgress&)>& progress) {
  if (settings.population < 5)
    throw_input_error("--population", "", "at least 5 (pagmo's CMA-ES)", std::to_string(settings.population));
  if (settings.generations < 0 || settings.generations > 10000)
    throw_input_error("--generations", "", "a count in [0, 10000]", std::to_string(settings.generations));
  if (settings.finalists < 1) throw_input_error("--finalists", "", "at least 1", std::to_string(settings.finalists));
  if (!(settings.sigma0 > 0.0 && settings.sigma0 <= 1.0))
    throw_input_error("--sigma0", "", "a step in (0, 1] of the unit box", format_double(settings.sigma0));
  const ControllerLibrary library = load_library_file(settings.library_file);
  if (library.entries.empty())
    throw_input_error(settings.library_file, "entries", "at least one entry (quadevo library add)", "none");
  const CourseSet train = load_course_set(settings.train);
  const CourseSet validation = load_course_set(settings.validation);
  const std::size_t dim = tuned_keys().size();

  // What the search is, recorded once; a resume must be the same search.
  nlohmann::ordered_json record;
  record["library"] = settings.library_file;
  record["library_text"] = read_file(settings.library_file);
  record["train"] = settings.train;
  record["train_text"] = read_file(train.file);
  record["validation"] = settings.validation;
  record["validation_text"] = read_file(validation.file);
  record["generations"] = settings.generations;
  record["population"] = settings.population;
  record["finalists"] = settings.finalists;
  record["sigma0"] = settings.sigma0;
  record["choose_by"] = to_string(settings.choose_by);
  record["seed"] = settings.seed;
  record["start"] = settings.start_file.empty() ? "the built-in defaults" : settings.start_file;
  record["start_settings"] = tuned_json(settings.start);
  record["world"] = settings.world;
  nlohmann::ordered_json space = nlohmann::ordered_json::array();
  for (const TunedKey& k : tuned_keys()) {
    static const char* kinds[] = {"real", "optional", "fraction", "bool", "handover"};
    space.push_back({{"key", k.key}, {"kind", kinds[static_cast<int>(k.kind)]}, {"lo", k.lo}, {"hi", k.hi}});
  }
  record["space"] = space;
  fs::create_directories(dir);
  const fs::path record_file = dir / "tune.json";
  const std::string record_text = record.dump(2) + "\n";
  // The searches before --choose-by recorded no rule; theirs was "all".
  nlohmann::ordered_json before_rule = record;
  before_rule.erase("choose_by");
  const bool old_record_ok = settings.choose_by == ChooseBy::kAll;
  if (fs::exists(record_file)) {
    const std::string saved = read_file(record_file);
    if (saved != record_text && !(old_record_ok && saved == before_rule.dump(2) + "\n"))
      throw_input_error(record_file.string(), "", "the same search (library, course sets, settings and world as this command's)",
                        "another search; give another --out");
  } else {
    write_file_atomic(record_file, record_text);
  }

  // A finished search keeps finished.json, not its checkpoint (as a finished run does): nothing is left to do.
  if (fs::exists(dir / "finished.json")) {
    nlohmann::ordered_json done = nlohmann::ordered_json::parse(read_file(dir / "finished.json"), nullptr, false);
    if (done.is_discarded() || !done.is_object())
      throw_input_error((dir / "finished.json").string(), "", "the JSON record of the finished search", "other text");
    done["dir"] = dir.string();
    return done;
  }

  BatchCmaes cmaes(dim, static_cast<std::size_t>(settings.population), settings.sigma0,
                   static_cast<unsigned>(mix64(settings.seed ^ kTunePhase) & 0xffffffffu));
  // Generation 0: the starting settings, then uniform points from our own streams.
  std::vector<BatchCmaes::Point> initial{encode_tuned(settings.start)};
  for (int i = 1; i < settings.population; ++i) {
    Rng rng = Rng::stream(settings.seed, {kTunePhase, 0, static_cast<std::uint64_t>(i)});
    BatchCmaes::Point x(dim);
    for (double& v : x) v = rng.uniform();
    initial.push_back(std::move(x));
  }

  std::vector<Candidate> candidates;
  int next_generation = 0;
  const fs::path checkpoint = dir / "checkpoint.json";
  if (fs::exists(checkpoint)) {
    const std::string file = checkpoint.string();
    const nlohmann::json j = parse_json_text(read_file(checkpoint), file);
    if (!j.is_object() || !j.contains("generation") || !j["generation"].is_number_integer() || !j.contains("cmaes") ||
        !j["cmaes"].is_string() || !j.contains("candidates") || !j["candidates"].is_array())
      throw_input_error(file, "", "a search checkpoint (generation, cmaes, candidates)", "other JSON");
    next_generation = j["generation"].get<int>() + 1;
    for (std::size_t i = 0; i < j["candidates"].size(); ++i)
      candidates.push_back(candidate_from_json(j["candidates"][i], file, "candidates[" + std::to_string(i) + "]", dim));
    if (next_generation < 1 || candidates.size() != static_cast<std::size_t>(next_generation * settings.population))
      throw_input_error(file, "candidates", std::to_string(settings.population) + " a generation", std::to_string(candidates.size()));
    cmaes.replay(initial, cmaes.parse_history(j["cmaes"].get<std::string>(), file, "cmaes"));
    if (cmaes.history().size() != candidates.size())
      throw_input_error(file, "cmaes", "one fitness value per candidate", std::to_string(cmaes.history().size()));
  }

  const auto best_of = [&]() {
    return *std::min_element(candidates.begin(), candidates.end(), [](const Candidate& a, const Candidate& b) {
      return a.score < b.score;  // the first of equal scores
    });
  };
  const auto save = [&](int generation) {
    nlohmann::ordered_json c = nlohmann::ordered_json::array();
    for (const Candidate& x : candidates) c.push_back(candidate_json(x));
    nlohmann::ordered_json j;
    j["generation"] = generation;
    j["cmaes"] = cmaes.history_text();
    j["candidates"] = c;
    std::string csv = csv_header("generation,index");
    for (const Candidate& x : candidates) {
      csv += std::to_string(x.generation) + "," + std::to_string(x.index) + "," + format_double(x.score) + "," +
             std::to_string(x.crossed) + "," + std::to_string(x.episodes) + "," + format_double(x.mean_distance) +
             settings_cells(decode_tuned(x.u, settings.start)) + "\n";
    }
    write_file_atomic(dir / "candidates.csv", csv);
    write_file_atomic(checkpoint, j.dump(1) + "\n");  // last: it is what a resume starts from
  };

  for (int g = next_generation; g <= settings.generations; ++g) {
    const std::vector<BatchCmaes::Point> points = g == 0 ? initial : cmaes.ask();
    std::vector<AdaptOptions> options;
    for (const auto& p : points) options.push_back(decode_tuned(p, settings.start));
    const auto scores = walk_set(train, options, library, make_world, workers);
    std::vector<double> f;
    for (std::size_t i = 0; i < points.size(); ++i) {
      const std::vector<CourseSummary>& s = scores[i];
      Candidate c;
      c.generation = g;
      c.index = static_cast<int>(i);
      c.u = points[i];
      c.crossed = s.back().crossed;
      c.episodes = s.back().episodes;
      c.mean_distance = s.back().mean_distance;
      c.score = course_set_score(c.crossed, c.mean_distance);
      for (std::size_t k = 0; k + 1 < s.size(); ++k) c.course_crossed.push_back(s[k].crossed);
      f.push_back(c.score);
      candidates.push_back(std::move(c));
    }
    if (g == 0) cmaes.start(points, f);
    else cmaes.tell(f);
    save(g);
    exit_if_test_hook(g);
    if (progress) {
      const Candidate b = best_of();
      progress({g, settings.generations, b.score, b.crossed, b.episodes, b.mean_distance});
    }
  }

  // The finalists: the best distinct settings of the search, then the start.
  std::vector<const Candidate*> ranked;
  for (const Candidate& c : candidates) ranked.push_back(&c);
  std::stable_sort(ranked.begin(), ranked.end(), [](const Candidate* a, const Candidate* b) { return a->score < b->score; });
  std::vector<const Candidate*> finalists;
  std::set<std::string> seen{tuned_json(settings.start).dump()};  // the start walks the validation set anyway
  for (const Candidate* c : ranked) {
    if (static_cast<int>(finalists.size()) >= settings.finalists) break;
    if (seen.insert(tuned_json(decode_tuned(c->u, settings.start)).dump()).second) finalists.push_back(c);
  }
  std::vector<AdaptOptions> options;
  for (const Candidate* c : finalists) options.push_back(decode_tuned(c->u, settings.start));
  options.push_back(settings.start);  // exactly the starting settings, the baseline
  // Under every-course the library's entries, each alone, walk the set too:
  // per course the best of them is what a finalist must match.
  const bool every_course = settings.choose_by == ChooseBy::kEveryCourse;
  std::vector<AdaptOptions> walked = options;
  if (every_course) {
    for (std::size_t i = 0; i < library.entries.size(); ++i) {
      AdaptOptions only = settings.start;
      only.fixed_entry = static_cast<int>(i);
      walked.push_back(only);
    }
  }
  const auto val = walk_set(validation, walked, library, make_world, workers);
  const std::size_t courses = val.front().size() - 1;  // the last summary is "all"
  std::vector<const CourseSummary*> best_single(courses, nullptr);
  for (std::size_t i = options.size(); i < walked.size(); ++i)
    for (std::size_t c = 0; c < courses; ++c)
      if (!best_single[c] || !at_least_as_good(*best_single[c], val[i][c])) best_single[c] = &val[i][c];
  const auto matched = [&](std::size_t k) {
    int n = 0;
    for (std::size_t c = 0; c < courses; ++c) n += at_least_as_good(val[k][c], *best_single[c]) ? 1 : 0;
    return n;
  };
  std::size_t chosen = 0;
  const auto val_score = [&](std::size_t k) { return course_set_score(val[k].back().crossed, val[k].back().mean_distance); };
  for (std::size_t k = 1; k < options.size(); ++k) {
    if (every_course && matched(k) != matched(chosen)) {
      if (matched(k) > matched(chosen)) chosen = k;
    } else if (val_score(k) < val_score(chosen)) {
      chosen = k;
    }
  }

  std::string csv = every_course ? csv_header("finalist,train_generation,train_index,train_score,courses_matched")
                                 : csv_header("finalist,train_generation,train_index,train_score");
  nlohmann::ordered_json rows = nlohmann::ordered_json::array();
  for (std::size_t k = 0; k < options.size(); ++k) {
    const CourseSummary& all = val[k].back();
    const bool start = k == finalists.size();
    std::vector<std::string> cells;
    if (start) cells = {"start", "", "", ""};
    else cells = {std::to_string(k), std::to_string(finalists[k]->generation), std::to_string(finalists[k]->index),
                  format_double(finalists[k]->score)};
    if (every_course) cells.push_back(std::to_string(matched(k)));
    for (const std::string& cell : {format_double(val_score(k)), std::to_string(all.crossed), std::to_string(all.episodes),
                                    format_double(all.mean_distance)})
      cells.push_back(cell);
    for (std::size_t i = 0; i < cells.size(); ++i) {
      if (i > 0) csv.push_back(',');
      csv.append(cells[i]);
    }
    csv.append(settings_cells(options[k])).push_back('\n');
    nlohmann::ordered_json row = {{"finalist", start ? nlohmann::ordered_json("start") : nlohmann::ordered_json(k)},
                                  {"validation", validation_json(val[k])}};
    if (every_course) row["courses_matched"] = matched(k);
    row["settings"] = tuned_json(options[k]);
    rows.push_back(row);
  }
  write_file_atomic(dir / "validation.csv", csv);
  const bool start_chosen = chosen == finalists.size();
  const std::string why =
      start_chosen ? "the starting settings (" + record["start"].get<std::string>() + "): no finalist of the search did better on the validation set"
                   : "finalist " + std::to_string(chosen) + " of the search (generation " + std::to_string(finalists[chosen]->generation) +
                         ", candidate " + std::to_string(finalists[chosen]->index) + "), the best on the validation set" +
                         (every_course ? " (" + std::to_string(matched(chosen)) + " of " + std::to_string(courses) +
                                             " courses at least as good as the best single entry, then crossings, then distance)"
                                       : std::string());
  write_file_atomic(dir / "adapt.toml",
                    tuned_adapt_toml(options[chosen], "The adaptive controller's settings that `quadevo adapt tune` chose:\n" + why +
                                                          " (validation.csv beside this file).\n"
                                                          "Use: quadevo adapt LIB.json --terrain T --adapt-config DIR/adapt.toml,\n"
                                                          "or DIR/library.json, the library with these settings in it, with no flag."));
  // The library with the chosen settings: `quadevo adapt DIR/library.json` uses them by default.
  ControllerLibrary tuned = library;
  tuned.controller = ControllerSettings{options[chosen].estimator, options[chosen].switching};
  for (LibraryEntry& e : tuned.entries) e.genome_file.clear();  // embedded: DIR is another folder than the library's
  write_file_atomic(dir / "library.json", library_to_text(tuned));
  nlohmann::ordered_json out;  // no path in it: the files are the same bytes wherever DIR is
  out["generations"] = settings.generations;
  out["candidates"] = candidates.size();
  out["train_episodes_each"] = train.episodes.size();
  out["validation_episodes_each"] = validation.episodes.size();
  out["chosen"] = start_chosen ? nlohmann::ordered_json("start") : nlohmann::ordered_json(chosen);
  out["why"] = why;
  out["adapt_toml"] = "adapt.toml";
  out["library"] = "library.json";
  out["settings"] = tuned_json(options[chosen]);
  out["finalists"] = rows;
  if (every_course) {
    nlohmann::ordered_json base = nlohmann::ordered_json::array();
    for (std::size_t i = options.size(); i < walked.size(); ++i)
      base.push_back({{"only", library.entries[i - options.size()].label}, {"validation", validation_json(val[i])}});
    out["single_entries"] = base;
  }
  write_file_atomic(dir / "finished.json", out.dump(2) + "\n");
  fs::remove(checkpoint);  // candidates.csv keeps every candidate
  out["dir"] = dir.string();
  return out;
}

}  // namespace quadevo
