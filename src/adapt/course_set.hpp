#pragma once
// Course sets (docs/adaptive.md#course-sets): named courses, each a terrain
// template and the terrain seeds it is walked on, read from a TOML file
// (courses/train.toml, validation.toml, test.toml). A set is what
// `quadevo adapt --courses FILE[#SET]` walks, one episode per (course, seed);
// fixing the sets in files keeps the seeds that choose settings apart from
// the seeds that report them.
#include <cstdint>
#include <string>
#include <vector>

namespace quadevo {

struct Course {
  std::string name;      // e.g. "A"
  std::string terrain;   // a terrain spec with {seed} or {seed+N} where a seed goes
  std::vector<std::uint64_t> seeds;
};

// One episode of a set: a course on one seed, the template filled in.
struct CourseEpisode {
  int course = 0;         // index into CourseSet::courses
  std::uint64_t seed = 0; // the terrain seed, also the episode's seed (solver and sensor noise)
  std::string terrain;    // the filled-in, canonical spec
  double seconds = 60.0;  // s, the set's episode length
};

struct CourseSet {
  std::string file;      // where it was read
  std::string name;      // the set's name ("train", ...)
  double seconds = 60.0; // s, every episode's length
  std::vector<Course> courses;
  std::vector<CourseEpisode> episodes;  // every (course, seed), course-major, seeds in the file's order
};

// `template_text` with every {seed} replaced by `seed` and every {seed+N} by
// seed + N (N a non-negative integer). Throws InputError naming `where` for
// another placeholder or an unclosed brace.
std::string fill_course_seed(const std::string& template_text, std::uint64_t seed, const std::string& where);

// Reads "FILE" or "FILE#SET". A file holds one set (top-level `set`,
// `seconds` and [[course]] tables) or several ([NAME] tables of those keys,
// one picked by #SET). Every course's terrain is filled in and parsed for
// every seed here (CourseSet::episodes), so a bad template stops here. Throws InputError naming the file and the field.
CourseSet load_course_set(const std::string& file_and_set);

}  // namespace quadevo
