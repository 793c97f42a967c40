#pragma once
// The search: every candidate (grid point x mounting x yaw) evaluated along every trajectory, in
// parallel, with results in candidate order whatever the thread count; then the statistics of the
// paper (best, worst, mean, improvements, quantile locations) and beyond (reference, robustness,
// rejection counts, the weighted task).

#include <atomic>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "search/candidate_results.hpp"
#include "search/evaluate.hpp"

namespace wearplace {

// What is kept of one (candidate, trajectory) evaluation.
struct Record {
  Rejection status = Rejection::kUnreachable;
  bool screened = true;       // rejected by the reach screen
  int failed_sample = -1;
  double failed_time = 0.0;
  std::string branch;         // policy branch (valid) or the furthest one
  std::string detail;
  WearMetrics wear;           // valid only
  double min_clearance = 0.0;
  double min_singularity = 0.0;
  int valid_branches = 0;
  double roll = 0.0;          // the tool's roll (rad): a free roll's best sample (valid) or the furthest
};

struct SearchOptions {
  int threads = 0;                          // 0: all cores
  std::function<void(long done, long total)> progress;  // called from worker threads, serialised
  std::function<void(long starts)> refining;            // called once, on the calling thread, as the refinement begins
  const std::atomic<bool>* stop = nullptr;  // set to stop early (InterruptedError)
  std::string spool_dir;                    // where the candidates' rows are spooled ("": the system's temporary folder)
};

// The order in which the search takes the candidates: chunks of `size` consecutive candidates (grid
// neighbours, so that a thread's last policy branch is often the next one's), the i-th chunk taken being
// chunk (i * stride) mod chunks, the stride near chunks / golden ratio and coprime to chunks: every
// stretch of chunks taken is spread over the grid, so the candidates done measure the work done (the
// progress's time left). Results are stored by candidate index: the order changes no byte of them.
struct ChunkOrder {
  long size = 1, chunks = 0, stride = 1;
  long chunk(long i) const;  // the i-th chunk taken (chunk k: candidates k * size ...)
  long first(long i) const { return chunk(i) * size; }  // its first candidate
};
ChunkOrder make_chunk_order(long candidates, long size);
// (smaller chunks lose more of the last policy branch's head start: docs/PERFORMANCE.md)
constexpr long kSearchChunk = 32;

struct StageTimes {
  double setup = 0.0, search = 0.0, statistics = 0.0, refine = 0.0;  // s, wall clock
  double tolerance = 0.0;  // s, wall clock, of the refinement: its placement-tolerance balls
  StageSeconds cpu;  // CPU seconds of the search's stages, summed over threads
  LayoutCounts layouts;  // the valid branches' dynamics layouts, summed over threads
};

struct LocationSummary {
  long candidate = -1;       // index, -1 for the reference off the grid
  Vector3 p = Vector3::Zero();
  std::array<long, 3> index{};
  std::string mounting;
  double yaw = 0.0;
  std::string branch;        // per trajectory for the task: empty
  const Record* record = nullptr;  // trajectory statistics
  WearMetrics wear;          // task statistics (combined)
};

struct Robustness {
  int neighbours = 0;        // grid neighbours of B (26-neighbourhood, same mounting and yaw)
  int invalid = 0;
  double ff_min = 0.0, ff_max = 0.0;  // over B and its valid neighbours
};

// One start of the refinement past the grid: a grid location and where the local optimiser took it.
struct RefinedStart {
  long start_candidate = -1;
  double start_ff = 0.0;
  Candidate at;                 // off the grid (point -1), the start's mounting and yaw, or `base`
  Vector3 turn = Vector3::Zero();  // the base turned from the start's: tilt about the cell's x and y, yaw (rad)
  std::shared_ptr<const BaseOrientation> base;  // that orientation, when turned (at.base points to it)
  WearMetrics wear;             // at `at`: the trajectory's, or the task's combined
  std::string branch;           // the trajectory's policy branch (the task: empty)
  int evaluations = 0;
  bool budget_spent = false;    // stopped on search.refine.max_evaluations
};

// The ff around the refined point: how far the robot may be misplaced. The ball of one grid step is
// sampled on 26 directions (8 in a 2-D search) at a quarter, a half, three quarters and all of the step.
struct PlacementTolerance {
  double radius = 0.0;               // m, one grid step
  int points = 0, invalid = 0;       // sampled, and invalid among them
  double ff_min = 0.0, ff_max = 0.0; // over the refined point and the valid points of the ball
  bool against_reference = false;    // the gain is the one over the reference (else over the mean location)
  double ff_lost = 0.0;              // the ff at which the gain is lost: the reference's or the mean
  double keeps_gain = 0.0;           // m: the largest sampled radius within which every point is valid below ff_lost
};

struct Refinement {
  std::vector<RefinedStart> starts;  // by the grid ff of their start
  std::size_t best = 0;              // the start whose refined ff is lowest (ties: the first)
  std::optional<Record> record;      // the trajectory's record at the best refined point
  PlacementTolerance tolerance;
  const RefinedStart& refined() const { return starts[best]; }
  double grid_ff() const { return starts.front().start_ff; }  // the grid's best
};

struct Statistics {
  std::string name;
  long candidates = 0, screened = 0, valid = 0;
  std::optional<LocationSummary> best, worst;
  double ff_mean = 0.0;
  double imp_WB_pct = 0.0, imp_AB_pct = 0.0;
  std::vector<LocationSummary> quantiles;  // locations 1, 2, 3: at 25, 50, 75 % of the ff rank
  std::optional<LocationSummary> reference;
  std::optional<Record> reference_record;
  std::optional<double> imp_reference_pct;
  Robustness robustness;
  std::map<Rejection, long> rejections;
  std::vector<double> valid_ff;  // ff of each valid location, in candidate order (box plots)
  std::optional<Refinement> refined;  // past the grid (search.refine), when a location is valid
};

// Every trajectory's record of one candidate and its task's combined wear (W empty unless every
// trajectory is valid), as the search makes them.
struct CandidateDetail {
  std::vector<Record> records;
  WearMetrics task;
};
CandidateDetail evaluate_in_full(const PreparedProblem& problem, long candidate, EvaluationScratch& scratch);

// What the candidates of one trajectory rejected for a collision collided with: up to `most` of them,
// spread evenly over the grid, evaluated again; each cause (a pair of links, or a link and an object)
// with how many of those hit it, most first.
struct CollisionCause {
  std::string what;  // "wrist_1_link with wrist_3_link (self-collision)", "base_link with 'stand'"
  int count = 0;
};
struct CollisionCauses {
  int evaluated = 0;  // candidates evaluated again
  long rejected = 0;  // candidates rejected for a collision in all
  std::vector<CollisionCause> causes;
};
struct SearchResults;
CollisionCauses collision_causes(const SearchResults& results, std::size_t trajectory, int most = 64);

// How often a trajectory's valid locations ask a joint for more than its tau_max: up to `most` of them,
// spread evenly, evaluated again; per joint, how many of those peak above it.
struct TorqueExcess {
  int evaluated = 0;
  std::vector<int> over;  // per joint
};
TorqueExcess torque_excess(const SearchResults& results, std::size_t trajectory, int most = 64);

struct SearchResults {
  std::unique_ptr<PreparedProblem> problem;
  std::unique_ptr<CandidateResults> candidates;  // every candidate's status, ff and rows
  std::vector<Statistics> trajectories;
  Statistics task;
  std::vector<std::string> robot_warnings;  // what the results show of the robot's data (a rating below the path's needs)
  StageTimes times;
  int threads = 1;

