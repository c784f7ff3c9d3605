// CMA-ES on a fixed structure, from pagmo2 (docs/optimisers.md#cma-es), asked
// and told through BatchCmaes (bp/batch_cmaes.hpp), so that each generation's
// samples are evaluated as one batch by our evaluator.
//
// The checkpoint keeps every fitness value CMA-ES was given; a resume replays
// the algorithm on them, without physics, to the same state.
#include <cmath>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "bp/batch_cmaes.hpp"
#include "bp/optimisers_impl.hpp"
#include "core/error.hpp"
#include "genome/json.hpp"

namespace quadevo {

namespace {

class Cmaes final : public Optimiser {
 public:
  Cmaes(const RunConfig& config, BatchEvaluator& evaluator, const std::atomic<bool>* stop, FixedStructure structure)
      : Optimiser(evaluator, stop),
        config_(config),
        structure_(std::move(structure)),
        cmaes_(static_cast<std::size_t>(structure_.dimension()), static_cast<std::size_t>(config.bp.individuals),
               config.cmaes.sigma0, static_cast<unsigned>(mix64(config.seed ^ kCmaesPhase) & 0xffffffffu)) {}

  std::vector<Bacterium> initial_population() override {
    const std::vector<BatchCmaes::Point> points = initial_points();
    std::vector<Bacterium> evaluated = evaluate_points(points);
    std::vector<double> f;
    for (const auto& b : evaluated) f.push_back(score(b.result));
    cmaes_.start(points, f);
    return evaluated;
  }

  void next_generation(std::vector<Bacterium>& population, int) override {
    std::vector<Bacterium> evaluated = evaluate_points(cmaes_.ask());
    std::vector<double> f;
    for (const auto& b : evaluated) f.push_back(score(b.result));
    cmaes_.tell(f);
    std::vector<Bacterium> pool = population;
    for (auto& b : evaluated) pool.push_back(std::move(b));
    population = best_of(std::move(pool), population.size());
  }

  // Every fitness value given to CMA-ES so far, in order, as hex floats.
  std::string save_state() const override { return cmaes_.history_text(); }

  // Replays the recorded fitness: generation 0's points come from our streams,
  // every later generation's from the algorithm itself.
  void load_state(const std::string& text, const std::string& source) override {
    cmaes_.replay(initial_points(), cmaes_.parse_history(text, source, "optimiser_state"));
  }

 private:
  // Generation 0: uniform points of the unit box, from our own streams.
  std::vector<BatchCmaes::Point> initial_points() const {
    std::vector<BatchCmaes::Point> points;
    for (int i = 0; i < config_.bp.individuals; ++i) {
      Rng rng = Rng::stream(config_.seed, {kCmaesPhase, 0, static_cast<std::uint64_t>(i)});
      BatchCmaes::Point x(static_cast<std::size_t>(structure_.dimension()));
      for (double& v : x) v = rng.uniform();
      points.push_back(std::move(x));
    }
    return points;
  }

  static double score(const EpisodeResult& r) { return std::isfinite(r.fitness) ? r.fitness : 1e300; }

  std::vector<Bacterium> evaluate_points(const std::vector<BatchCmaes::Point>& points) {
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
  BatchCmaes cmaes_;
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
