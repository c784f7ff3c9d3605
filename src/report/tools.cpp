#include "report/tools.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "core/error.hpp"
#include "core/files.hpp"

extern char** environ;

namespace quadevo::report {

namespace fs = std::filesystem;

std::optional<fs::path> find_program(const std::string& name) {
  const char* path = std::getenv("PATH");
  if (!path) return std::nullopt;
  std::stringstream ss(path);
  std::string dir;
  while (std::getline(ss, dir, ':')) {
    if (dir.empty()) continue;
    const fs::path p = fs::path(dir) / name;
    if (::access(p.c_str(), X_OK) == 0 && fs::is_regular_file(p)) return p;
  }
  return std::nullopt;
}

void require_programs(const std::vector<std::string>& names) {
  std::string missing;
  for (const std::string& n : names) {
    if (find_program(n)) continue;
    const std::string pkg = n == "gnuplot" ? "gnuplot-nox" : n == "dot" ? "graphviz" : n;
    if (!missing.empty()) missing += ", ";
    missing += n + " (Debian package " + pkg + ")";
  }
  if (!missing.empty()) {
    throw InputError("report: expected the renderers on PATH, got none for " + missing +
                     ": install them with `bash scripts/setup.sh` or `apt-get install gnuplot-nox graphviz`");
  }
}

int run_program(const std::vector<std::string>& argv, const fs::path& cwd, std::string* output) {
  if (argv.empty()) return -1;
  const fs::path log = fs::temp_directory_path() / ("quadevo-report-" + std::to_string(::getpid()) + ".log");
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&actions, 1, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
  posix_spawn_file_actions_adddup2(&actions, 1, 2);
  posix_spawn_file_actions_addchdir_np(&actions, cwd.c_str());
  std::vector<char*> args;
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  pid_t pid = 0;
  const int rc = posix_spawnp(&pid, args[0], &actions, nullptr, args.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  int status = -1;
  if (rc == 0) {
    int ws = 0;
    while (::waitpid(pid, &ws, 0) < 0) {
      if (errno != EINTR) break;
    }
    status = WIFEXITED(ws) ? WEXITSTATUS(ws) : -1;
  }
  if (output) {
    std::ifstream in(log);
    std::stringstream buf;
    buf << in.rdbuf();
    *output = rc == 0 ? buf.str() : std::string("could not start ") + argv[0];
  }
  std::error_code ec;
  fs::remove(log, ec);
  return status;
}

namespace {

void run_or_throw(const std::vector<std::string>& argv, const fs::path& dir, const std::string& what) {
  std::string out;
  const int status = run_program(argv, dir, &out);
  if (status != 0) {
    throw std::runtime_error(what + " failed (exit status " + std::to_string(status) + "): " + out);
  }
}

}  // namespace

void render_gnuplot(const fs::path& dir, const std::string& stem, int width, int height, bool png) {
  const std::string size = std::to_string(width) + "," + std::to_string(height);
  const std::string gp = stem + ".gp";
  run_or_throw({"gnuplot", "-e",
                "set terminal svg size " + size + " dynamic enhanced font 'Sans,12' background rgb 'white'; "
                "set output '" + stem + ".svg'",
                gp},
               dir, "gnuplot " + gp + " (svg)");
  if (!png) return;
  run_or_throw({"gnuplot", "-e",
                "set terminal pngcairo size " + size + " enhanced font 'Sans,10' background rgb 'white'; "
                "set output '" + stem + ".png'",
                gp},
               dir, "gnuplot " + gp + " (png)");
}

void render_dot(const fs::path& dir, const std::string& stem) {
  run_or_throw({"dot", "-Tsvg", stem + ".dot", "-o", stem + ".svg"}, dir, "dot " + stem + ".dot (svg)");
  run_or_throw({"dot", "-Tpng", "-Gdpi=80", stem + ".dot", "-o", stem + ".png"}, dir, "dot " + stem + ".dot (png)");
}

}  // namespace quadevo::report
