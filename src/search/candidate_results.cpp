#include "search/candidate_results.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <stdexcept>

#include <fmt/format.h>

#include "core/error.hpp"

namespace wearplace {

namespace {

constexpr std::uint32_t kChunkTag = 0x4b4e4843;  // "CHNK"

template <class T>
void put(std::string& out, const T& v) {
  out.append(reinterpret_cast<const char*>(&v), sizeof v);
}

template <class T>
T get(std::string_view& in, const char* what) {
  if (in.size() < sizeof(T)) throw std::runtime_error(fmt::format("it ends inside a chunk's {}", what));
  T v;
  std::memcpy(&v, in.data(), sizeof v);
  in.remove_prefix(sizeof v);
  return v;
}

}  // namespace

void append_chunk(std::string& out, const ChunkResult& c) {
  put(out, kChunkTag);
  put(out, static_cast<std::int64_t>(c.chunk));
  put(out, static_cast<std::uint64_t>(c.status.size()));
  out.append(reinterpret_cast<const char*>(c.status.data()), c.status.size());
  out.append(reinterpret_cast<const char*>(c.ff.data()), c.ff.size() * sizeof(double));
  put(out, static_cast<std::uint64_t>(c.task_ff.size()));
  out.append(reinterpret_cast<const char*>(c.task_ff.data()), c.task_ff.size() * sizeof(double));
  put(out, static_cast<std::uint64_t>(c.rows.size()));
  for (const std::string& r : c.rows) {
    put(out, static_cast<std::uint64_t>(r.size()));
    out += r;
  }
}

ChunkResult read_chunk(std::string_view& in, std::size_t T, long size, long n) {
  if (get<std::uint32_t>(in, "tag") != kChunkTag) throw std::runtime_error("a chunk does not start where one should");
  ChunkResult c;
  c.chunk = static_cast<long>(get<std::int64_t>(in, "index"));
  const long chunks = (n + size - 1) / size;
  if (c.chunk < 0 || c.chunk >= chunks) throw std::runtime_error(fmt::format("chunk {} is not one of the study's {} chunks", c.chunk, chunks));
  const auto m = static_cast<std::size_t>(std::min(n, (c.chunk + 1) * size) - c.chunk * size);
  if (get<std::uint64_t>(in, "size") != m * T) throw std::runtime_error(fmt::format("chunk {} has another number of candidates or trajectories", c.chunk));
  if (in.size() < m * T * (1 + sizeof(double))) throw std::runtime_error(fmt::format("it ends inside chunk {}", c.chunk));
  c.status.assign(in.begin(), in.begin() + static_cast<std::ptrdiff_t>(m * T));
  in.remove_prefix(m * T);
  c.ff.resize(m * T);
  std::memcpy(c.ff.data(), in.data(), m * T * sizeof(double));
  in.remove_prefix(m * T * sizeof(double));
  for (std::size_t i = 0; i < m * T; ++i) {
    const auto status = static_cast<std::uint8_t>(c.status[i] & ~ChunkResult::kScreened);
    if (status > static_cast<std::uint8_t>(Rejection::kTorqueLimit))
      throw std::runtime_error(fmt::format("chunk {} holds the status {}, which is none", c.chunk, static_cast<int>(status)));
    const bool valid = status == static_cast<std::uint8_t>(Rejection::kValid);
    if (valid ? !(std::isfinite(c.ff[i]) && c.ff[i] >= 0.0) : c.ff[i] != 0.0)
      throw std::runtime_error(fmt::format("chunk {} holds the ff {} for a {} location", c.chunk, c.ff[i], valid ? "valid" : "rejected"));
  }
  if (get<std::uint64_t>(in, "task size") != m || in.size() < m * sizeof(double))
    throw std::runtime_error(fmt::format("chunk {}'s task values are cut or of another size", c.chunk));
  c.task_ff.resize(m);
  std::memcpy(c.task_ff.data(), in.data(), m * sizeof(double));
  in.remove_prefix(m * sizeof(double));
  for (double f : c.task_ff)
    if (!std::isnan(f) && !(std::isfinite(f) && f >= 0.0)) throw std::runtime_error(fmt::format("chunk {} holds the task ff {}", c.chunk, f));
  if (get<std::uint64_t>(in, "parts") != T + 1) throw std::runtime_error(fmt::format("chunk {} has another number of row parts", c.chunk));
  for (std::size_t k = 0; k <= T; ++k) {
    const auto bytes = get<std::uint64_t>(in, "row size");
    if (in.size() < bytes) throw std::runtime_error(fmt::format("it ends inside chunk {}'s rows", c.chunk));
    c.rows.emplace_back(in.substr(0, bytes));
    in.remove_prefix(bytes);
  }
  return c;
}

CandidateResults::CandidateResults(long candidates, std::size_t trajectories, long chunk_size, const std::string& spool_dir)
    : n_(candidates), T_(trajectories), size_(std::max(1L, chunk_size)) {
  status_.assign(static_cast<std::size_t>(n_) * T_, static_cast<std::uint8_t>(Rejection::kUnreachable));
  ff_.assign(static_cast<std::size_t>(n_) * T_, 0.0);
  task_ff_.assign(static_cast<std::size_t>(n_), std::nan(""));
  spooled_.resize(static_cast<std::size_t>((n_ + size_ - 1) / size_));
  // a named file unlinked at once: nothing is left behind, whatever ends the process
  const std::filesystem::path dir = spool_dir.empty() ? std::filesystem::temp_directory_path() : std::filesystem::path(spool_dir);
  std::string name = (dir / ".candidate-rows-XXXXXX").string();
  fd_ = mkstemp(name.data());
  if (fd_ < 0) throw OutputError(fmt::format("cannot make the search's row spool in '{}': {}", dir.string(), std::strerror(errno)));
  ::unlink(name.c_str());
}

CandidateResults::~CandidateResults() {
  if (fd_ >= 0) ::close(fd_);
}

void CandidateResults::add(ChunkResult&& c, const std::function<void(long)>& added) {
  if (c.chunk < 0 || c.chunk >= chunks()) throw Error(ExitCode::kUnexpected, fmt::format("chunk {} of {} given to the search's results", c.chunk, chunks()));
  const long first = chunk_begin(c.chunk), m = chunk_candidates(c.chunk);
  if (c.status.size() != static_cast<std::size_t>(m) * T_ || c.ff.size() != c.status.size() || c.task_ff.size() != static_cast<std::size_t>(m) ||
      c.rows.size() != T_ + 1)
    throw Error(ExitCode::kUnexpected, fmt::format("chunk {}'s results have the wrong size", c.chunk));
  std::string bytes;
  Spooled s;
  for (const std::string& r : c.rows) {
    s.size.push_back(static_cast<std::uint32_t>(r.size()));
    bytes += r;
  }
  std::lock_guard<std::mutex> lock(mutex_);
  Spooled& slot = spooled_[static_cast<std::size_t>(c.chunk)];
  if (slot.offset >= 0) throw Error(ExitCode::kUnexpected, fmt::format("chunk {} given twice to the search's results", c.chunk));
  for (std::size_t done = 0; done < bytes.size();) {
    const ssize_t w = ::pwrite(fd_, bytes.data() + done, bytes.size() - done, static_cast<off_t>(spool_end_ + static_cast<long long>(done)));
    if (w < 0 && errno == EINTR) continue;
    if (w <= 0) throw OutputError(fmt::format("cannot write the search's row spool: {}", std::strerror(errno)));
    done += static_cast<std::size_t>(w);
  }
  s.offset = spool_end_;
  spool_end_ += static_cast<long long>(bytes.size());
  slot = std::move(s);
  std::copy(c.status.begin(), c.status.end(), status_.begin() + static_cast<std::ptrdiff_t>(index(first, 0)));
  std::copy(c.ff.begin(), c.ff.end(), ff_.begin() + static_cast<std::ptrdiff_t>(index(first, 0)));
  std::copy(c.task_ff.begin(), c.task_ff.end(), task_ff_.begin() + first);
  ++added_;
  candidates_added_ += m;
  if (added) added(candidates_added_);
}

std::string CandidateResults::read_spool(long long offset, std::size_t size) const {
  std::string out(size, '\0');
  for (std::size_t done = 0; done < size;) {
    const ssize_t r = ::pread(fd_, out.data() + done, size - done, static_cast<off_t>(offset + static_cast<long long>(done)));
    if (r < 0 && errno == EINTR) continue;
    if (r <= 0) throw OutputError(fmt::format("cannot read the search's row spool: {}", r < 0 ? std::strerror(errno) : "it is cut"));
    done += static_cast<std::size_t>(r);
  }
  return out;
}

void CandidateResults::write_rows(std::size_t part, std::ostream& out) const {
  for (long k = 0; k < chunks(); ++k) {
    const Spooled& s = spooled_[static_cast<std::size_t>(k)];
    if (s.offset < 0) throw Error(ExitCode::kUnexpected, fmt::format("the rows of chunk {} were never given", k));
    long long offset = s.offset;
    for (std::size_t q = 0; q < part; ++q) offset += s.size[q];
    out << read_spool(offset, s.size[part]);
  }
}

std::string CandidateResults::chunk_bytes(long k) const {
  const Spooled& s = spooled_[static_cast<std::size_t>(k)];
  if (s.offset < 0) throw Error(ExitCode::kUnexpected, fmt::format("the rows of chunk {} were never given", k));
  ChunkResult c;
  c.chunk = k;
  const long first = chunk_begin(k), last = chunk_end(k);
  c.status.assign(status_.begin() + static_cast<std::ptrdiff_t>(index(first, 0)), status_.begin() + static_cast<std::ptrdiff_t>(index(last, 0)));
  c.ff.assign(ff_.begin() + static_cast<std::ptrdiff_t>(index(first, 0)), ff_.begin() + static_cast<std::ptrdiff_t>(index(last, 0)));
  c.task_ff.assign(task_ff_.begin() + first, task_ff_.begin() + last);
  long long offset = s.offset;
  for (std::uint32_t bytes : s.size) {
    c.rows.push_back(read_spool(offset, bytes));
    offset += bytes;
  }
  std::string out;
  append_chunk(out, c);
  return out;
}

}  // namespace wearplace
