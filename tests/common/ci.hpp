#pragma once
// Skips must not hide a missing setup: under CI (CI=true, as .ci/run sees it)
// a test whose tools are absent fails instead of skipping.
#include <cstdlib>
#include <cstring>

#include <gtest/gtest.h>

namespace quadevo::test {

inline bool under_ci() {
  const char* ci = std::getenv("CI");
  return ci && (std::strcmp(ci, "true") == 0 || std::strcmp(ci, "1") == 0);
}

}  // namespace quadevo::test

// Skip the test for `why`, or fail it under CI. Use as a statement: it returns.
#define QUADEVO_SKIP_UNLESS_CI(why)                                                     \
  do {                                                                                  \
    if (::quadevo::test::under_ci()) GTEST_FAIL() << "CI=true, so not skipped: " << why; \
    GTEST_SKIP() << why;                                                                \
  } while (0)
