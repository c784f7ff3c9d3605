#include "core/files.hpp"

#include <csignal>
#include <cstdio>
#include <cstdlib>

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <charconv>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "core/error.hpp"
#include "core/output_error.hpp"

namespace quadevo {

namespace {

// The test hook (files.hpp): stop this process once, at the write named by
// $QUADEVO_TEST_STOP_AT, so that a test can kill or signal it at a known point.
void stop_if_test_hook(const std::filesystem::path& path, bool temporary_written) {
  static const char* const target = std::getenv("QUADEVO_TEST_STOP_AT");
  static bool stopped = false;
  if (!target || !*target || stopped) return;
  std::string want = target;
  const bool want_temporary = want.size() > 4 && want.compare(want.size() - 4, 4, ".tmp") == 0;
  if (want_temporary) want.resize(want.size() - 4);
  if (want_temporary != temporary_written) return;
  const std::string p = path.generic_string();
  if (p != want && !(p.size() > want.size() && p.compare(p.size() - want.size() - 1, std::string::npos, "/" + want) == 0))
    return;
  stopped = true;
  ::raise(SIGSTOP);
}

}  // namespace

void write_file_atomic(const std::filesystem::path& path, const std::string& content) {
  const std::filesystem::path tmp =
      path.string() + ".tmp." + std::to_string(static_cast<long>(::getpid()));
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) throw OutputError(tmp.string() + ": cannot create: " + std::strerror(errno));
  const char* p = content.data();
  std::size_t left = content.size();
  while (left > 0) {
    const ssize_t n = ::write(fd, p, left);
    if (n < 0) {
      if (errno == EINTR) continue;
      const int err = errno;
      ::close(fd);
      ::unlink(tmp.c_str());
      throw OutputError(tmp.string() + ": write failed: " + std::strerror(err));
    }
    p += n;
    left -= static_cast<std::size_t>(n);
  }
  if (::fsync(fd) != 0 || ::close(fd) != 0) {
    const int err = errno;
    ::unlink(tmp.c_str());
    throw OutputError(tmp.string() + ": cannot flush: " + std::strerror(err));
  }
  stop_if_test_hook(path, true);
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    const int err = errno;
    ::unlink(tmp.c_str());
    throw OutputError(path.string() + ": cannot rename into place: " + std::strerror(err));
  }
  stop_if_test_hook(path, false);
}

std::string read_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path.string() + ": cannot open file for reading");
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::string format_number(const char* printf_format, double value) {
  char buf[128];
  std::snprintf(buf, sizeof buf, printf_format, value);
  return buf;
}

std::string format_double(double value) {
  char buf[64];
  const auto res = std::to_chars(buf, buf + sizeof buf, value);
  return std::string(buf, res.ptr);
}

}  // namespace quadevo