  // A candidate's full record along a trajectory, and its task's wear: evaluated again when first asked
  // for (the same bits as the search's) and kept. Thread-safe; `keep` evaluates many on `threads` threads.
  const Record& record(long candidate, std::size_t trajectory) const;
  const WearMetrics& task_wear(long candidate) const;
  void keep(std::vector<long> candidates) const;
  Candidate candidate(long index) const;

  struct Details;
  std::shared_ptr<Details> details;  // (made by summarise_search)
};

// Where a process's search threads take chunks (of kSearchChunk candidates: chunk k holds candidates
// [k * size, (k + 1) * size)) and give their results: this process alone (LocalExchange), or shared among
// processes (distributed/).
class ChunkExchange {
 public:
  virtual ~ChunkExchange() = default;
  // The next chunk for one of this process's threads, or -1 when none is left. Thread-safe.
  virtual long take() = 0;
  // The results of a chunk this process took. Thread-safe.
  virtual void give(ChunkResult&& result) = 0;
  // After this process's threads are done: what the exchange still owes (another process's results, or
  // this one's to another). This process alone: nothing.
  virtual void finish() {}
};

// The chunks in ChunkOrder, or a shard's share of them (every `shards`-th, from the `shard`-th: each
// spread over the grid), given to `results`, with the progress of the chunks given.
class LocalExchange final : public ChunkExchange {
 public:
  LocalExchange(CandidateResults& results, std::function<void(long done, long total)> progress, int shard = 0, int shards = 1);
  long take() override;
  void give(ChunkResult&& result) override;

