#pragma once
// The phenotype cache, an exact lever (docs/performance.md#phenotype-cache):
// a genome whose phenotype key (genome/phenotype.hpp) was simulated before in
// this run's world gets that episode's result instead of a new episode.
// Episodes are deterministic, so the algorithm selects exactly what it would
// without the cache; only the count of simulated episodes changes.
//
// The cache is kept in the run directory as an append-only file of fixed-size
// records, phenotypes.bin; the checkpoint records how many records belong to
// its generation, so a resumed run starts with the cache an uninterrupted run
// had there, and simulates exactly the same episodes.
#include <cstdint>
#include <filesystem>
#include <string>
#include <unordered_map>
#include <vector>

#include "bp/evaluator.hpp"
#include "cpg/params.hpp"
#include "genome/phenotype.hpp"

namespace quadevo {

class PhenotypeCache {
 public:
  struct Entry {
    PhenotypeKey key;
    EpisodeResult result;
  };

  const EpisodeResult* find(const PhenotypeKey& key) const;
  // Ignores a key already present and a result that may not stand for others
  // (!result.network_bounded).
  void insert(const PhenotypeKey& key, const EpisodeResult& result);
  std::size_t size() const { return entries_.size(); }
  const std::vector<Entry>& entries() const { return entries_; }  // in insertion order

  // The file: a 32-byte header ("quadevo-phenotypes", version, the world's
  // fingerprint) and 64-byte records, little-endian.
  // Append the entries [from, size()) to `path` (creating it with its header),
  // and flush them to disk.
  void append_to_file(const std::filesystem::path& path, std::size_t from, std::uint64_t world_fingerprint) const;
  // The first `count` records of `path`; with `cut_back` the file is cut back
  // to them (records past the checkpoint's count are from a generation that
  // never finished). Throws InputError when the file is shorter, or is of
  // another world.
  static PhenotypeCache load_file(const std::filesystem::path& path, std::size_t count,
                                  std::uint64_t world_fingerprint, bool cut_back = true);
  // How many whole records `path` holds (0 when it holds no header).
  static std::size_t records_in_file(const std::filesystem::path& path);

 private:
  std::vector<Entry> entries_;
  std::unordered_map<PhenotypeKey, std::size_t, PhenotypeKeyHash> index_;
};

// A BatchEvaluator in front of another: looks every genome up in the cache,
// simulates each new phenotype once (also when it occurs twice in one batch)
// on `inner`, and records what it simulated. episodes() counts the simulated
// episodes, requested() the genomes asked for.
class CachingEvaluator final : public BatchEvaluator {
 public:
  CachingEvaluator(BatchEvaluator& inner, CouplingMode coupling, PhenotypeCache& cache, bool enabled = true);
  void evaluate(const std::vector<const Genome*>& genomes, std::vector<EpisodeResult>& out) override;
  // A cached result is exact, so it answers whatever the bound; a shared
  // simulation takes the largest bound of its copies; a raced result is not cached.
  void evaluate_bounded(const std::vector<const Genome*>& genomes, const std::vector<double>& bounds,
                        std::vector<EpisodeResult>& out) override;
  int workers() const override { return inner_.workers(); }
  double idle_worker_seconds() const override { return inner_.idle_worker_seconds(); }
  std::int64_t requested() const { return requested_; }

 private:
  BatchEvaluator& inner_;
  CouplingMode coupling_;
  bool enabled_;
  PhenotypeCache& cache_;
  std::int64_t requested_ = 0;
  // Scratch, reused across batches.
  std::vector<PhenotypeKey> keys_;
  std::vector<int> slot_;  // per genome: index into the simulated sub-batch, or -1 (cached)
  std::vector<const Genome*> batch_;
  std::vector<EpisodeResult> results_;
  std::vector<std::size_t> again_;     // repeats of unbounded results, simulated on their own
  std::vector<const Genome*> repeats_;
  std::vector<EpisodeResult> repeat_results_;
  std::unordered_map<PhenotypeKey, int, PhenotypeKeyHash> in_batch_;
  std::vector<double> batch_bounds_, repeat_bounds_;

  void run_batch(const std::vector<const Genome*>& genomes, const std::vector<double>* bounds, std::vector<EpisodeResult>& out);
};

}  // namespace quadevo
