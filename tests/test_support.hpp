#pragma once
// Helpers shared by the tests: data files, seeded random joint states, temporary folders.

#include <filesystem>
#include <functional>
#include <fstream>
#include <random>
#include <sstream>
#include <string>

#include <Eigen/Core>
#include <gtest/gtest.h>

#include "core/error.hpp"

namespace wearplace::testing {

inline std::string source_path(const std::string& relative) { return std::string(WEARPLACE_SOURCE_DIR) + "/" + relative; }

inline std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

inline void write_text(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
}

// the message of the InputError that f throws; a test failure if it throws none
inline std::string input_error_message(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "expected an InputError";
  return {};
}

// a fresh, empty folder under the system temp dir, removed with the object
class TempDir {
 public:
  explicit TempDir(const std::string& tag) {
    std::random_device rd;
    path_ = std::filesystem::temp_directory_path() / ("wearplace-test-" + tag + "-" + std::to_string(rd()));
    std::filesystem::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  std::string file(const std::string& name) const { return (path_ / name).string(); }
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

// seeded uniform values in [-range, range]
class RandomStates {
 public:
  explicit RandomStates(unsigned seed) : engine_(seed) {}
  Eigen::VectorXd uniform(int n, double range) {
    std::uniform_real_distribution<double> d(-range, range);
    Eigen::VectorXd v(n);
    for (int i = 0; i < n; ++i) v[i] = d(engine_);
    return v;
  }

 private:
  std::mt19937_64 engine_;
};

// |a - b|_inf / max(|b|_inf, floor): a relative error that stays meaningful near zero torque
inline double relative_error(const Eigen::VectorXd& a, const Eigen::VectorXd& b, double floor = 1.0) {
  return (a - b).lpNorm<Eigen::Infinity>() / std::max(b.lpNorm<Eigen::Infinity>(), floor);
}

}  // namespace wearplace::testing
