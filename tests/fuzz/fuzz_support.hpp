#pragma once
// What every fuzz target shares (tests/fuzz/README.md): the input is written to a file of the reader's
// kind in a folder of this process's own, and read as the command would read it. An InputError is the
// answer bad input should get; any other exception is a finding, and so libFuzzer is told by an abort
// (crashes, hangs and leaks it finds by itself).

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include <unistd.h>

#include "core/error.hpp"

namespace wearplace::fuzz {

// (removed when the run ends; a crash leaves it, beside libFuzzer's artifact)
inline const std::string& scratch_dir() {
  static const std::string dir = [] {
    std::filesystem::path d = std::filesystem::temp_directory_path() / ("wearplace-fuzz-" + std::to_string(::getpid()));
    std::filesystem::create_directories(d);
    return d.string();
  }();
  // (registered after `dir` is made, so it runs before `dir` is destroyed)
  static const bool removed_at_exit = std::atexit([] {
    std::error_code ec;
    std::filesystem::remove_all(scratch_dir(), ec);
  }) == 0;
  (void)removed_at_exit;
  return dir;
}

inline std::string write_input(const std::uint8_t* data, std::size_t size, const std::string& name) {
  const std::string path = scratch_dir() + "/" + name;
  std::ofstream(path, std::ios::binary | std::ios::trunc).write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  return path;
}

// Runs `read` and sorts what it throws: InputError expected, anything else a finding.
template <class Read>
void expect_only_input_errors(Read read) {
  try {
    read();
  } catch (const InputError&) {
  } catch (const std::exception& e) {
    std::fprintf(stderr, "finding: not an InputError: %s\n", e.what());
    std::abort();
  }
}

}  // namespace wearplace::fuzz
