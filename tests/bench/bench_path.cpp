// Path evaluation per sample: the analytic pose, twist and acceleration at one time (waypoint
// orientation on D, tangent following with jets on E), and the whole sampling of a path at 125 Hz.
#include <benchmark/benchmark.h>

#include "path/path_file.hpp"
#include "path/timed_path.hpp"
#include "test_support.hpp"

namespace wearplace {
namespace {

TimedPath example(const std::string& letter) {
  PathSpec spec = load_path_file(testing::source_path("examples/paths/" + letter + ".yaml"));
  spec.timing.speed = 0.2;
  return TimedPath::build(spec);
}

void BM_PathAt(benchmark::State& state, const std::string& letter) {
  const TimedPath path = example(letter);
  double t = 0.0;
  const double dt = path.duration() / 997.0;
  for (auto _ : state) {
    const PathSample s = path.at(t);
    benchmark::DoNotOptimize(s.alpha.data());
    t += dt;
    if (t > path.duration()) t -= path.duration();
  }
}
BENCHMARK_CAPTURE(BM_PathAt, D_waypoint_orientation, std::string("D"));
BENCHMARK_CAPTURE(BM_PathAt, E_follow_tangent, std::string("E"));

void BM_PathSample125Hz(benchmark::State& state) {
  const TimedPath path = example("B");
  std::size_t n = 0;
  for (auto _ : state) {
    const std::vector<PathSample> samples = path.sample(0.008);
    n = samples.size();
    benchmark::DoNotOptimize(samples.data());
  }
  state.counters["samples"] = static_cast<double>(n);
}
BENCHMARK(BM_PathSample125Hz);

}  // namespace
}  // namespace wearplace

BENCHMARK_MAIN();