 private:
  CandidateResults& results_;
  std::function<void(long, long)> progress_;
  ChunkOrder order_;
  long shard_, shards_, candidates_ = 0;  // candidates_: this exchange's share
  std::atomic<long> next_{0};
};

// The results of one chunk: every candidate in full, its status, ff and rows kept.
ChunkResult evaluate_chunk(const PreparedProblem& problem, long chunk, long chunk_size, EvaluationScratch& scratch);

// Evaluates the chunks `exchange` hands out on options.threads threads until none is left, then finishes
// the exchange; InterruptedError on options.stop. Returns the threads used; their CPU seconds and layouts
// go into `times`.
int search_chunks(const PreparedProblem& problem, ChunkExchange& exchange, const SearchOptions& options, StageTimes& times);

// The exchange a search's chunks go through, made for its results: none given, this process's
// LocalExchange of every chunk.
using MakeExchange = std::function<std::unique_ptr<ChunkExchange>(CandidateResults& results)>;

// Every chunk `make_exchange`'s exchange hands this process, into results (spooled in options.spool_dir).
struct CandidateSearch {
  std::unique_ptr<CandidateResults> results;
  StageTimes times;  // search, cpu, layouts
  int threads = 1;
};
CandidateSearch search_candidates(const PreparedProblem& problem, const SearchOptions& options, const MakeExchange& make_exchange = {});

// The statistics and the refinement of a search whose every chunk is in `candidates`.
SearchResults summarise_search(std::unique_ptr<PreparedProblem> problem, std::unique_ptr<CandidateResults> candidates,
                               const SearchOptions& options, const StageTimes& times = {}, int threads = 0);

// Runs the search of a study (its chunks through `make_exchange`'s exchange: search_candidates), then
// summarises it. Refuses (InputError) more than study.search.max_candidates candidates unless `force`.
SearchResults run_search(const StudySpec& study, const SearchOptions& options, bool force = false, const MakeExchange& make_exchange = {});
// The same on a problem prepared already (prepare_problem, check_search_size).
SearchResults run_search(std::unique_ptr<PreparedProblem> problem, const SearchOptions& options, const MakeExchange& make_exchange = {});

// The refinement past the grid (search/refine.cpp) of every trajectory's and the task's best basins, into
// their Statistics::refined; on results.threads threads, the same bytes at any count.
void refine_results(SearchResults& results, const SearchOptions& options);

// The time series (`inspect`'s exact dynamics at every sample) of each trajectory's best and worst
// location, those that have one, on results.threads threads: per trajectory, its best then its worst.
struct LocationSeries {
  std::size_t trajectory = 0;
  std::string which;  // "best", "worst"
  Series series;
};
std::vector<LocationSeries> best_and_worst_series(const SearchResults& results);

// The same record from a full evaluation (for the reference and for tests).
Record make_record(const Outcome& outcome);

}  // namespace wearplace
