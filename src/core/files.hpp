#pragma once
// File helpers. Every output file is written aside and renamed into place, so a
// kill never leaves a torn file.
#include <filesystem>
#include <string>

namespace quadevo {

// Write `content` to `path` atomically: write path.tmp.<pid>, fsync, rename.
// Throws std::runtime_error on an I/O failure.
// Test hook: with $QUADEVO_TEST_STOP_AT=NAME the process stops itself
// (SIGSTOP) once, right after the first file whose path ends in /NAME is in
// place; NAME.tmp stops it with that file's temporary written but not yet
// renamed. Tests use it to kill or interrupt a run at a known point.
void write_file_atomic(const std::filesystem::path& path, const std::string& content);

// Read a whole file; throws InputError naming the file if it cannot be read.
std::string read_file(const std::filesystem::path& path);

// Shortest decimal text that parses back to exactly the same double.
std::string format_double(double value);
// One number through a printf format with one double conversion, e.g. "%.2f m".
std::string format_number(const char* printf_format, double value);

}  // namespace quadevo
