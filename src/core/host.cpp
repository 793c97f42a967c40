#include "core/host.hpp"

#include <unistd.h>

#include <cctype>
#include <ctime>
#include <fstream>

namespace wearplace {

std::string utc_stamp() {
  const std::time_t t = std::time(nullptr);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y%m%dT%H%M%SZ", std::gmtime(&t));
  return buf;
}

std::string utc_now() {
  const std::time_t t = std::time(nullptr);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&t));
  return buf;
}

std::string host_name() {
  char buf[256] = {};
  return gethostname(buf, sizeof buf - 1) == 0 ? std::string(buf) : std::string("?");
}

HostCpu read_host_cpu() {
  HostCpu cpu;
  std::ifstream info("/proc/cpuinfo");
  std::string line, flags;
  while (std::getline(info, line)) {
    const std::size_t colon = line.find(':');
    if (colon == std::string::npos) continue;
    std::string key = line.substr(0, colon);
    while (!key.empty() && std::isspace(static_cast<unsigned char>(key.back()))) key.pop_back();
    const std::size_t start = line.find_first_not_of(' ', colon + 1);
    const std::string value = start == std::string::npos ? std::string() : line.substr(start);
    if (key == "processor") ++cpu.logical_cpus;
    if (key == "model name" && cpu.model.empty()) cpu.model = value;
    if (key == "flags" && flags.empty()) flags = " " + value + " ";
  }
  for (const char* e : {"sse4_2", "avx", "avx2", "fma", "avx512f"})
    if (flags.find(std::string(" ") + e + " ") != std::string::npos) cpu.vector_extensions.push_back(e);
  std::ifstream load("/proc/loadavg");
  double one = -1.0;
  if (load >> one && one >= 0) cpu.load_average = one;
  return cpu;
}

}  // namespace wearplace
