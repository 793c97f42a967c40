#include "search/search.hpp"

#include "search/results_writer.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <mutex>
#include <numeric>
#include <thread>

#include <fmt/format.h>
#include <tbb/blocked_range.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/global_control.h>
#include <tbb/parallel_for.h>
#include <tbb/task_group.h>

namespace wearplace {

namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// Statistics over the candidates, given which are valid, their ff and (for invalid ones) their reason.
template <class Valid, class Ff, class Reason>
Statistics statistics(const SearchResults& r, const std::string& name, Valid valid, Ff ff, Reason reason) {
  const PreparedProblem& p = *r.problem;
  Statistics s;
  s.name = name;
  const long n = static_cast<long>(p.candidate_count());
  s.candidates = n;
  std::vector<std::pair<double, long>> ranked;
  double sum = 0.0;
  for (long c = 0; c < n; ++c) {
    if (!valid(c)) {
      ++s.rejections[reason(c)];
      continue;
    }
    const double f = ff(c);
    ranked.emplace_back(f, c);
    s.valid_ff.push_back(f);
    sum += f;
  }
  s.valid = static_cast<long>(ranked.size());
  if (ranked.empty()) return s;
  std::sort(ranked.begin(), ranked.end());  // by ff, ties by candidate index
  auto summary = [&](long c) {
    LocationSummary l;
    l.candidate = c;
    const Candidate cand = r.candidate(c);
    l.p = cand.p;
    l.index = p.grid.points[static_cast<std::size_t>(cand.point)].index;
    l.mounting = p.study.search.mountings[static_cast<std::size_t>(cand.mounting)].name;
    l.yaw = p.study.search.yaw[static_cast<std::size_t>(cand.yaw)];
    return l;
  };
  s.best = summary(ranked.front().second);
  // the worst: the highest ff, ties by the lowest index
  long worst = ranked.back().second;
  for (const auto& [f, c] : ranked)
    if (f == ranked.back().first) {
      worst = c;
      break;
    }
  s.worst = summary(worst);
  s.ff_mean = sum / static_cast<double>(ranked.size());
  s.imp_WB_pct = improvement_pct(ranked.front().first, ranked.back().first);
  s.imp_AB_pct = improvement_pct(ranked.front().first, s.ff_mean);
  for (double q : {0.25, 0.5, 0.75}) {
    const std::size_t i = static_cast<std::size_t>(std::llround(q * static_cast<double>(ranked.size() - 1)));
    s.quantiles.push_back(summary(ranked[i].second));
  }
  // robustness of B: its 26 grid neighbours at the same mounting and yaw
  const Candidate b = r.candidate(s.best->candidate);
  const std::array<long, 3> bi = p.grid.points[static_cast<std::size_t>(b.point)].index;
  s.robustness.ff_min = s.robustness.ff_max = ranked.front().first;
  const long per_point = static_cast<long>(p.study.search.mountings.size() * p.study.search.yaw.size());
  for (long dz = -1; dz <= 1; ++dz)
    for (long dy = -1; dy <= 1; ++dy)
      for (long dx = -1; dx <= 1; ++dx) {
        if (dx == 0 && dy == 0 && dz == 0) continue;
        const long point = p.grid.find({bi[0] + dx, bi[1] + dy, bi[2] + dz});
        if (point < 0) continue;
        const long c = point * per_point + (s.best->candidate % per_point);
        ++s.robustness.neighbours;
        if (!valid(c)) {
          ++s.robustness.invalid;
          continue;
        }
        s.robustness.ff_min = std::min(s.robustness.ff_min, ff(c));
        s.robustness.ff_max = std::max(s.robustness.ff_max, ff(c));
      }
  return s;
}

std::vector<const Statistics*> summaries(const SearchResults& r) {
  std::vector<const Statistics*> out;
  for (const Statistics& s : r.trajectories) out.push_back(&s);
  out.push_back(&r.task);
  return out;
}

// the designer's reference, off the grid: its mounting and yaw matched to the study's lists when they are in them
void add_reference(SearchResults& r) {
  const PreparedProblem& p = *r.problem;
  const SearchSpec& search = p.study.search;
  if (!search.reference) return;
  EvaluationScratch scratch(p);
  Candidate ref;
  ref.p = search.reference->p;
  for (std::size_t m = 0; m < search.mountings.size(); ++m)
    if (search.mountings[m].name == search.reference->mounting.name) ref.mounting = static_cast<int>(m);
  for (std::size_t y = 0; y < search.yaw.size(); ++y)
    if (std::abs(search.yaw[y] - search.reference->yaw) < 1e-12) ref.yaw = static_cast<int>(y);
  for (std::size_t t = 0; t < r.trajectories.size(); ++t) {
    Statistics& s = r.trajectories[t];
    s.reference_record = make_record(evaluate_candidate(p, ref, t, scratch));
    LocationSummary l;
    l.p = ref.p;
    l.mounting = search.mountings[static_cast<std::size_t>(ref.mounting)].name;
    l.yaw = search.yaw[static_cast<std::size_t>(ref.yaw)];
    l.branch = s.reference_record->branch;
    s.reference = l;
    if (s.reference_record->status == Rejection::kValid && s.best)
      s.imp_reference_pct = improvement_pct(s.best->record->wear.ff, s.reference_record->wear.ff);
  }
}

}  // namespace

