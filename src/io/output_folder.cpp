#include "io/output_folder.hpp"

#include <cstdio>

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <signal.h>

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <cstring>

#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

#include <fmt/format.h>

#include "core/error.hpp"
#include "core/fault.hpp"
#include "io/read_file.hpp"

namespace wearplace::io {

namespace fs = std::filesystem;

namespace {
// One spelling per folder, for the lock, the staging folder and the commit: "out/", "out/." and
// "./out" are "out"; ".", ".." and "a/.." name the folder they stand for by its absolute path.
std::string folder_name(const std::string& target) {
  fs::path p = fs::path(target).lexically_normal();
  if (!p.has_filename() && p.has_parent_path() && p != p.root_path()) p = p.parent_path();
  if (p.empty() || p == "." || p == ".." || p.filename() == "..") {
    p = fs::absolute(p).lexically_normal();
    if (!p.has_filename() && p != p.root_path()) p = p.parent_path();
  }
  return p.string();
}
}  // namespace

OutputFolder::OutputFolder(const std::string& target) : target_(folder_name(target)) {
  std::error_code ec;
  if (fs::exists(target_, ec)) {
    if (!fs::is_directory(target_, ec))
      throw InputError(Problem{{"", 0, 0, "--out"}, fmt::format("'{}' is a file, not a folder", target_), "give a folder for --out"});
    const bool empty = fs::is_empty(target_, ec);
    if (!empty && !fs::exists(fs::path(target_) / kOutputMarker, ec))
      throw InputError(Problem{{"", 0, 0, "--out"},
                               fmt::format("'{}' is not empty and was not written by wearplace (no {} in it); it is left alone",
                                           target_, kOutputMarker),
                               "give an empty or new folder for --out"});
  }
  const fs::path parent = fs::path(target_).parent_path().empty() ? fs::path(".") : fs::path(target_).parent_path();
  fs::create_directories(parent, ec);
  // one writer per folder: an advisory lock on a file beside it, held until this object goes (the
  // kernel drops it when the process dies, so a killed run never leaves a stale lock)
  const fs::path lock = parent / fmt::format(".{}.lock", fs::path(target_).filename().string());
  lock_fd_ = ::open(lock.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (lock_fd_ < 0) throw OutputError(fmt::format("cannot open the lock file '{}': {}", lock.string(), std::strerror(errno)));
  if (::flock(lock_fd_, LOCK_EX | LOCK_NB) != 0) {
    char holder[32] = {};
    const ssize_t got = ::pread(lock_fd_, holder, sizeof holder - 1, 0);
    ::close(lock_fd_);
    lock_fd_ = -1;
    throw InputError(Problem{{"", 0, 0, "--out"},
                             fmt::format("another wearplace run{} is writing '{}'", got > 0 ? fmt::format(" (pid {})", std::string(holder, static_cast<std::size_t>(got))) : "",
                                         target_),
                             "wait for it to finish, or give another --out"});
  }
  const std::string pid = std::to_string(::getpid());
  if (::ftruncate(lock_fd_, 0) != 0 || ::pwrite(lock_fd_, pid.data(), pid.size(), 0) < 0) {
    // the pid is only for the message of a second writer
  }
  remove_stale_staging(parent);
  std::random_device rd;
  staging_ = (parent / fmt::format(".{}.writing-{}-{:08x}", fs::path(target_).filename().string(), ::getpid(), rd())).string();
  if (!fs::create_directories(staging_, ec) || ec)
    throw OutputError(fmt::format("cannot create the folder '{}': {}", staging_, ec.message()));
  write(kOutputMarker, "This folder was written by wearplace; a later run may replace it.\n");
}

// With the lock held no other run writes this folder: staging folders of it whose process is gone are
// left by a crash or a kill, and go. A previous output moved aside by a commit that was cut short comes
// back where the folder is missing.
void OutputFolder::remove_stale_staging(const fs::path& parent) {
  const std::string prefix = fmt::format(".{}.writing-", fs::path(target_).filename().string());
  std::error_code ec;
  std::vector<fs::path> stale;
  for (const auto& e : fs::directory_iterator(parent, ec)) {
    const std::string name = e.path().filename().string();
    if (name.rfind(prefix, 0) != 0 || !e.is_directory(ec)) continue;
    const long pid = std::atol(name.c_str() + prefix.size());
    if (pid > 0 && pid != ::getpid() && (::kill(static_cast<pid_t>(pid), 0) == 0 || errno == EPERM)) continue;  // alive: not ours to touch
    stale.push_back(e.path());
  }
  std::sort(stale.begin(), stale.end());
  for (const fs::path& p : stale) {
    const bool old = p.extension() == ".old";
    if (old && !fs::exists(target_, ec) && fs::exists(p / kOutputMarker, ec)) {
      fs::rename(p, target_, ec);
      if (!ec) {
        notes_.push_back(fmt::format("restored the previous output '{}' from '{}', which a cut-short run had moved aside", target_, p.string()));
        continue;
      }
    }
    fs::remove_all(p, ec);
    if (!ec) notes_.push_back(fmt::format("removed '{}', left by a run that did not finish (its process is gone)", p.string()));
  }
}

OutputFolder::~OutputFolder() {
  if (!committed_) {
    std::error_code ec;
    fs::remove_all(staging_, ec);
  }
  if (lock_fd_ >= 0) ::close(lock_fd_);  // releases the lock
}

void OutputFolder::write(const std::string& name, const std::string& content) const {
  write_with(name, [&content](std::ostream& out) { out << content; });
}

void OutputFolder::write_with(const std::string& name, const std::function<void(std::ostream&)>& fill) const {
  const fs::path file = fs::path(staging_) / name;
  std::error_code ec;
  fs::create_directories(file.parent_path(), ec);
  std::ofstream out(file, std::ios::binary);
  fill(out);
  out.close();
  if (!out) throw OutputError(fmt::format("cannot write '{}' (disk full or no permission?)", file.string()));
}

void OutputFolder::carry_over() const {
  std::error_code ec;
  if (!fs::is_directory(target_, ec)) return;
  for (auto it = fs::recursive_directory_iterator(target_, ec); !ec && it != fs::recursive_directory_iterator(); it.increment(ec)) {
    const fs::path relative = fs::relative(it->path(), target_, ec);
    const fs::path to = fs::path(staging_) / relative;
    if (it->is_directory()) fs::create_directories(to, ec);
    else if (it->is_regular_file() && relative != kOutputMarker) fs::copy_file(it->path(), to, fs::copy_options::overwrite_existing, ec);
    if (ec) break;
  }
  if (ec) throw OutputError(fmt::format("cannot copy '{}' into '{}': {}", target_, staging_, ec.message()));
}

void OutputFolder::remove(const std::string& name) const {
  std::error_code ec;
  fs::remove(fs::path(staging_) / name, ec);
}

void OutputFolder::commit() {
  std::error_code ec;
  const fs::path target(target_);
  kill_if_injected("kill-before-commit");
  if (!fs::exists(target, ec)) {
    fs::rename(staging_, target, ec);
    if (ec) throw OutputError(fmt::format("cannot move the new output into '{}': {}", target_, ec.message()));
    committed_ = true;
    return;
  }
  // the previous output and the new one trade names in one step: at every instant the folder's name
  // holds one of them, whole (a kill leaves the previous output under the staging name: the next run
  // removes it as a dead run's)
  if (::renameat2(AT_FDCWD, staging_.c_str(), AT_FDCWD, target_.c_str(), RENAME_EXCHANGE) == 0) {
    committed_ = true;
    kill_if_injected("kill-after-swap");
    if (fault_injected("kill-while-removing-the-previous")) {
      fs::remove(fs::path(staging_) / "results.json", ec);
      kill_if_injected("kill-while-removing-the-previous");
    }
    fs::remove_all(staging_, ec);
    return;
  }
  if (errno != EINVAL && errno != ENOSYS && errno != ENOTSUP)
    throw OutputError(fmt::format("cannot swap the new output into '{}': {}", target_, std::strerror(errno)));
  // a file system without the exchange: the previous output moves aside first (a kill between the two
  // renames leaves it under its aside name, which the next run restores)
  const fs::path old(staging_ + ".old");
  fs::rename(target, old, ec);
  if (ec) throw OutputError(fmt::format("cannot move the previous output '{}' aside: {}", target_, ec.message()));
  fs::rename(staging_, target, ec);
  if (ec) {
    std::error_code back;
    fs::rename(old, target, back);
    throw OutputError(fmt::format("cannot move the new output into '{}': {}", target_, ec.message()));
  }
  committed_ = true;
  fs::remove_all(old, ec);
}

std::string text_hash(const std::string& text) {
  std::uint64_t h = 1469598103934665603ull;
  for (unsigned char c : text) {
    h ^= c;
    h *= 1099511628211ull;
  }
  return fmt::format("{:016x}", h);
}

std::string file_hash(const std::string& path) {
  const std::optional<std::string> text = read_file(path);
  return text ? text_hash(*text) : std::string();
}

}  // namespace wearplace::io
