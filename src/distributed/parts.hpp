#pragma once
// Shards of one search for batch schedulers without MPI (docs/scale-out.md): `run --shard i/N` evaluates
// every N-th chunk of the take order from the i-th and writes a part folder (part.json: the shard, the
// study and the inputs' hashes; chunks.bin: its chunks' results, each with its own hash); `merge` checks
// that the parts belong to one study and its inputs and cover every chunk once, and puts them together
// into the search's results, from which it writes what a single run writes.

#include <ostream>
#include <string>
#include <utility>
#include <vector>

#include "search/search.hpp"

namespace wearplace::distributed {

struct Shard {
  int index = 0, count = 1;  // the index-th of count, 0-based
};
// "i/N" (0 <= i < N <= 100000); InputError naming `option` otherwise
Shard parse_shard(const std::string& text, const std::string& option);

// What the results depend on, label -> value: the program's version, the study's and every file's
// hash it reads (robot, cell files, meshes, paths), the grid's spacing and the candidates' number.
using Inputs = std::vector<std::pair<std::string, std::string>>;
Inputs inputs_of(const PreparedProblem& problem, const std::string& version);

inline constexpr const char* kPartFile = "part.json";
inline constexpr const char* kChunksFile = "chunks.bin";

// A part folder's part.json, and its chunks.bin streamed to `out` (the shard's chunks in candidate
// order; it must be written first: part.json holds its size and hash).
class PartWriter {
 public:
  PartWriter(const CandidateResults& results, Shard shard);
  void write_chunks(std::ostream& out);
  std::string part_json(const std::string& study_name, const std::string& study_file, const Inputs& inputs) const;

 private:
  const CandidateResults& results_;
  Shard shard_;
  long chunks_ = 0;
  unsigned long long bytes_ = 0, hash_ = 0;
};

// A part folder as merge reads it.
struct Part {
  std::string folder;
  Shard shard;
  std::string study_name, study_file;  // study_file: absolute, or "embedded"
  Inputs inputs;
  long candidates = 0, chunk_size = 0, chunks = 0;
  std::size_t trajectories = 0;
  unsigned long long chunks_bytes = 0, chunks_hash = 0;
};
// Reads part.json and checks chunks.bin's size (InputError naming the folder and what is wrong).
Part read_part(const std::string& folder);

// Checks that the parts are every shard of one split once, of one study and its inputs (InputError
// naming the missing, duplicate or foreign parts); `inputs`: those of the study merge loaded.
void check_parts(const std::vector<Part>& parts, const Inputs& inputs);

// Every part's chunks into `results`, each checked against its hash and the part's (InputError naming
// the part and the chunk for a cut or corrupt chunks.bin).
void merge_parts(const std::vector<Part>& parts, CandidateResults& results);

}  // namespace wearplace::distributed
