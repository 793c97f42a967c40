// How far a search scales over MPI ranks (issue 32; docs/scale-out.md, "How far it scales"): every chunk
// of a study evaluated on one thread, its seconds and the bytes it sends to rank 0 measured, and rank 0's
// cost of reading and keeping it; then a model of the search's wall clock on R ranks of T threads each,
// which replays those chunks the way MasterExchange hands them out (the take order, batches of
// clamp(left / 8R, 1, 16) chunks per request), each request paying a round trip, rank 0's service taking
// one message at a time at the link's bandwidth and the measured reading cost. The summary after the
// search (statistics, refinement, the files) runs on rank 0 alone and is measured here too.
//
//   scale_model [STUDY.yaml] [--spacing M] [--replicate K] [--latency S] [--bandwidth BYTES_PER_S]
//
// --replicate K: each chunk stands for K chunks of a K-times finer grid (the 1 cm paper grid is about
// 27 times the 3 cm one), its neighbours in the take order spread over the grid alike.

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <numeric>
#include <queue>
#include <sstream>
#include <string>
#include <vector>

#include "search/results_writer.hpp"
#include "search/search.hpp"
#include "study/study.hpp"

using namespace wearplace;

namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

struct ChunkCost {
  double seconds = 0.0;       // one thread's evaluation
  double bytes = 0.0;         // its results as sent to rank 0
  double keep_seconds = 0.0;  // rank 0's reading and keeping of them
};

struct Model {
  double search = 0.0;        // s, the last chunk's results in at rank 0
  double service_busy = 0.0;  // s, rank 0's service thread at work
  long requests = 0;
};

// The search's wall clock on `ranks` ranks of `threads` threads over chunks in take order.
Model simulate(const std::vector<ChunkCost>& chunks, int ranks, int threads, double latency, double bandwidth) {
  const long n = static_cast<long>(chunks.size());
  long next = 0;
  Model m;
  double service_free = 0.0;  // rank 0's service thread: one message at a time
  // (free time, rank, thread): the next thread to want a chunk
  using Slot = std::tuple<double, int, int>;
  std::priority_queue<Slot, std::vector<Slot>, std::greater<Slot>> free;
  for (int r = 0; r < ranks; ++r)
    for (int t = 0; t < threads; ++t) free.emplace(0.0, r, t);
  std::vector<std::vector<long>> queue(static_cast<std::size_t>(ranks));
  std::vector<std::size_t> head(static_cast<std::size_t>(ranks), 0);
  std::vector<double> pending_bytes(static_cast<std::size_t>(ranks), 0.0), pending_keep(static_cast<std::size_t>(ranks), 0.0);
  std::vector<double> rank_ready(static_cast<std::size_t>(ranks), 0.0);  // a request in flight holds the rank's other takers
  double last = 0.0;
  while (!free.empty()) {
    auto [at, r, t] = free.top();
    free.pop();
    auto& q = queue[static_cast<std::size_t>(r)];
    std::size_t& h = head[static_cast<std::size_t>(r)];
    double now = std::max(at, r == 0 ? at : rank_ready[static_cast<std::size_t>(r)]);
    long chunk = -1;
    if (r == 0) {
      if (next < n) chunk = next++;
    } else {
      if (h == q.size() && next < n) {
        // a request with this rank's results so far; the reply after rank 0's service gets to it
        const double arrive = now + latency / 2 + pending_bytes[static_cast<std::size_t>(r)] / bandwidth;
        const double start = std::max(arrive, service_free);
        const double work = pending_keep[static_cast<std::size_t>(r)] + 2e-6;
        service_free = start + work;
        m.service_busy += work;
        pending_bytes[static_cast<std::size_t>(r)] = pending_keep[static_cast<std::size_t>(r)] = 0.0;
        const long k = std::clamp((n - next) / (8L * ranks), 1L, 16L);
        for (long i = 0; i < k && next < n; ++i) q.push_back(next++);
        now = service_free + latency / 2;
        rank_ready[static_cast<std::size_t>(r)] = now;
        ++m.requests;
      }
      if (h < q.size()) chunk = q[h++];
    }
    if (chunk < 0) {
      // this thread is done; a rank's last thread to finish sends what is left
      if (r != 0 && pending_bytes[static_cast<std::size_t>(r)] > 0) {
        const double start = std::max(now + latency / 2 + pending_bytes[static_cast<std::size_t>(r)] / bandwidth, service_free);
        service_free = start + pending_keep[static_cast<std::size_t>(r)];
        m.service_busy += pending_keep[static_cast<std::size_t>(r)];
        pending_bytes[static_cast<std::size_t>(r)] = pending_keep[static_cast<std::size_t>(r)] = 0.0;
        last = std::max(last, service_free);
      }
      last = std::max(last, now);
      continue;
    }
    const ChunkCost& c = chunks[static_cast<std::size_t>(chunk)];
    const double done = now + c.seconds;
    if (r == 0) {
      last = std::max(last, done + c.keep_seconds);
    } else {
      pending_bytes[static_cast<std::size_t>(r)] += c.bytes;
      pending_keep[static_cast<std::size_t>(r)] += c.keep_seconds;
    }
    free.emplace(done, r, t);
  }
  m.search = std::max(last, service_free);
  return m;
}

double quantile(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  return v[static_cast<std::size_t>(q * static_cast<double>(v.size() - 1))];
}

}  // namespace