struct SearchResults::Details {
  std::map<long, CandidateDetail> kept;
  std::mutex mutex;
};

Candidate SearchResults::candidate(long index) const { return candidate_at(*problem, index); }

namespace {

// the candidate's detail, evaluated now when not kept yet
const CandidateDetail& detail_of(const SearchResults& r, long c) {
  if (!r.details) throw Error(ExitCode::kUnexpected, "a search's details asked for before its summary");
  {
    std::lock_guard<std::mutex> lock(r.details->mutex);
    auto it = r.details->kept.find(c);
    if (it != r.details->kept.end()) return it->second;
  }
  EvaluationScratch scratch(*r.problem);
  CandidateDetail d = evaluate_in_full(*r.problem, c, scratch);
  std::lock_guard<std::mutex> lock(r.details->mutex);
  return r.details->kept.emplace(c, std::move(d)).first->second;
}

}  // namespace

const Record& SearchResults::record(long c, std::size_t t) const { return detail_of(*this, c).records.at(t); }
const WearMetrics& SearchResults::task_wear(long c) const { return detail_of(*this, c).task; }

void SearchResults::keep(std::vector<long> cs) const {
  std::sort(cs.begin(), cs.end());
  cs.erase(std::unique(cs.begin(), cs.end()), cs.end());
  tbb::global_control control(tbb::global_control::max_allowed_parallelism, static_cast<std::size_t>(std::max(1, threads)));
  tbb::enumerable_thread_specific<std::shared_ptr<EvaluationScratch>> scratch([&] { return std::make_shared<EvaluationScratch>(*problem); });
  std::vector<std::optional<CandidateDetail>> made(cs.size());
  tbb::parallel_for(
      tbb::blocked_range<std::size_t>(0, cs.size(), 1),
      [&](const tbb::blocked_range<std::size_t>& range) {
        for (std::size_t i = range.begin(); i != range.end(); ++i) {
          {
            std::lock_guard<std::mutex> lock(details->mutex);
            if (details->kept.count(cs[i])) continue;
          }
          made[i] = evaluate_in_full(*problem, cs[i], *scratch.local());
        }
      },
      tbb::simple_partitioner());
  std::lock_guard<std::mutex> lock(details->mutex);
  for (std::size_t i = 0; i < cs.size(); ++i)
    if (made[i]) details->kept.emplace(cs[i], std::move(*made[i]));
}

Record make_record(const Outcome& o) {
  Record r;
  r.status = o.status;
  r.screened = o.screened;
  r.failed_sample = o.failed_sample;
  r.failed_time = o.failed_time;
  r.roll = o.roll;
  for (const BranchOutcome& b : o.branches) r.valid_branches += b.status == Rejection::kValid;
  if (const BranchOutcome* b = o.chosen()) {
    r.branch = b->name;
    r.detail = b->detail;
    r.min_singularity = b->min_singularity;
    if (o.status == Rejection::kValid) {
      r.wear = b->wear;
      r.min_clearance = b->min_clearance;
    }
  }
  return r;
}

