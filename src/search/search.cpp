#include "search/search.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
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

}  // namespace

Candidate SearchResults::candidate(long index) const { return candidate_at(*problem, index); }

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

ChunkOrder make_chunk_order(long n, long size) {
  ChunkOrder o;
  o.size = std::max(1L, size);
  o.chunks = (n + o.size - 1) / o.size;
  o.stride = std::max(1L, static_cast<long>(static_cast<double>(o.chunks) * 0.6180339887498949));
  while (o.chunks > 0 && std::gcd(o.stride, o.chunks) != 1) ++o.stride;
  return o;
}

long ChunkOrder::first(long i) const {
  const auto c = static_cast<unsigned long long>(chunks);
  return static_cast<long>(static_cast<unsigned long long>(i) * static_cast<unsigned long long>(stride) % c) * size;
}

SearchResults run_search(const StudySpec& study, const SearchOptions& options, bool force) {
  const auto t0 = std::chrono::steady_clock::now();
  std::unique_ptr<PreparedProblem> problem = prepare_problem(study, options.stop);
  check_search_size(*problem, force);
  const double setup = seconds_since(t0);
  SearchResults r = run_search(std::move(problem), options);
  r.times.setup = setup;
  return r;
}

SearchResults run_search(std::unique_ptr<PreparedProblem> problem, const SearchOptions& options) {
  SearchResults r;
  auto t0 = std::chrono::steady_clock::now();
  r.problem = std::move(problem);
  const PreparedProblem& p = *r.problem;
  const StudySpec& study = p.study;
  const long n = static_cast<long>(p.candidate_count());

  t0 = std::chrono::steady_clock::now();
  const std::size_t T = p.trajectories.size();
  r.records.resize(static_cast<std::size_t>(n) * T);
  r.threads = options.threads > 0 ? options.threads : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  tbb::global_control control(tbb::global_control::max_allowed_parallelism, static_cast<std::size_t>(r.threads));
  tbb::enumerable_thread_specific<std::shared_ptr<EvaluationScratch>> scratch(
      [&] { return std::make_shared<EvaluationScratch>(p); });
  std::atomic<long> done{0};
  const ChunkOrder order = make_chunk_order(n, kSearchChunk);
  std::mutex progress_mutex;
  tbb::task_group_context context;
  tbb::parallel_for(
      tbb::blocked_range<long>(0, order.chunks, 1),
      [&](const tbb::blocked_range<long>& taken) {
        EvaluationScratch& s = *scratch.local();
        std::vector<Outcome> outcomes;
        for (long i = taken.begin(); i != taken.end(); ++i) {  // (one chunk each: the grain is 1)
          const long first = order.first(i), end = std::min(n, first + order.size);
          for (long c = first; c != end; ++c) {
            if (options.stop && options.stop->load()) {
              context.cancel_group_execution();
              return;
            }
            const Candidate cand = r.candidate(c);
            // the trajectories of one path together (q(s) shared by its speeds)
            for (std::size_t g = 0; g < p.groups.size(); ++g) {
              evaluate_group(p, cand, g, s, outcomes);
              for (std::size_t m = 0; m < outcomes.size(); ++m)
                r.records[static_cast<std::size_t>(c) * T + p.groups[g].trajectories[m]] = make_record(outcomes[m]);
            }
          }
          const long now = done.fetch_add(end - first) + (end - first);
          if (options.progress) {
            std::lock_guard<std::mutex> lock(progress_mutex);
            options.progress(now, n);
          }
        }
      },
      tbb::simple_partitioner(), context);
  if (options.stop && options.stop->load()) throw InterruptedError();
  r.times.search = seconds_since(t0);
  for (const auto& s : scratch) {
    r.times.cpu += s->seconds;
    r.times.layouts += s->layouts;
  }

  t0 = std::chrono::steady_clock::now();
  // the designer's reference: its mounting and yaw matched to the study's lists when they are in them
  std::optional<EvaluationScratch> ref_scratch;
  Candidate ref;
  if (study.search.reference) {
    ref_scratch.emplace(p);
    ref.p = study.search.reference->p;
    for (std::size_t m = 0; m < study.search.mountings.size(); ++m)
      if (study.search.mountings[m].name == study.search.reference->mounting.name) ref.mounting = static_cast<int>(m);
    for (std::size_t y = 0; y < study.search.yaw.size(); ++y)
      if (std::abs(study.search.yaw[y] - study.search.reference->yaw) < 1e-12) ref.yaw = static_cast<int>(y);
  }
  for (std::size_t t = 0; t < T; ++t) {
    r.trajectories.push_back(statistics(
        r, p.trajectories[t].name, [&](long c) { return r.record(c, t).status == Rejection::kValid; },
        [&](long c) { return r.record(c, t).wear.ff; }, [&](long c) { return r.record(c, t).status; }));
    Statistics& s = r.trajectories.back();
    for (long c = 0; c < n; ++c) s.screened += r.record(c, t).screened;
    if (s.best) s.best->record = &r.record(s.best->candidate, t), s.best->branch = s.best->record->branch;
    if (s.worst) s.worst->record = &r.record(s.worst->candidate, t), s.worst->branch = s.worst->record->branch;
    for (LocationSummary& q : s.quantiles) q.record = &r.record(q.candidate, t), q.branch = q.record->branch;
    if (ref_scratch) {
      s.reference_record = make_record(evaluate_candidate(p, ref, t, *ref_scratch));
      LocationSummary l;
      l.p = ref.p;
      l.mounting = study.search.mountings[static_cast<std::size_t>(ref.mounting)].name;
      l.yaw = study.search.yaw[static_cast<std::size_t>(ref.yaw)];
      l.branch = s.reference_record->branch;
      s.reference = l;
      if (s.reference_record->status == Rejection::kValid && s.best)
        s.imp_reference_pct = improvement_pct(s.best->record->wear.ff, s.reference_record->wear.ff);
    }
  }
  // the task: locations valid for every trajectory, each with its own policy branch; W_j weighted
  r.task_wear.resize(static_cast<std::size_t>(n));
  std::vector<double> weights;
  for (const PreparedTrajectory& t : p.trajectories) weights.push_back(t.weight);
  std::vector<char> task_valid(static_cast<std::size_t>(n), 0);
  for (long c = 0; c < n; ++c) {
    std::vector<const WearMetrics*> parts;
    for (std::size_t t = 0; t < T; ++t)
      if (r.record(c, t).status == Rejection::kValid) parts.push_back(&r.record(c, t).wear);
    if (parts.size() != T) continue;
    task_valid[static_cast<std::size_t>(c)] = 1;
    r.task_wear[static_cast<std::size_t>(c)] = combine_work(parts, weights, p.tau_max, p.omega_max);
  }
  r.task = statistics(
      r, "task", [&](long c) { return task_valid[static_cast<std::size_t>(c)] != 0; },
      [&](long c) { return r.task_wear[static_cast<std::size_t>(c)].ff; },
      [&](long c) {
        // the first trajectory that rejects it gives the reason
        for (std::size_t t = 0; t < T; ++t)
          if (r.record(c, t).status != Rejection::kValid) return r.record(c, t).status;
        return Rejection::kValid;
      });
  for (auto* l : {&r.task.best, &r.task.worst})
    if (*l) (*l)->wear = r.task_wear[static_cast<std::size_t>((*l)->candidate)];
  for (LocationSummary& q : r.task.quantiles) q.wear = r.task_wear[static_cast<std::size_t>(q.candidate)];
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

}  // namespace wearplace
