#include "bp/phenotype_cache.hpp"

#include <cmath>

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <string>

#include "core/error.hpp"
#include "core/output_error.hpp"

namespace quadevo {

namespace fs = std::filesystem;

namespace {

constexpr char kMagic[20] = "quadevo-phenotypes";  // 18 chars + NUL, padded to 20
constexpr std::uint32_t kVersion = 1;
constexpr std::size_t kHeaderBytes = 32;
constexpr std::size_t kRecordBytes = 64;

enum : std::uint32_t { kFell = 1, kDiverged = 2 };

void put64(unsigned char* p, std::uint64_t x) {
  for (int i = 0; i < 8; ++i) p[i] = static_cast<unsigned char>(x >> (8 * i));
}
std::uint64_t get64(const unsigned char* p) {
  std::uint64_t x = 0;
  for (int i = 0; i < 8; ++i) x |= static_cast<std::uint64_t>(p[i]) << (8 * i);
  return x;
}
void putd(unsigned char* p, double d) {
  std::uint64_t x;
  std::memcpy(&x, &d, 8);
  put64(p, x);
}
double getd(const unsigned char* p) {
  const std::uint64_t x = get64(p);
  double d;
  std::memcpy(&d, &x, 8);
  return d;
}

void encode(const PhenotypeCache::Entry& e, unsigned char* p) {
  put64(p, e.key.hi);
  put64(p + 8, e.key.lo);
  const EpisodeResult& r = e.result;
  putd(p + 16, r.fitness);
  putd(p + 24, r.tilt);
  putd(p + 32, r.remaining);
  putd(p + 40, r.distance);
  putd(p + 48, r.sim_seconds);
  const auto samples = static_cast<std::uint32_t>(r.samples);
  const std::uint32_t flags = (r.fell ? kFell : 0u) | (r.diverged ? kDiverged : 0u);
  put64(p + 56, static_cast<std::uint64_t>(samples) | (static_cast<std::uint64_t>(flags) << 32));
}

PhenotypeCache::Entry decode(const unsigned char* p) {
  PhenotypeCache::Entry e;
  e.key = {get64(p), get64(p + 8)};
  EpisodeResult& r = e.result;
  r.fitness = getd(p + 16);
  r.tilt = getd(p + 24);
  r.remaining = getd(p + 32);
  r.distance = getd(p + 40);
  r.sim_seconds = getd(p + 48);
  const std::uint64_t last = get64(p + 56);
  r.samples = static_cast<int>(static_cast<std::uint32_t>(last));
  const auto flags = static_cast<std::uint32_t>(last >> 32);
  r.fell = (flags & kFell) != 0;
  r.diverged = (flags & kDiverged) != 0;
  return e;
}

void header(unsigned char* p, std::uint64_t world_fingerprint) {
  std::memset(p, 0, kHeaderBytes);
  std::memcpy(p, kMagic, sizeof kMagic);
  put64(p + 20, kVersion);           // bytes 20..23: the version (its upper half is overwritten next)
  put64(p + 24, world_fingerprint);  // bytes 24..31
}

[[noreturn]] void io_error(const fs::path& path, const char* what) {
  throw OutputError(path.string() + ": " + what + ": " + std::strerror(errno));
}

}  // namespace

const EpisodeResult* PhenotypeCache::find(const PhenotypeKey& key) const {
  const auto it = index_.find(key);
  return it == index_.end() ? nullptr : &entries_[it->second].result;
}

void PhenotypeCache::insert(const PhenotypeKey& key, const EpisodeResult& result) {
  if (!result.network_bounded) return;
  if (index_.emplace(key, entries_.size()).second) entries_.push_back({key, result});
}

void PhenotypeCache::append_to_file(const fs::path& path, std::size_t from, std::uint64_t world_fingerprint) const {
  const bool fresh = !fs::exists(path);
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
  if (fd < 0) io_error(path, "cannot open the phenotype cache");
  const std::size_t at = fresh ? kHeaderBytes : 0;
  std::basic_string<unsigned char> buf(at + (entries_.size() - from) * kRecordBytes, 0);
  if (fresh) header(buf.data(), world_fingerprint);
  for (std::size_t i = from; i < entries_.size(); ++i) encode(entries_[i], buf.data() + at + (i - from) * kRecordBytes);
  std::size_t done = 0;
  while (done < buf.size()) {
    const ssize_t k = ::write(fd, buf.data() + done, buf.size() - done);
    if (k < 0 && errno == EINTR) continue;
    if (k <= 0) {
      ::close(fd);
      io_error(path, "cannot write the phenotype cache");
    }
    done += static_cast<std::size_t>(k);
  }
  if (::fsync(fd) != 0) {
    ::close(fd);
    io_error(path, "cannot flush the phenotype cache");
  }
  ::close(fd);
}

PhenotypeCache PhenotypeCache::load_file(const fs::path& path, std::size_t count, std::uint64_t world_fingerprint,
                                         bool cut_back) {
  PhenotypeCache cache;
  if (count == 0 && !fs::exists(path)) return cache;
  std::ifstream in(path, std::ios::binary);
  if (!in) throw_input_error(path.string(), "", "the run's phenotype cache (" + std::to_string(count) + " records)", "no readable file");
  std::vector<unsigned char> head(kHeaderBytes);
  in.read(reinterpret_cast<char*>(head.data()), static_cast<std::streamsize>(kHeaderBytes));
  std::vector<unsigned char> want(kHeaderBytes);
  header(want.data(), world_fingerprint);
  if (!in || std::memcmp(head.data(), want.data(), 24) != 0)
    throw_input_error(path.string(), "header", "\"quadevo-phenotypes\" version 1", "another file");
  if (std::memcmp(head.data() + 24, want.data() + 24, 8) != 0)
    throw_input_error(path.string(), "header", "the phenotype cache of this run's world (config.toml)",
                      "the cache of another world");
  // A count the file cannot hold is refused before anything is reserved for it.
  const std::uintmax_t bytes = fs::file_size(path);
  if ((bytes - kHeaderBytes) / kRecordBytes < count)
    throw_input_error(path.string(), "records", std::to_string(count) + " records (checkpoint.json)",
                      std::to_string((bytes - kHeaderBytes) / kRecordBytes));
  std::vector<unsigned char> rec(kRecordBytes);
  cache.entries_.reserve(count);
  for (std::size_t i = 0; i < count; ++i) {
    in.read(reinterpret_cast<char*>(rec.data()), static_cast<std::streamsize>(kRecordBytes));
    if (!in)
      throw_input_error(path.string(), "records", std::to_string(count) + " records (checkpoint.json)",
                        std::to_string(i));
    const Entry e = decode(rec.data());
    cache.index_.emplace(e.key, cache.entries_.size());
    cache.entries_.push_back(e);
  }
  in.close();
  const auto size = static_cast<std::uintmax_t>(kHeaderBytes + count * kRecordBytes);
  if (cut_back && fs::file_size(path) != size) fs::resize_file(path, size);
  return cache;
}

std::size_t PhenotypeCache::records_in_file(const fs::path& path) {
  std::error_code ec;
  const std::uintmax_t bytes = fs::file_size(path, ec);
  if (ec || bytes < kHeaderBytes) return 0;
  return static_cast<std::size_t>((bytes - kHeaderBytes) / kRecordBytes);
}

CachingEvaluator::CachingEvaluator(BatchEvaluator& inner, CouplingMode coupling, PhenotypeCache& cache, bool enabled)
    : inner_(inner), coupling_(coupling), enabled_(enabled), cache_(cache) {}

void CachingEvaluator::evaluate(const std::vector<const Genome*>& genomes, std::vector<EpisodeResult>& out) {
  run_batch(genomes, nullptr, out);
}

void CachingEvaluator::evaluate_bounded(const std::vector<const Genome*>& genomes, const std::vector<double>& bounds,
                                        std::vector<EpisodeResult>& out) {
  run_batch(genomes, &bounds, out);
}

void CachingEvaluator::run_batch(const std::vector<const Genome*>& genomes, const std::vector<double>* bounds,
                                 std::vector<EpisodeResult>& out) {
  const std::size_t n = genomes.size();
  // The inner evaluator, with the bounds of `batch` when there are any.
  auto inner = [&](const std::vector<const Genome*>& batch, const std::vector<double>& batch_bounds, std::vector<EpisodeResult>& results) {
    if (bounds) inner_.evaluate_bounded(batch, batch_bounds, results);
    else inner_.evaluate(batch, results);
  };
  if (!enabled_) {
    if (bounds) inner_.evaluate_bounded(genomes, *bounds, out);
    else inner_.evaluate(genomes, out);
    requested_ += static_cast<std::int64_t>(n);
    episodes_ += static_cast<std::int64_t>(n);
    return;
  }
  keys_.resize(n);
  slot_.assign(n, -1);
  batch_.clear();
  batch_bounds_.clear();
  in_batch_.clear();
  for (std::size_t k = 0; k < n; ++k) {
    keys_[k] = phenotype_key(*genomes[k], coupling_);
    if (cache_.find(keys_[k])) continue;
    const auto [it, fresh] = in_batch_.emplace(keys_[k], static_cast<int>(batch_.size()));
    const double bound = bounds ? (*bounds)[k] : INFINITY;
    if (fresh) {
      batch_.push_back(genomes[k]);
      batch_bounds_.push_back(bound);
    } else {
      // One simulation for several copies: raced only where none of them could be selected.
      double& shared = batch_bounds_[static_cast<std::size_t>(it->second)];
      shared = std::max(shared, bound);
    }
    slot_[k] = it->second;
  }
  if (!batch_.empty()) inner(batch_, batch_bounds_, results_);
  std::int64_t simulated = static_cast<std::int64_t>(batch_.size());
  out.resize(n);
  for (std::size_t k = 0; k < n; ++k)
    out[k] = slot_[k] >= 0 ? results_[static_cast<std::size_t>(slot_[k])] : *cache_.find(keys_[k]);
  // A repeat within the batch whose first copy's network did not stay bounded
  // may differ from it after all: simulate it on its own.
  again_.clear();
  repeats_.clear();
  repeat_bounds_.clear();
  for (std::size_t k = 0; k < n; ++k) {
    if (slot_[k] < 0 || out[k].network_bounded) continue;
    if (genomes[k] == batch_[static_cast<std::size_t>(slot_[k])]) continue;  // it is that copy
    again_.push_back(k);
    repeats_.push_back(genomes[k]);
    repeat_bounds_.push_back(bounds ? (*bounds)[k] : INFINITY);
  }
  if (!repeats_.empty()) {
    inner(repeats_, repeat_bounds_, repeat_results_);
    for (std::size_t i = 0; i < again_.size(); ++i) out[again_[i]] = repeat_results_[i];
    simulated += static_cast<std::int64_t>(repeats_.size());
  }
  // Insert in batch order, after the batch: the cache's content never depends
  // on which worker finished first.
  for (std::size_t k = 0; k < n; ++k)
    if (slot_[k] >= 0 && !results_[static_cast<std::size_t>(slot_[k])].raced)
      cache_.insert(keys_[k], results_[static_cast<std::size_t>(slot_[k])]);
  requested_ += static_cast<std::int64_t>(n);
  episodes_ += simulated;
}

}  // namespace quadevo