int main(int argc, char** argv) {
  std::string file = std::string(WEARPLACE_SOURCE_DIR) + "/examples/ur3-paper/study.yaml";
  double spacing = 0.03, latency = 50e-6, bandwidth = 1.0e9;
  int replicate = 1;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--spacing" && i + 1 < argc) spacing = std::atof(argv[++i]);
    else if (a == "--replicate" && i + 1 < argc) replicate = std::max(1, std::atoi(argv[++i]));
    else if (a == "--latency" && i + 1 < argc) latency = std::atof(argv[++i]);
    else if (a == "--bandwidth" && i + 1 < argc) bandwidth = std::atof(argv[++i]);
    else file = a;
  }
  StudySpec study = load_study_file(file);
  study.search.spacing = spacing;
  auto t0 = std::chrono::steady_clock::now();
  std::unique_ptr<PreparedProblem> problem = prepare_problem(study);
  const double setup = seconds_since(t0);
  const long n = static_cast<long>(problem->candidate_count());
  auto results = std::make_unique<CandidateResults>(n, problem->trajectories.size(), kSearchChunk);
  const ChunkOrder order = make_chunk_order(n, kSearchChunk);
  std::vector<ChunkCost> measured;
  EvaluationScratch scratch(*problem);
  for (long i = 0; i < order.chunks; ++i) {
    ChunkCost c;
    t0 = std::chrono::steady_clock::now();
    ChunkResult chunk = evaluate_chunk(*problem, order.chunk(i), kSearchChunk, scratch);
    c.seconds = seconds_since(t0);
    std::string bytes;
    append_chunk(bytes, chunk);
    c.bytes = static_cast<double>(bytes.size());
    t0 = std::chrono::steady_clock::now();
    std::string_view view(bytes);
    results->add(read_chunk(view, problem->trajectories.size(), kSearchChunk, n));
    c.keep_seconds = seconds_since(t0);
    measured.push_back(c);
  }
  SearchOptions options;
  options.threads = 2;
  t0 = std::chrono::steady_clock::now();
  SearchResults r = summarise_search(std::move(problem), std::move(results), options);
  std::ostringstream files;
  files << results_json(r);
  write_candidates_csv(r, files);
  write_task_csv(r, files);
  const double summary = seconds_since(t0);

  std::vector<ChunkCost> chunks;
  for (int k = 0; k < replicate; ++k) chunks.insert(chunks.end(), measured.begin(), measured.end());
  // (the copies one after another, each in the take order: every stretch of them spread over the grid, as a finer grid's take order is)
  std::vector<double> secs, bytes;
  for (const ChunkCost& c : measured) secs.push_back(c.seconds), bytes.push_back(c.bytes);
  const double work = std::accumulate(secs.begin(), secs.end(), 0.0) * replicate;
  const double total_bytes = std::accumulate(bytes.begin(), bytes.end(), 0.0) * replicate;
  double keep = 0.0;
  for (const ChunkCost& c : measured) keep += c.keep_seconds;
  std::printf("%s at %.3g m: %ld candidates, %ld chunks of %ld (x%d: %ld chunks), set-up %.2f s on every rank\n", file.c_str(), spacing, n,
              order.chunks, kSearchChunk, replicate, static_cast<long>(chunks.size()), setup);
  std::printf("per chunk, one thread: mean %.2f ms, median %.2f ms, p90 %.2f ms, p99 %.2f ms, max %.2f ms; total %.1f s of CPU\n",
              1e3 * work / static_cast<double>(chunks.size()), 1e3 * quantile(secs, 0.5), 1e3 * quantile(secs, 0.9), 1e3 * quantile(secs, 0.99),
              1e3 * quantile(secs, 1.0), work);
  std::printf("bytes to rank 0: mean %.0f per chunk, %.1f MB in all; rank 0 reads and keeps them in %.2f s (%.0f MB/s)\n",
              total_bytes / static_cast<double>(chunks.size()), total_bytes / 1e6, keep * replicate, total_bytes / 1e6 / (keep * replicate));
  std::printf("summary on rank 0, 2 threads (statistics, refinement, results.json, candidates.csv, task.csv; no report): %.1f s%s\n", summary,
              replicate > 1 ? " (of the measured grid: it grows with the candidates)" : "");
  std::printf("model: round trip %.0f us, rank 0's link %.2g GB/s\n", latency * 1e6, bandwidth / 1e9);
  for (int copies : {1, replicate}) {
    if (copies == 1 && replicate > 1) continue;
    std::printf("%s: %ld chunks\n", copies == 1 ? "the grid measured" : "the finer grid", static_cast<long>(chunks.size()));
    std::printf("%6s %8s %12s %10s %12s %10s\n", "ranks", "threads", "search s", "speed-up", "efficiency", "rank 0 busy");
    const Model one = simulate(chunks, 1, 1, latency, bandwidth);
    for (int ranks : {1, 2, 8, 64, 256, 1024})
      for (int threads : {1, 2, 8}) {
        if (ranks == 1 && threads == 8) continue;
        const Model m = simulate(chunks, ranks, threads, latency, bandwidth);
        std::printf("%6d %8d %12.2f %10.1f %11.0f%% %9.0f%%\n", ranks, threads, m.search, one.search / m.search,
                    100.0 * one.search / m.search / (ranks * threads), 100.0 * m.service_busy / m.search);
      }
  }
  if (replicate > 1) {
    // the measured grid too, for comparison
    std::printf("the grid measured: %zu chunks\n", measured.size());
    std::printf("%6s %8s %12s %10s %12s\n", "ranks", "threads", "search s", "speed-up", "efficiency");
    const Model one = simulate(measured, 1, 1, latency, bandwidth);
    for (int ranks : {1, 2, 8, 64, 256, 1024}) {
      const Model m = simulate(measured, ranks, 2, latency, bandwidth);
      std::printf("%6d %8d %12.2f %10.1f %11.0f%%\n", ranks, 2, m.search, one.search / m.search, 100.0 * one.search / m.search / (ranks * 2));
    }
  }
  return 0;
}