CandidateDetail evaluate_in_full(const PreparedProblem& p, long c, EvaluationScratch& s) {
  const std::size_t T = p.trajectories.size();
  CandidateDetail d;
  d.records.resize(T);
  const Candidate cand = candidate_at(p, c);
  // the trajectories of one path together (q(s) shared by its speeds)
  std::vector<Outcome> outcomes;
  for (std::size_t g = 0; g < p.groups.size(); ++g) {
    evaluate_group(p, cand, g, s, outcomes);
    for (std::size_t m = 0; m < outcomes.size(); ++m) d.records[p.groups[g].trajectories[m]] = make_record(outcomes[m]);
  }
  // the task: each trajectory with its own policy branch; W_j weighted
  std::vector<const WearMetrics*> parts;
  std::vector<double> weights;
  for (std::size_t t = 0; t < T; ++t) {
    if (d.records[t].status == Rejection::kValid) parts.push_back(&d.records[t].wear);
    weights.push_back(p.trajectories[t].weight);
  }
  if (parts.size() == T) d.task = combine_work(parts, weights, p.tau_max, p.omega_max);
  return d;
}

ChunkResult evaluate_chunk(const PreparedProblem& p, long chunk, long size, EvaluationScratch& s) {
  const std::size_t T = p.trajectories.size();
  const long n = static_cast<long>(p.candidate_count()), first = chunk * size, end = std::min(n, first + size);
  ChunkResult out;
  out.chunk = chunk;
  out.status.reserve(static_cast<std::size_t>(end - first) * T);
  out.rows.resize(T + 1);
  for (long c = first; c < end; ++c) {
    const CandidateDetail d = evaluate_in_full(p, c, s);
    for (std::size_t t = 0; t < T; ++t) {
      const Record& rec = d.records[t];
      out.status.push_back(static_cast<std::uint8_t>(static_cast<std::uint8_t>(rec.status) | (rec.screened ? ChunkResult::kScreened : 0)));
      out.ff.push_back(rec.status == Rejection::kValid ? rec.wear.ff : 0.0);
      if (!rec.screened) append_candidate_row(out.rows[t], p, c, t, rec);
    }
    const bool task_valid = d.task.W.size() != 0;
    out.task_ff.push_back(task_valid ? d.task.ff : std::nan(""));
    if (task_valid) append_task_row(out.rows[T], p, c, d.task);
  }
  return out;
}

ChunkOrder make_chunk_order(long n, long size) {
  ChunkOrder o;
  o.size = std::max(1L, size);
  o.chunks = (n + o.size - 1) / o.size;
  o.stride = std::max(1L, static_cast<long>(static_cast<double>(o.chunks) * 0.6180339887498949));
  while (o.chunks > 0 && std::gcd(o.stride, o.chunks) != 1) ++o.stride;
  return o;
}

long ChunkOrder::chunk(long i) const {
  const auto c = static_cast<unsigned long long>(chunks);
  return static_cast<long>(static_cast<unsigned long long>(i) * static_cast<unsigned long long>(stride) % c);
}

LocalExchange::LocalExchange(CandidateResults& results, std::function<void(long, long)> progress, int shard, int shards)
    : results_(results),
      progress_(std::move(progress)),
      order_(make_chunk_order(results.candidates(), results.chunk_size())),
      shard_(shard),
      shards_(std::max(1, shards)) {
  for (long i = shard_; i < order_.chunks; i += shards_) candidates_ += results.chunk_candidates(order_.chunk(i));
}

long LocalExchange::take() {
  const long i = shard_ + shards_ * next_.fetch_add(1);
  return i < order_.chunks ? order_.chunk(i) : -1;
}

void LocalExchange::give(ChunkResult&& result) {
  results_.add(std::move(result), [this](long added) {
    if (progress_) progress_(added, candidates_);
  });
}

namespace {
int thread_count(const SearchOptions& options) {
  return options.threads > 0 ? options.threads : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
}
}  // namespace

int search_chunks(const PreparedProblem& p, ChunkExchange& exchange, const SearchOptions& options, StageTimes& times) {
  const int threads = thread_count(options);
  tbb::global_control control(tbb::global_control::max_allowed_parallelism, static_cast<std::size_t>(threads));
  std::vector<std::unique_ptr<EvaluationScratch>> scratch(static_cast<std::size_t>(threads));
  tbb::task_group group;
  for (int w = 0; w < threads; ++w)
    group.run([&, w] {
      auto& s = scratch[static_cast<std::size_t>(w)];
      s = std::make_unique<EvaluationScratch>(p);
      for (long k = exchange.take(); k >= 0; k = exchange.take()) {
        if (options.stop && options.stop->load()) return;
        exchange.give(evaluate_chunk(p, k, kSearchChunk, *s));
      }
    });
  group.wait();
  if (options.stop && options.stop->load()) throw InterruptedError();
  exchange.finish();
  for (const auto& s : scratch)
    if (s) {
      times.cpu += s->seconds;
      times.layouts += s->layouts;
    }
  return threads;
}

