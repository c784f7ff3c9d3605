// Genome JSON, as `quadevo simulate` and `genome check` read it.
#include "fuzz/fuzz_target.hpp"
#include "genome/expand.hpp"
#include "genome/json.hpp"

void quadevo::fuzz::parse(const std::string& bytes) {
  const GenomeDocument doc = genome_document_from_text(bytes, "fuzz.json", GenomeLimits{});
  (void)expand(doc.genome);  // a genome that passed must expand
}
