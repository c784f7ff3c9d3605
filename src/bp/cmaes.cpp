// CMA-ES on a fixed structure, from pagmo2 (docs/optimisers.md#cma-es).
//
// pagmo's cmaes evaluates its samples one fitness call at a time, and has no
// batch hook in 2.18. The samples of one generation are drawn before any of
// them is evaluated, so a copy of the algorithm (its random engine included)
// is run first against a problem that only records the points; those are
// evaluated as one batch by our evaluator; then the algorithm itself runs
// against a problem that answers from the batch, and checks that it asks for
// exactly the recorded points.
//
// The checkpoint keeps every fitness value CMA-ES was given, not pagmo's
// serialised object (which holds a scratch vector pagmo never initialises,
// so its bytes would differ between runs). A resume replays the algorithm
// on them, without physics, to the same state.
// libpagmo is built without ASan, where Eigen takes glibc's malloc as aligned.
// Under ASan Eigen would switch to its own aligned allocator in the inline
// parts of pagmo compiled here, and libpagmo would free() those blocks.
#if defined(__SANITIZE_ADDRESS__) && !defined(EIGEN_MALLOC_ALREADY_ALIGNED)
#define EIGEN_MALLOC_ALREADY_ALIGNED 1
#endif

#include <cmath>
#include <cstdio>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <pagmo/algorithm.hpp>
#include <pagmo/algorithms/cmaes.hpp>
#include <pagmo/population.hpp>
#include <pagmo/problem.hpp>

#include "bp/optimisers_impl.hpp"
#include "core/error.hpp"
#include "genome/json.hpp"

namespace quadevo {

namespace {

// Shared by the copies pagmo makes of the problem.
struct Exchange {
  bool recording = true;
  std::vector<pagmo::vector_double> points;  // recorded, in the order asked
  std::vector<double> fitness;                // the answers, same order
  std::size_t next = 0;
  bool check_points = true;  // false while a resume replays the recorded fitness
};

struct ExchangeProblem {
  std::shared_ptr<Exchange> exchange;
  std::size_t dimension = 1;

  pagmo::vector_double fitness(const pagmo::vector_double& x) const {
    Exchange& e = *exchange;
    if (e.recording) {
      e.points.push_back(x);
      return {0.0};
    }
    if (e.next >= e.fitness.size() || (e.check_points && (e.next >= e.points.size() || e.points[e.next] != x)))
      throw std::logic_error("cmaes: the algorithm asked for another point than its copy did");
    return {e.fitness[e.next++]};
  }
  std::pair<pagmo::vector_double, pagmo::vector_double> get_bounds() const {
    return {pagmo::vector_double(dimension, 0.0), pagmo::vector_double(dimension, 1.0)};
  }
};

std::string hex(double x) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%a", x);
  return buf;
}

class Cmaes final : public Optimiser {
 public:
  Cmaes(const RunConfig& config, BatchEvaluator& evaluator, const std::atomic<bool>* stop, FixedStructure structure)
      : Optimiser(evaluator, stop),
        config_(config),
        structure_(std::move(structure)),
        exchange_(std::make_shared<Exchange>()),
        problem_(ExchangeProblem{exchange_, static_cast<std::size_t>(structure_.dimension())}),
        // One generation per evolve(), state kept between calls (memory), samples
        // clipped into the box, the tolerances off: the run's budget stops it.
        algorithm_(pagmo::cmaes(1, -1, -1, -1, -1, config.cmaes.sigma0, 0.0, 0.0, true, true,
                                static_cast<unsigned>(mix64(config.seed ^ kCmaesPhase) & 0xffffffffu))),
        samples_(problem_) {}

  std::vector<Bacterium> initial_population() override {
    const std::vector<pagmo::vector_double> points = initial_points();
    std::vector<Bacterium> evaluated = evaluate_points(points);
    std::vector<double> f;
    for (const auto& b : evaluated) f.push_back(score(b.result));
    start(points, f);
    return evaluated;
  }

  void next_generation(std::vector<Bacterium>& population, int) override {
    exchange_->recording = true;
    exchange_->points.clear();
    pagmo::algorithm probe = algorithm_;
    probe.evolve(samples_);
    std::vector<Bacterium> evaluated = evaluate_points(exchange_->points);
    exchange_->recording = false;
    exchange_->fitness.clear();
    for (const auto& b : evaluated) exchange_->fitness.push_back(score(b.result));
    exchange_->next = 0;
    exchange_->check_points = true;
    samples_ = algorithm_.evolve(samples_);
    history_.insert(history_.end(), exchange_->fitness.begin(), exchange_->fitness.end());
    if (exchange_->next != exchange_->points.size())
      throw std::logic_error("cmaes: the algorithm asked for fewer points than its copy did");
    std::vector<Bacterium> pool = population;
    for (auto& b : evaluated) pool.push_back(std::move(b));
    population = best_of(std::move(pool), population.size());
  }

