// Study TOML, as `quadevo study FILE --out DIR` reads it (before any run).
#include "fuzz/fuzz_target.hpp"
#include "study/study.hpp"

void quadevo::fuzz::parse(const std::string& bytes) { (void)parse_study(bytes, "fuzz.toml", "/nonexistent-quadevo-fuzz"); }
