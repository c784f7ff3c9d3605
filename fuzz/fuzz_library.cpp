// Controller library JSON, as `quadevo adapt` reads it (genome_file paths
// resolve against a folder that does not exist).
#include "adapt/library.hpp"
#include "fuzz/fuzz_target.hpp"

void quadevo::fuzz::parse(const std::string& bytes) {
  (void)library_from_text(bytes, "fuzz.json", "/nonexistent-quadevo-fuzz");
}
