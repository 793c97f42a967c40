// What merge and an MPI run's rank 0 read from other processes: chunk results in their binary form
// (read_chunk, then kept as CandidateResults keeps them, and their rows streamed back) and a part
// folder's part.json (read_part); the first byte's low bit chooses, its next bits the trajectories.
#include <filesystem>
#include <sstream>
#include <stdexcept>

#include "distributed/parts.hpp"
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace wearplace;
  if (size == 0) return 0;
  if (data[0] & 1) {
    const std::string folder = fuzz::scratch_dir() + "/part";
    std::filesystem::create_directories(folder);
    fuzz::write_input(data + 1, size - 1, "part/part.json");
    fuzz::write_input(data, 0, "part/chunks.bin");
    fuzz::expect_only_input_errors([&] { distributed::read_part(folder); });
    return 0;
  }
  const std::size_t trajectories = static_cast<std::size_t>((data[0] >> 1) % 3 + 1);
  const long candidates = 100, chunk_size = 32;
  fuzz::expect_only_input_errors([&] {
    CandidateResults results(candidates, trajectories, chunk_size, fuzz::scratch_dir());
    std::string_view in(reinterpret_cast<const char*>(data + 1), size - 1);
    while (!in.empty()) {
      ChunkResult chunk;
      try {
        chunk = read_chunk(in, trajectories, chunk_size, candidates);
      } catch (const std::runtime_error&) {
        return;  // refused: what merge and rank 0 expect of a bad form
      }
      if (results.has(chunk.chunk)) return;  // (merge refuses a chunk given twice before it is kept)
      results.add(std::move(chunk));
    }
    if (results.chunks_added() == results.chunks()) {
      std::ostringstream rows;
      for (std::size_t t = 0; t <= trajectories; ++t) results.write_rows(t, rows);
    }
  });
  return 0;
}
