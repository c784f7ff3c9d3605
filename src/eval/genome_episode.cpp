#include "eval/genome_episode.hpp"

#include "genome/expand.hpp"

namespace quadevo {

namespace {

class PlainEpisode final : public GenomeEpisode {
 public:
  explicit PlainEpisode(const World& world) : runner_(world) {}
  EpisodeResult run(const Genome& genome) override { return runner_.run(expand(genome)); }

 private:
  EpisodeRunner runner_;
};

}  // namespace

std::unique_ptr<GenomeEpisode> make_plain_episode(const World& world) { return std::make_unique<PlainEpisode>(world); }

std::unique_ptr<GenomeEpisode> make_genome_episode(const World& world, const GenomeEpisodeFactory& factory) {
  return factory ? factory(world) : make_plain_episode(world);
}

}  // namespace quadevo
