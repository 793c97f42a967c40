#pragma once
// An output folder written all at once (docs/conventions.md, Outputs): files go to a fresh sibling folder, which
// replaces the target only when everything is written, so a failed or interrupted run leaves the
// previous output as it was. Only a folder this tool created (it holds a marker file) is replaced; a
// non-empty folder without the marker is refused. While one run writes a folder, a second one is
// refused (an advisory lock on `.<name>.lock` beside it).

#include <filesystem>
#include <functional>
#include <ostream>
#include <string>
#include <vector>

namespace wearplace::io {

inline constexpr const char* kOutputMarker = ".wearplace-output";

class OutputFolder {
 public:
  // Throws InputError (exit code 2) for a target that is a file or a non-empty folder without the
  // marker; OutputError (exit code 4) when the staging folder cannot be made.
  explicit OutputFolder(const std::string& target);
  ~OutputFolder();  // removes the staging folder unless committed
  OutputFolder(const OutputFolder&) = delete;
  OutputFolder& operator=(const OutputFolder&) = delete;

  const std::string& target() const { return target_; }
  const std::string& staging() const { return staging_; }
  // writes staging/name (subfolders made as needed); OutputError on failure
  void write(const std::string& name, const std::string& content) const;
  // the same, the content streamed by `fill`
  void write_with(const std::string& name, const std::function<void(std::ostream&)>& fill) const;
  // copies the target's files into the staging folder, for a command that adds to a committed folder
  // (`compare`): the commit then swaps in the old files with the new ones
  void carry_over() const;
  // removes staging/name, if there
  void remove(const std::string& name) const;
  // swaps the staging folder in place of the target
  void commit();
  // what opening the folder cleaned up (staging folders of dead runs), for the run's notes
  const std::vector<std::string>& notes() const { return notes_; }

 private:
  void remove_stale_staging(const std::filesystem::path& parent);
  std::string target_, staging_;
  bool committed_ = false;
  std::vector<std::string> notes_;
  int lock_fd_ = -1;
};

// 64-bit FNV-1a of a file's bytes as 16 hex digits ("" when unreadable).
std::string file_hash(const std::string& path);
std::string text_hash(const std::string& text);

}  // namespace wearplace::io
