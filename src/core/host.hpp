#pragma once
// Facts of the machine and the clock that run.json records (never results.json: docs/conventions.md, Outputs).

#include <string>
#include <vector>

namespace wearplace {

struct HostCpu {
  std::string model;                           // "AMD EPYC 7B13"
  int logical_cpus = 0;                        // the processors the system lists
  std::vector<std::string> vector_extensions;  // of sse4_2, avx, avx2, fma, avx512f: those it has
  double load_average = -1.0;                  // the 1-minute load average when the run started
};
// the CPU from /proc/cpuinfo and the load from /proc/loadavg (Linux); fields stay empty elsewhere
HostCpu read_host_cpu();
std::string host_name();
// the time now in UTC: "2026-12-13T14:05:00Z", and as a folder name "20261213T140500Z"
std::string utc_now();
std::string utc_stamp();

}  // namespace wearplace
