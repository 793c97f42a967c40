#pragma once
// The embedded default study (examples/ur3-paper/study.yaml and its five paths, built into the binary):
// what `wearplace` runs with no arguments, from any working directory.

#include <string>

namespace wearplace::app {

// Writes the study and its paths into a fresh temporary folder (removed on destruction).
class DefaultStudy {
 public:
  DefaultStudy();
  ~DefaultStudy();
  DefaultStudy(const DefaultStudy&) = delete;
  DefaultStudy& operator=(const DefaultStudy&) = delete;
  const std::string& study_file() const { return study_; }

 private:
  std::string root_, study_;
};

}  // namespace wearplace::app