  // Every fitness value given to CMA-ES so far, in order, as hex floats.
  std::string save_state() const override {
    std::string s = "quadevo-cmaes-fitness 1 " + std::to_string(history_.size()) + "\n";
    for (double f : history_) s += hex(f) + "\n";
    return s;
  }

  // Replays the recorded fitness: generation 0's points come from our streams,
  // every later generation's from the algorithm itself.
  void load_state(const std::string& text, const std::string& source) override {
    std::istringstream in(text);
    std::string magic;
    int version = 0;
    std::size_t n = 0;
    in >> magic >> version >> n;
    const auto lambda = static_cast<std::size_t>(config_.bp.individuals);
    if (!in || magic != "quadevo-cmaes-fitness" || version != 1 || n < lambda || n % lambda != 0)
      throw_input_error(source, "optimiser_state",
                        "\"quadevo-cmaes-fitness 1 N\" and N fitness values, N a multiple of bp.individuals", "other text");
    std::vector<double> f(n);
    for (double& v : f) {
      std::string word;
      in >> word;
      char* end = nullptr;
      v = std::strtod(word.c_str(), &end);
      if (!in || end == word.c_str() || *end != '\0') throw_input_error(source, "optimiser_state", "a hex float", word);
    }
    start(initial_points(), std::vector<double>(f.begin(), f.begin() + static_cast<long>(lambda)));
    exchange_->recording = false;
    exchange_->check_points = false;
    for (std::size_t at = lambda; at < n; at += lambda) {
      exchange_->fitness.assign(f.begin() + static_cast<long>(at), f.begin() + static_cast<long>(at + lambda));
      exchange_->next = 0;
      samples_ = algorithm_.evolve(samples_);
      history_.insert(history_.end(), exchange_->fitness.begin(), exchange_->fitness.end());
    }
  }

 private:
  // Generation 0: uniform points of the unit box, from our own streams.
  std::vector<pagmo::vector_double> initial_points() const {
    std::vector<pagmo::vector_double> points;
    for (int i = 0; i < config_.bp.individuals; ++i) {
      Rng rng = Rng::stream(config_.seed, {kCmaesPhase, 0, static_cast<std::uint64_t>(i)});
      pagmo::vector_double x(static_cast<std::size_t>(structure_.dimension()));
      for (double& v : x) v = rng.uniform();
      points.push_back(std::move(x));
    }
    return points;
  }

  void start(const std::vector<pagmo::vector_double>& points, const std::vector<double>& fitness) {
    samples_ = pagmo::population(problem_);
    for (std::size_t i = 0; i < points.size(); ++i) samples_.push_back(points[i], {fitness[i]});
    history_ = fitness;
  }

  static double score(const EpisodeResult& r) { return std::isfinite(r.fitness) ? r.fitness : 1e300; }

  std::vector<Bacterium> evaluate_points(const std::vector<pagmo::vector_double>& points) {
    std::vector<Bacterium> out(points.size());
    std::vector<const Genome*> batch;
    for (std::size_t i = 0; i < points.size(); ++i) {
      out[i].genome = structure_.decode(points[i]);
      batch.push_back(&out[i].genome);
    }
    std::vector<EpisodeResult> results;
    evaluate(batch, results);
    for (std::size_t i = 0; i < points.size(); ++i) out[i].result = results[i];
    return out;
  }

  const RunConfig& config_;
  FixedStructure structure_;
  std::shared_ptr<Exchange> exchange_;
  pagmo::problem problem_;
  pagmo::algorithm algorithm_;
  pagmo::population samples_;
  std::vector<double> history_;  // every fitness value given to the algorithm
};

}  // namespace

std::unique_ptr<Optimiser> make_cmaes(const RunConfig& config, BatchEvaluator& evaluator, const std::atomic<bool>* stop) {
  if (config.bp.individuals < 5)
    throw_input_error("bp.individuals", "", "at least 5 with bp.algorithm = \"cmaes\" (pagmo's CMA-ES)",
                      std::to_string(config.bp.individuals));
  return std::make_unique<Cmaes>(config, evaluator, stop,
                                 FixedStructure(load_cmaes_structure(config.cmaes.structure, config.limits), config.limits));
}

Genome load_cmaes_structure(const std::string& structure, const GenomeLimits& limits) {
  if (structure == "paper") return FixedStructure::paper_shape();
  GenomeLimits any = limits;
  any.joints_min = 1;
  any.joints_max = 4;
  any.neurons_min = 1;
  any.neurons_max = 8;
  try {
    return load_genome_file(structure, any);
  } catch (const InputError& e) {
    throw InputError(std::string("cmaes.structure: ") + e.what());
  }
}

}  // namespace quadevo
