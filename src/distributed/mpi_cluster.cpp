// The cluster on Open MPI. Every MPI call is made under one mutex (MPI_THREAD_SERIALIZED), and waits
// poll with short sleeps: Open MPI's blocking calls spin, which would take a core from the search.
#include <mpi.h>

#include <chrono>
#include <algorithm>
#include <cstdlib>
#include <deque>
#include <limits>
#include <exception>
#include <mutex>
#include <stdexcept>
#include <thread>

#include <fmt/format.h>

#include "core/error.hpp"
#include "core/fault.hpp"
#include "distributed/cluster.hpp"

namespace wearplace::distributed {

namespace {

std::mutex g_mpi;

enum Tag : int { kRequest = 1, kResults = 2, kDone = 3, kAssign = 4 };
constexpr std::size_t kFlushBytes = std::size_t{1} << 20;  // a rank's results are sent on with its next request, or at this size
constexpr long kMaxBatch = 16;                              // chunks handed out per request, at most
constexpr auto kPoll = std::chrono::microseconds(200);

MPI_Status wait_for(MPI_Request& request, std::chrono::microseconds poll = kPoll) {
  MPI_Status status;
  for (;;) {
    int done = 0;
    {
      std::lock_guard<std::mutex> lock(g_mpi);
      MPI_Test(&request, &done, &status);
    }
    if (done) return status;
    std::this_thread::sleep_for(poll);
  }
}

void send_to(int rank, const void* data, int count, MPI_Datatype type, int tag) {
  MPI_Request request;
  {
    std::lock_guard<std::mutex> lock(g_mpi);
    MPI_Isend(data, count, type, rank, tag, MPI_COMM_WORLD, &request);
  }
  wait_for(request);
}

void send_bytes(const std::string& bytes, int tag) {
  if (bytes.size() > static_cast<std::size_t>(std::numeric_limits<int>::max())) throw Error(ExitCode::kUnexpected, "an MPI message of over 2 GB");
  send_to(0, bytes.data(), static_cast<int>(bytes.size()), MPI_BYTE, tag);
}

// A rank other than 0: asks rank 0 for chunks when its queue is empty, sending its results along.
class WorkerExchange final : public ChunkExchange {
 public:
  long take() override {
    std::lock_guard<std::mutex> lock(take_mutex_);
    if (queue_.empty() && !exhausted_) {
      send_bytes(take_pending(), kRequest);
      long long batch[kMaxBatch];
      MPI_Request request;
      {
        std::lock_guard<std::mutex> mpi(g_mpi);
        MPI_Irecv(batch, static_cast<int>(kMaxBatch), MPI_LONG_LONG, 0, kAssign, MPI_COMM_WORLD, &request);
      }
      MPI_Status status = wait_for(request);
      int count = 0;
      MPI_Get_count(&status, MPI_LONG_LONG, &count);
      exhausted_ = count == 0;
      for (int i = 0; i < count; ++i) queue_.push_back(static_cast<long>(batch[i]));
      if (count > 0) kill_if_injected("kill-rank-during-search");
    }
    if (queue_.empty()) return -1;
    const long k = queue_.front();
    queue_.pop_front();
    return k;
  }

  void give(ChunkResult&& result) override {
    std::string full;
    {
      std::lock_guard<std::mutex> lock(pending_mutex_);
      append_chunk(pending_, result);
      if (pending_.size() < kFlushBytes) return;
      full.swap(pending_);
    }
    send_bytes(full, kResults);
  }

  void finish() override { send_bytes(take_pending(), kDone); }

 private:
  std::string take_pending() {
    std::lock_guard<std::mutex> lock(pending_mutex_);
    std::string out;
    out.swap(pending_);
    return out;
  }
  std::mutex take_mutex_, pending_mutex_;
  std::deque<long> queue_;
  bool exhausted_ = false;
  std::string pending_;
};

// Rank 0: its own threads take chunks from the same dispenser the other ranks' requests draw on; a
// service thread answers the requests and takes the results that come with them.
class MasterExchange final : public ChunkExchange {
 public:
  MasterExchange(CandidateResults& results, std::function<void(long, long)> progress, int ranks, const std::atomic<bool>* stop)
      : results_(results),
        progress_(std::move(progress)),
        order_(make_chunk_order(results.candidates(), results.chunk_size())),
        ranks_(ranks),
        stop_(stop),
        service_([this] { serve(); }) {}

  ~MasterExchange() override {
    quit_ = true;
    if (service_.joinable()) service_.join();
  }

