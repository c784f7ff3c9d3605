#pragma once
// pagmo2's CMA-ES as ask and tell, on the unit box: the points of a
// generation are asked for together, scored as one batch by whoever holds
// them, and told back in the same order.
//
// pagmo's cmaes evaluates its samples one fitness call at a time and has no
// batch hook (2.18). The samples of one generation are drawn before any of
// them is evaluated, so ask() runs a copy of the algorithm (its random engine
// included) against a problem that only records the points; tell() runs the
// algorithm itself against a problem that answers from the batch, and checks
// that it asks for exactly the recorded points.
//
// The state worth keeping is every fitness value told (history()), not
// pagmo's serialised object (which holds a scratch vector pagmo never
// initialises, so its bytes would differ between runs): replay() feeds them
// to a fresh algorithm, without evaluating anything, to the same state.
#include <cstddef>
#include <memory>
#include <string>
#include <vector>

namespace quadevo {

class BatchCmaes {
 public:
  using Point = std::vector<double>;  // in [0, 1]^dimension

  // `lambda` points a generation (at least 5), initial step `sigma0` (of the
  // unit box), pagmo's engine seeded with `seed`. Samples are clipped into
  // the box; the tolerances are off (the caller's budget stops it).
  BatchCmaes(std::size_t dimension, std::size_t lambda, double sigma0, unsigned seed);
  ~BatchCmaes();
  BatchCmaes(const BatchCmaes&) = delete;
  BatchCmaes& operator=(const BatchCmaes&) = delete;

  // Generation 0: points the caller chose, with their fitness (lower is better).
  void start(const std::vector<Point>& points, const std::vector<double>& fitness);
  // The next generation's points.
  std::vector<Point> ask();
  // Their fitness, in ask()'s order.
  void tell(const std::vector<double>& fitness);
  // start() with `points` and the first lambda values of `history`, then every
  // later generation told from the rest, without asking.
  void replay(const std::vector<Point>& points, const std::vector<double>& history);

  const std::vector<double>& history() const { return history_; }  // every fitness told, generation 0 first
  std::size_t lambda() const { return lambda_; }

  // history() as text ("quadevo-cmaes-fitness 1 N" and N hex floats), and back:
  // throws InputError naming `source` and `field` for other text or a count
  // that is not a positive multiple of lambda.
  std::string history_text() const;
  std::vector<double> parse_history(const std::string& text, const std::string& source, const std::string& field) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  std::size_t lambda_;
  std::vector<double> history_;
};

}  // namespace quadevo
