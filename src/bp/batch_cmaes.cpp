// libpagmo is built without ASan, where Eigen takes glibc's malloc as aligned.
// Under ASan Eigen would switch to its own aligned allocator in the inline
// parts of pagmo compiled here, and libpagmo would free() those blocks.
#if defined(__SANITIZE_ADDRESS__) && !defined(EIGEN_MALLOC_ALREADY_ALIGNED)
#define EIGEN_MALLOC_ALREADY_ALIGNED 1
#endif

#include "bp/batch_cmaes.hpp"

#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <stdexcept>
#include <utility>

#include <pagmo/algorithm.hpp>
#include <pagmo/algorithms/cmaes.hpp>
#include <pagmo/population.hpp>
#include <pagmo/problem.hpp>

#include "core/error.hpp"

namespace quadevo {

namespace {

// Shared by the copies pagmo makes of the problem.
struct Exchange {
  bool recording = true;
  std::vector<pagmo::vector_double> points;  // recorded, in the order asked
  std::vector<double> fitness;                // the answers, same order
  std::size_t next = 0;
  bool check_points = true;  // false while replay() feeds recorded fitness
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

}  // namespace

struct BatchCmaes::Impl {
  std::shared_ptr<Exchange> exchange;
  pagmo::problem problem;
  pagmo::algorithm algorithm;
  pagmo::population samples;

  Impl(std::size_t dimension, double sigma0, unsigned seed)
      : exchange(std::make_shared<Exchange>()),
        problem(ExchangeProblem{exchange, dimension}),
        // One generation per evolve(), state kept between calls (memory).
        algorithm(pagmo::cmaes(1, -1, -1, -1, -1, sigma0, 0.0, 0.0, true, true, seed)),
        samples(problem) {}
};

BatchCmaes::BatchCmaes(std::size_t dimension, std::size_t lambda, double sigma0, unsigned seed)
    : impl_(std::make_unique<Impl>(dimension, sigma0, seed)), lambda_(lambda) {
  if (lambda < 5) throw std::logic_error("BatchCmaes: pagmo's CMA-ES needs at least 5 points a generation");
}

BatchCmaes::~BatchCmaes() = default;

void BatchCmaes::start(const std::vector<Point>& points, const std::vector<double>& fitness) {
  if (points.size() != lambda_ || fitness.size() != lambda_) throw std::logic_error("BatchCmaes::start: lambda points expected");
  impl_->samples = pagmo::population(impl_->problem);
  for (std::size_t i = 0; i < points.size(); ++i) impl_->samples.push_back(points[i], {fitness[i]});
  history_ = fitness;
}

std::vector<BatchCmaes::Point> BatchCmaes::ask() {
  Exchange& e = *impl_->exchange;
  e.recording = true;
  e.points.clear();
  pagmo::algorithm probe = impl_->algorithm;
  probe.evolve(impl_->samples);
  return e.points;
}

void BatchCmaes::tell(const std::vector<double>& fitness) {
  Exchange& e = *impl_->exchange;
  if (fitness.size() != e.points.size()) throw std::logic_error("BatchCmaes::tell: one fitness per point asked for");
  e.recording = false;
  e.fitness = fitness;
  e.next = 0;
  e.check_points = true;
  impl_->samples = impl_->algorithm.evolve(impl_->samples);
  if (e.next != e.points.size()) throw std::logic_error("cmaes: the algorithm asked for fewer points than its copy did");
  history_.insert(history_.end(), fitness.begin(), fitness.end());
}

void BatchCmaes::replay(const std::vector<Point>& points, const std::vector<double>& history) {
  if (history.size() < lambda_ || history.size() % lambda_ != 0)
    throw std::logic_error("BatchCmaes::replay: a positive multiple of lambda values expected");
  start(points, std::vector<double>(history.begin(), history.begin() + static_cast<long>(lambda_)));
  Exchange& e = *impl_->exchange;
  e.recording = false;
  e.check_points = false;
  for (std::size_t at = lambda_; at < history.size(); at += lambda_) {
    e.fitness.assign(history.begin() + static_cast<long>(at), history.begin() + static_cast<long>(at + lambda_));
    e.next = 0;
    impl_->samples = impl_->algorithm.evolve(impl_->samples);
    history_.insert(history_.end(), e.fitness.begin(), e.fitness.end());
  }
}

std::string BatchCmaes::history_text() const {
  std::string s = "quadevo-cmaes-fitness 1 " + std::to_string(history_.size()) + "\n";
  for (double f : history_) s += hex(f) + "\n";
  return s;
}

std::vector<double> BatchCmaes::parse_history(const std::string& text, const std::string& source,
                                              const std::string& field) const {
  std::istringstream in(text);
  std::string magic;
  int version = 0;
  std::size_t n = 0;
  in >> magic >> version >> n;
  if (!in || magic != "quadevo-cmaes-fitness" || version != 1 || n < lambda_ || n % lambda_ != 0)
    throw_input_error(source, field,
                      "\"quadevo-cmaes-fitness 1 N\" and N fitness values, N a positive multiple of " +
                          std::to_string(lambda_) + " (the points a generation)",
                      "other text");
  std::vector<double> f(n);
  for (double& v : f) {
    std::string word;
    in >> word;
    char* end = nullptr;
    v = std::strtod(word.c_str(), &end);
    if (!in || end == word.c_str() || *end != '\0') throw_input_error(source, field, "a hex float", word);
  }
  return f;
}

}  // namespace quadevo