SearchResults run_search(const StudySpec& study, const SearchOptions& options, bool force, const MakeExchange& make_exchange) {
  const auto t0 = std::chrono::steady_clock::now();
  std::unique_ptr<PreparedProblem> problem = prepare_problem(study, options.stop);
  check_search_size(*problem, force);
  const double setup = seconds_since(t0);
  SearchResults r = run_search(std::move(problem), options, make_exchange);
  r.times.setup = setup;
  return r;
}

CandidateSearch search_candidates(const PreparedProblem& p, const SearchOptions& options, const MakeExchange& make_exchange) {
  const auto t0 = std::chrono::steady_clock::now();
  CandidateSearch s;
  s.results = std::make_unique<CandidateResults>(static_cast<long>(p.candidate_count()), p.trajectories.size(), kSearchChunk, options.spool_dir);
  const std::unique_ptr<ChunkExchange> exchange =
      make_exchange ? make_exchange(*s.results) : std::make_unique<LocalExchange>(*s.results, options.progress);
  s.threads = search_chunks(p, *exchange, options, s.times);
  s.times.search = seconds_since(t0);
  return s;
}

SearchResults run_search(std::unique_ptr<PreparedProblem> problem, const SearchOptions& options, const MakeExchange& make_exchange) {
  CandidateSearch s = search_candidates(*problem, options, make_exchange);
  return summarise_search(std::move(problem), std::move(s.results), options, s.times, s.threads);
}

SearchResults summarise_search(std::unique_ptr<PreparedProblem> problem, std::unique_ptr<CandidateResults> candidates, const SearchOptions& options,
                               const StageTimes& times, int threads) {
  SearchResults r;
  r.problem = std::move(problem);
  r.candidates = std::move(candidates);
  r.details = std::make_shared<SearchResults::Details>();
  r.times = times;
  r.threads = threads > 0 ? threads : thread_count(options);
  const PreparedProblem& p = *r.problem;
  const CandidateResults& table = *r.candidates;
  const long n = static_cast<long>(p.candidate_count());
  if (table.chunks_added() != table.chunks()) throw Error(ExitCode::kUnexpected, "the search's summary asked for before every chunk was in");
  auto t0 = std::chrono::steady_clock::now();
  const std::size_t T = p.trajectories.size();
  for (std::size_t t = 0; t < T; ++t) {
    r.trajectories.push_back(statistics(
        r, p.trajectories[t].name, [&](long c) { return table.valid(c, t); }, [&](long c) { return table.ff(c, t); },
        [&](long c) { return table.status(c, t); }));
    for (long c = 0; c < n; ++c) r.trajectories.back().screened += table.screened(c, t);
  }
  r.task = statistics(
      r, "task", [&](long c) { return table.task_valid(c); }, [&](long c) { return table.task_ff(c); },
      [&](long c) {
        // the first trajectory that rejects it gives the reason
        for (std::size_t t = 0; t < T; ++t)
          if (!table.valid(c, t)) return table.status(c, t);
        return Rejection::kValid;
      });

  // the named locations' full records, evaluated again
  std::vector<long> named;
  for (const Statistics* s : summaries(r)) {
    for (const auto* l : {&s->best, &s->worst})
      if (*l) named.push_back((*l)->candidate);
    for (const LocationSummary& q : s->quantiles) named.push_back(q.candidate);
  }
  r.keep(named);
  for (std::size_t t = 0; t < T; ++t) {
    Statistics& s = r.trajectories[t];
    for (auto* l : {&s.best, &s.worst})
      if (*l) (*l)->record = &r.record((*l)->candidate, t), (*l)->branch = (*l)->record->branch;
    for (LocationSummary& q : s.quantiles) q.record = &r.record(q.candidate, t), q.branch = q.record->branch;
  }
  for (auto* l : {&r.task.best, &r.task.worst})
    if (*l) (*l)->wear = r.task_wear((*l)->candidate);
  for (LocationSummary& q : r.task.quantiles) q.wear = r.task_wear(q.candidate);
  add_reference(r);
  r.times.statistics = seconds_since(t0);

  t0 = std::chrono::steady_clock::now();
  refine_results(r, options);
  r.times.refine = seconds_since(t0);
  return r;
}

