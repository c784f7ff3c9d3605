#pragma once
// A file that cannot be written (a full disk, a read-only directory): the CLI
// prints what() and exits with status 3. What was in place before stays
// (every file is written aside and renamed, docs/reliability.md), so a run
// can be resumed once the disk has room again.
#include <stdexcept>

namespace quadevo {

class OutputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace quadevo