  long take() override {
    const long i = next_.fetch_add(1);
    return i < order_.chunks ? order_.chunk(i) : -1;
  }

  void give(ChunkResult&& result) override { add(std::move(result)); }

  void finish() override {
    service_.join();
    if (error_) std::rethrow_exception(error_);
    if (stop_ && stop_->load()) throw InterruptedError();
    if (results_.chunks_added() != results_.chunks())
      throw Error(ExitCode::kUnexpected, fmt::format("the ranks gave {} of {} chunks", results_.chunks_added(), results_.chunks()));
  }

 private:
  void add(ChunkResult&& result) {
    results_.add(std::move(result), [this](long added) {
      if (progress_) progress_(added, results_.candidates());
    });
  }

  void add_all(const std::string& bytes, int rank) {
    std::string_view view(bytes);
    try {
      while (!view.empty()) add(read_chunk(view, results_.trajectories(), results_.chunk_size(), results_.candidates()));
    } catch (const std::runtime_error& e) {
      throw Error(ExitCode::kUnexpected, fmt::format("rank {} sent results that do not read: {}", rank, e.what()));
    }
  }

  void assign(int rank) {
    const long remaining = std::max(0L, order_.chunks - next_.load());
    const long k = std::clamp(remaining / (8L * ranks_), 1L, kMaxBatch);
    const long first = next_.fetch_add(k);
    std::vector<long long> batch;
    for (long i = first; i < std::min(first + k, order_.chunks); ++i) batch.push_back(order_.chunk(i));
    send_to(rank, batch.data(), static_cast<int>(batch.size()), MPI_LONG_LONG, kAssign);
  }

  void serve() {
    try {
      int done = 0;
      while (done < ranks_ - 1 && !quit_ && !(stop_ && stop_->load())) {
        int flag = 0, size = 0;
        MPI_Status status;
        std::string bytes;
        {
          std::lock_guard<std::mutex> lock(g_mpi);
          MPI_Iprobe(MPI_ANY_SOURCE, MPI_ANY_TAG, MPI_COMM_WORLD, &flag, &status);
          if (flag) {
            MPI_Get_count(&status, MPI_BYTE, &size);
            bytes.resize(static_cast<std::size_t>(size));
            MPI_Recv(bytes.data(), size, MPI_BYTE, status.MPI_SOURCE, status.MPI_TAG, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
          }
        }
        if (!flag) {
          std::this_thread::sleep_for(kPoll);
          continue;
        }
        add_all(bytes, status.MPI_SOURCE);
        if (status.MPI_TAG == kRequest) assign(status.MPI_SOURCE);
        if (status.MPI_TAG == kDone) ++done;
      }
    } catch (...) {
      error_ = std::current_exception();
    }
  }

  CandidateResults& results_;
  std::function<void(long, long)> progress_;
  ChunkOrder order_;
  int ranks_;
  const std::atomic<bool>* stop_;
  std::atomic<long> next_{0};
  std::atomic<bool> quit_{false};
  std::exception_ptr error_;
  std::thread service_;  // (last: started once the rest is made)
};

}  // namespace

bool built_with_mpi() { return true; }

Cluster::Cluster() {
  if (!started_by_mpirun()) return;
  int provided = 0;
  MPI_Init_thread(nullptr, nullptr, MPI_THREAD_SERIALIZED, &provided);
  initialised_ = true;
  if (provided < MPI_THREAD_SERIALIZED) throw Error(ExitCode::kUnexpected, "this MPI does not allow calls from several threads, one at a time");
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
}

Cluster::~Cluster() {
  if (!initialised_) return;
  // the ranks done early wait here, asleep, while rank 0 summarises and writes
  MPI_Request barrier;
  {
    std::lock_guard<std::mutex> lock(g_mpi);
    MPI_Ibarrier(MPI_COMM_WORLD, &barrier);
  }
  wait_for(barrier, std::chrono::milliseconds(20));
  MPI_Finalize();
}

void Cluster::abort(int code) const {
  if (initialised_) MPI_Abort(MPI_COMM_WORLD, code);
  std::_Exit(code);
}

std::unique_ptr<ChunkExchange> Cluster::exchange(CandidateResults* results, std::function<void(long, long)> progress,
                                                   const std::atomic<bool>* stop) const {
  if (rank_ == 0) return std::make_unique<MasterExchange>(*results, std::move(progress), size_, stop);
  return std::make_unique<WorkerExchange>();
}

}  // namespace wearplace::distributed
