#pragma once
// What the search keeps of every candidate, small whatever the grid (docs/architecture.md, "Memory"):
// each (candidate, trajectory)'s status and ff, the task's ff, and the candidate's rows of candidates.csv
// and task.csv, formatted as it is evaluated and spooled to a file by chunks. Anything else of a candidate
// is evaluated again when asked for (SearchResults::record): an evaluation depends on the candidate alone.

#include <algorithm>
#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <ostream>
#include <string>
#include <string_view>
#include <vector>

#include "kinematics/path_kinematics.hpp"

namespace wearplace {

// The results of one chunk of consecutive candidates: chunk k holds candidates [k * size, (k + 1) * size).
struct ChunkResult {
  long chunk = -1;
  std::vector<std::uint8_t> status;  // [(candidate - first) * trajectories + trajectory]: Rejection, + kScreened
  std::vector<double> ff;            // same layout; 0 unless valid
  std::vector<double> task_ff;       // per candidate: the task's ff, NaN unless every trajectory is valid
  std::vector<std::string> rows;     // per trajectory its candidates.csv rows, then the task's task.csv rows
  static constexpr std::uint8_t kScreened = 0x80;
};

// The binary form of chunk results (MPI messages, part files): appended to `out`; read back from `in`,
// which it advances. A malformed or foreign form is a std::runtime_error saying what is wrong.
void append_chunk(std::string& out, const ChunkResult& chunk);
ChunkResult read_chunk(std::string_view& in, std::size_t trajectories, long chunk_size, long candidates);

class CandidateResults {
 public:
  // The rows are spooled to an unnamed file in `spool_dir` (gone when the process ends, killed or not);
  // "" puts it in the system's temporary folder. OutputError when it cannot be made.
  CandidateResults(long candidates, std::size_t trajectories, long chunk_size, const std::string& spool_dir = {});
  ~CandidateResults();
  CandidateResults(const CandidateResults&) = delete;
  CandidateResults& operator=(const CandidateResults&) = delete;

  long candidates() const { return n_; }
  std::size_t trajectories() const { return T_; }
  long chunk_size() const { return size_; }
  long chunks() const { return static_cast<long>(spooled_.size()); }
  long chunk_begin(long chunk) const { return chunk * size_; }
  long chunk_end(long chunk) const { return std::min(n_, (chunk + 1) * size_); }

  long chunk_candidates(long chunk) const { return chunk_end(chunk) - chunk_begin(chunk); }

  // Takes a chunk's results (thread-safe), then calls `added` with the candidates taken so far, still
  // under the lock (so that a progress line never goes back). A chunk given twice or out of range is an
  // Error (a bug).
  void add(ChunkResult&& chunk, const std::function<void(long candidates_added)>& added = {});
  bool has(long chunk) const { return spooled_[static_cast<std::size_t>(chunk)].offset >= 0; }
  long chunks_added() const { return added_; }
  long candidates_added() const { return candidates_added_; }

  Rejection status(long c, std::size_t t) const { return static_cast<Rejection>(status_[index(c, t)] & ~ChunkResult::kScreened); }
  bool screened(long c, std::size_t t) const { return (status_[index(c, t)] & ChunkResult::kScreened) != 0; }
  bool valid(long c, std::size_t t) const { return status(c, t) == Rejection::kValid; }
  double ff(long c, std::size_t t) const { return ff_[index(c, t)]; }
  bool task_valid(long c) const { return task_ff_[static_cast<std::size_t>(c)] == task_ff_[static_cast<std::size_t>(c)]; }
  double task_ff(long c) const { return task_ff_[static_cast<std::size_t>(c)]; }

  // The spooled rows of part `part` (a trajectory's candidates.csv rows, or trajectories() for the task's),
  // every chunk in candidate order. Every chunk must have been added.
  void write_rows(std::size_t part, std::ostream& out) const;
  // One chunk whole, in the binary form of append_chunk (for a part file).
  std::string chunk_bytes(long chunk) const;

 private:
  std::size_t index(long c, std::size_t t) const { return static_cast<std::size_t>(c) * T_ + t; }
  struct Spooled {
    long long offset = -1;           // in the spool file; -1 not added
    std::vector<std::uint32_t> size;  // per part
  };
  std::string read_spool(long long offset, std::size_t size) const;
  long n_;
  std::size_t T_;
  long size_;
  std::vector<std::uint8_t> status_;
  std::vector<double> ff_, task_ff_;
  std::vector<Spooled> spooled_;
  long added_ = 0, candidates_added_ = 0;
  long long spool_end_ = 0;
  int fd_ = -1;
  mutable std::mutex mutex_;
};

}  // namespace wearplace