std::vector<LocationSeries> best_and_worst_series(const SearchResults& results) {
  const PreparedProblem& p = *results.problem;
  std::vector<LocationSeries> out;
  std::vector<const LocationSummary*> at;
  for (std::size_t t = 0; t < results.trajectories.size(); ++t) {
    const Statistics& s = results.trajectories[t];
    for (const auto& [which, loc] : {std::pair<const char*, const std::optional<LocationSummary>*>{"best", &s.best}, {"worst", &s.worst}}) {
      if (!*loc) continue;
      out.push_back({t, which, {}});
      at.push_back(&**loc);
    }
  }
  // each series alone, in its own slot: the same bytes whatever the thread count
  tbb::global_control control(tbb::global_control::max_allowed_parallelism, static_cast<std::size_t>(std::max(1, results.threads)));
  tbb::enumerable_thread_specific<std::shared_ptr<EvaluationScratch>> scratch([&] { return std::make_shared<EvaluationScratch>(p); });
  tbb::parallel_for(
      tbb::blocked_range<std::size_t>(0, out.size(), 1),
      [&](const tbb::blocked_range<std::size_t>& range) {
        EvaluationScratch& s = *scratch.local();
        for (std::size_t i = range.begin(); i != range.end(); ++i)
          evaluate_candidate(p, results.candidate(at[i]->candidate), out[i].trajectory, s, &out[i].series, at[i]->branch);
      },
      tbb::simple_partitioner());
  return out;
}

CollisionCauses collision_causes(const SearchResults& results, std::size_t trajectory, int most) {
  const PreparedProblem& p = *results.problem;
  CollisionCauses out;
  std::vector<long> rejected;
  for (long c = 0; c < static_cast<long>(p.candidate_count()); ++c)
    if (results.candidates->status(c, trajectory) == Rejection::kCollision) rejected.push_back(c);
  out.rejected = static_cast<long>(rejected.size());
  if (rejected.empty()) return out;
  EvaluationScratch scratch(p);
  std::map<std::string, int> count;
  const std::size_t n = std::min(rejected.size(), static_cast<std::size_t>(most));
  for (std::size_t i = 0; i < n; ++i) {
    const Outcome o = evaluate_candidate(p, results.candidate(rejected[(2 * i + 1) * rejected.size() / (2 * n)]), trajectory, scratch);
    const BranchOutcome* b = o.chosen();
    if (!b || b->status != Rejection::kCollision) continue;
    // the cause without its clearance: "A with B (self-collision" or "A with 'object'"
    std::string what = b->detail.substr(0, b->detail.find(" (clearance"));
    what = what.substr(0, what.find(", clearance"));
    if (what.find("(self-collision") != std::string::npos && what.back() != ')') what += ")";
    ++count[what];
    ++out.evaluated;
  }
  for (const auto& [what, k] : count) out.causes.push_back({what, k});
  std::stable_sort(out.causes.begin(), out.causes.end(), [](const CollisionCause& a, const CollisionCause& b) { return a.count > b.count; });
  return out;
}

TorqueExcess torque_excess(const SearchResults& results, std::size_t trajectory, int most) {
  const PreparedProblem& p = *results.problem;
  TorqueExcess out;
  out.over.assign(static_cast<std::size_t>(p.model.dof()), 0);
  std::vector<long> valid;
  for (long c = 0; c < static_cast<long>(p.candidate_count()); ++c)
    if (results.candidates->valid(c, trajectory)) valid.push_back(c);
  if (valid.empty()) return out;
  EvaluationScratch scratch(p);
  const std::size_t n = std::min(valid.size(), static_cast<std::size_t>(most));
  for (std::size_t i = 0; i < n; ++i) {
    const Outcome o = evaluate_candidate(p, results.candidate(valid[(2 * i + 1) * valid.size() / (2 * n)]), trajectory, scratch);
    const BranchOutcome* b = o.chosen();
    if (!b || b->status != Rejection::kValid || b->wear.peak_tau_ratio.size() != p.model.dof()) continue;
    ++out.evaluated;
    for (int j = 0; j < p.model.dof(); ++j) out.over[static_cast<std::size_t>(j)] += b->wear.peak_tau_ratio[j] > 1.0;
  }
  return out;
}

}  // namespace wearplace
