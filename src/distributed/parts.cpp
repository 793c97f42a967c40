#include "distributed/parts.hpp"

#include <algorithm>
#include <charconv>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <stdexcept>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "core/error.hpp"
#include "io/json_reader.hpp"
#include "io/json_writer.hpp"
#include "io/output_folder.hpp"
#include "search/results_writer.hpp"

namespace wearplace::distributed {

namespace {

constexpr const char* kPartFormat = "wearplace part";
constexpr long kPartFormatVersion = 1;
constexpr long kMaxShards = 100000;

// 64-bit FNV-1a, fed piece by piece
struct Fnv {
  unsigned long long h = 14695981039346656037ull;
  void add(const char* p, std::size_t n) {
    for (std::size_t i = 0; i < n; ++i) h = (h ^ static_cast<unsigned char>(p[i])) * 1099511628211ull;
  }
  void add(const std::string& s) { add(s.data(), s.size()); }
};

std::string hex(unsigned long long h) { return fmt::format("{:016x}", h); }

// the chunks of a shard: every count-th of the take order from the index-th
std::set<long> shard_chunks(long candidates, long chunk_size, Shard shard) {
  const ChunkOrder order = make_chunk_order(candidates, chunk_size);
  std::set<long> out;
  for (long i = shard.index; i < order.chunks; i += shard.count) out.insert(order.chunk(i));
  return out;
}

std::string part_name(const Part& p) { return fmt::format("'{}' (shard {}/{})", p.folder, p.shard.index, p.shard.count); }

}  // namespace

Shard parse_shard(const std::string& text, const std::string& option) {
  const auto whole_integer = [](std::string_view t, long& v) {
    const auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
    return ec == std::errc() && end == t.data() + t.size() && !t.empty();
  };
  const std::size_t slash = text.find('/');
  long i = -1, n = -1;
  const bool parsed = slash != std::string::npos && whole_integer(std::string_view(text).substr(0, slash), i) &&
                      whole_integer(std::string_view(text).substr(slash + 1), n);
  if (!parsed || n < 1 || n > kMaxShards || i < 0 || i >= n)
    throw InputError(Problem{{"", 0, 0, option}, fmt::format("'{}' is not a shard i/N with 0 <= i < N <= {}", text, kMaxShards),
                             "e.g. --shard 0/4 to --shard 3/4 for four parts (a Slurm array's $SLURM_ARRAY_TASK_ID/$SLURM_ARRAY_TASK_COUNT)"});
  return {static_cast<int>(i), static_cast<int>(n)};
}

Inputs inputs_of(const PreparedProblem& p, const std::string& version) {
  const StudySpec& s = p.study;
  Inputs in;
  in.emplace_back("wearplace", version);
  in.emplace_back("study", s.file.empty() ? "(text)" : io::file_hash(s.file));
  in.emplace_back("robot", urdf_hash(s));
  std::set<std::string> cell_files;
  for (const CellObjectSpec& o : s.cell.objects) {
    if (!o.where.file.empty() && o.where.file != s.file && cell_files.insert(o.where.file).second)
      in.emplace_back("cell file " + display_path(o.where.file, s.base_dir), io::file_hash(o.where.file));
    if (!o.mesh.file.empty()) in.emplace_back("mesh of " + o.name, io::file_hash(o.mesh.file));
  }
  for (const TrajectorySpec& t : s.trajectories)
    if (!t.path.file.empty()) in.emplace_back("path of " + t.name, io::file_hash(t.path.file));
  in.emplace_back("spacing_m", fmt::format("{}", s.search.spacing));
  in.emplace_back("candidates", std::to_string(p.candidate_count()));
  in.emplace_back("trajectories", std::to_string(p.trajectories.size()));
  return in;
}

PartWriter::PartWriter(const CandidateResults& results, Shard shard) : results_(results), shard_(shard) {}

void PartWriter::write_chunks(std::ostream& out) {
  Fnv whole;
  for (long k = 0; k < results_.chunks(); ++k) {
    if (!results_.has(k)) continue;
    const std::string bytes = results_.chunk_bytes(k);
    Fnv one;
    one.add(bytes);
    std::string record;
    const auto size = static_cast<unsigned long long>(bytes.size());
    record.append(reinterpret_cast<const char*>(&size), sizeof size);
    record += bytes;
    record.append(reinterpret_cast<const char*>(&one.h), sizeof one.h);
    out << record;
    whole.add(record);
    bytes_ += record.size();
    ++chunks_;
  }
  hash_ = whole.h;
}

std::string PartWriter::part_json(const std::string& study_name, const std::string& study_file, const Inputs& inputs) const {
  io::JsonWriter j;
  j.begin_object();
  j.field("format", kPartFormat).field("format_version", kPartFormatVersion);
  j.field("note", "one shard of a search: `wearplace merge` puts every shard together into the study's output folder");
  j.field("study", study_name).field("study_file", study_file);
  j.field("shard", shard_.index).field("shards", shard_.count);
  j.field("candidates", results_.candidates()).field("trajectories", results_.trajectories()).field("chunk_size", results_.chunk_size());
  j.field("chunks", chunks_).field("chunks_bytes", static_cast<long>(bytes_)).field("chunks_hash", hex(hash_));
  j.key("inputs").begin_object();
  for (const auto& [label, value] : inputs) j.field(label, value);
  j.end_object();
  j.end_object();
  return j.str();
}

Part read_part(const std::string& folder) {
  namespace fs = std::filesystem;
  const fs::path json = fs::path(folder) / kPartFile;
  if (!fs::is_regular_file(json)) {
    const bool whole = fs::is_regular_file(fs::path(folder) / "results.json");
    throw InputError(Problem{{folder, 0, 0, ""}, whole ? "is the output folder of a whole run, not a part" : "is not a part folder (no part.json)",
                             "give the folders that `wearplace run STUDY --shard i/N --out PART` wrote"});
  }
  const io::Json j = io::read_json_file(json.string());
  if (!j.has("format") || j["format"].type() != io::Json::Type::kString || j["format"].str() != kPartFormat)
    throw InputError(Problem{{json.string(), 0, 0, "format"}, "is not a wearplace part file", "give the folders `run --shard` wrote"});
  if (j["format_version"].integer() != kPartFormatVersion)
    throw InputError(Problem{{json.string(), 0, 0, "format_version"}, fmt::format("is version {}; this wearplace reads {}", j["format_version"].integer(), kPartFormatVersion),
                             "make the parts and merge them with the same wearplace"});
  Part p;
  p.folder = folder;
  p.study_name = j["study"].str();
  p.study_file = j["study_file"].str();
  const long shard = j["shard"].integer(), shards = j["shards"].integer();
  if (shards < 1 || shards > kMaxShards || shard < 0 || shard >= shards)
    throw InputError(Problem{{json.string(), 0, 0, "shard"}, fmt::format("shard {} of {} is none", shard, shards), "make the part again"});
  p.shard = {static_cast<int>(shard), static_cast<int>(shards)};
  p.candidates = j["candidates"].integer();
  const long trajectories = j["trajectories"].integer(), bytes = j["chunks_bytes"].integer();
  p.chunk_size = j["chunk_size"].integer();
  p.chunks = j["chunks"].integer();
  const std::string& hash = j["chunks_hash"].str();
  const std::from_chars_result parsed = std::from_chars(hash.data(), hash.data() + hash.size(), p.chunks_hash, 16);
  if (parsed.ec != std::errc() || parsed.ptr != hash.data() + hash.size() || hash.empty())
    throw InputError(Problem{{json.string(), 0, 0, "chunks_hash"}, fmt::format("'{}' is not a hash of 16 hex digits", hash), "make the part again"});
  for (const auto& [label, value] : j["inputs"].members()) p.inputs.emplace_back(label, value.str());
  if (p.candidates < 0 || p.chunk_size < 1 || trajectories < 1 || p.chunks < 0 || bytes < 0)
    throw InputError(Problem{{json.string(), 0, 0, ""}, "holds a count of candidates, trajectories or chunks, or a size, out of range", "make the part again"});
  p.trajectories = static_cast<std::size_t>(trajectories);
  p.chunks_bytes = static_cast<unsigned long long>(bytes);
  std::error_code ec;
  const auto size = fs::file_size(fs::path(folder) / kChunksFile, ec);
  if (ec || size != p.chunks_bytes)
    throw InputError(Problem{{(fs::path(folder) / kChunksFile).string(), 0, 0, ""},
                             ec ? "is missing" : fmt::format("has {} bytes where part.json says {}: it is cut or was replaced", size, p.chunks_bytes),
                             "make this part again (`wearplace run STUDY --shard i/N`)"});
  return p;
}

void check_parts(const std::vector<Part>& parts, const Inputs& inputs) {
  if (parts.empty()) throw InputError("no part folders given", "give every folder of `run --shard i/N`");
  const Part& first = parts.front();
  std::vector<Problem> problems;
  // foreign: another study, other inputs, another split
  for (const Part& p : parts) {
    if (p.shard.count != first.shard.count)
      problems.push_back({{p.folder, 0, 0, "shards"}, fmt::format("is a shard of {} parts; '{}' of {}", p.shard.count, first.folder, first.shard.count),
                          "merge the parts of one split"});
    for (const auto& input : inputs) {
      const std::string& label = input.first;
      auto it = std::find_if(p.inputs.begin(), p.inputs.end(), [&label](const auto& kv) { return kv.first == label; });
      if (it == p.inputs.end() || it->second != input.second)
        problems.push_back({{p.folder, 0, 0, "inputs." + label},
                            fmt::format("was made with {} '{}', the study here has '{}'", label, it == p.inputs.end() ? std::string("none") : it->second,
                                        input.second),
                            "a part of another study or of changed inputs: make it again from this study"});
    }
    if (p.inputs.size() != inputs.size() && problems.empty())
      problems.push_back({{p.folder, 0, 0, "inputs"}, fmt::format("records {} inputs, the study here {}", p.inputs.size(), inputs.size()),
                          "a part of another study: make it again from this study"});
  }
  if (!problems.empty()) throw InputError(problems);
  // duplicate and missing shards
  std::map<int, std::vector<std::string>> by_shard;
  for (const Part& p : parts) by_shard[p.shard.index].push_back(p.folder);
  for (const auto& [index, folders] : by_shard)
    if (folders.size() > 1)
      problems.push_back({{folders[1], 0, 0, "shard"}, fmt::format("is shard {}/{} again (also '{}')", index, first.shard.count, folders[0]),
                          "give each shard once"});
  std::vector<std::string> missing;
  for (int i = 0; i < first.shard.count; ++i)
    if (!by_shard.count(i)) missing.push_back(fmt::format("{}/{}", i, first.shard.count));
  if (!missing.empty())
    problems.push_back({{"", 0, 0, ""}, fmt::format("{} missing: {}", missing.size() == 1 ? "a shard is" : fmt::format("{} shards are", missing.size()),
                                                    fmt::join(missing, ", ")),
                        "run `wearplace run STUDY --shard i/N` for each and give every part"});
  if (!problems.empty()) throw InputError(problems);
}

void merge_parts(const std::vector<Part>& parts, CandidateResults& results) {
  for (const Part& p : parts) {
    const std::set<long> expected = shard_chunks(results.candidates(), results.chunk_size(), p.shard);
    if (p.candidates != results.candidates() || p.trajectories != results.trajectories() || p.chunk_size != results.chunk_size() ||
        p.chunks != static_cast<long>(expected.size()))
      throw InputError(Problem{{p.folder, 0, 0, "chunks"}, fmt::format("holds {} chunks of {} candidates; shard {}/{} of this study is {} chunks of {}", p.chunks,
                                                                      p.candidates, p.shard.index, p.shard.count, expected.size(), results.candidates()),
                               "make this part again from this study"});
    const std::string file = (std::filesystem::path(p.folder) / kChunksFile).string();
    std::ifstream in(file, std::ios::binary);
    Fnv whole;
    const auto corrupt = [&](long k, const std::string& what) {
      return InputError(Problem{{file, 0, 0, ""}, fmt::format("{} of {} is {}", k < 0 ? std::string("a chunk") : fmt::format("chunk {}", k), part_name(p), what),
                                "the part is damaged: make it again (`wearplace run STUDY --shard i/N`)"});
    };
    for (long read = 0; read < p.chunks; ++read) {
      unsigned long long size = 0, hash = 0;
      if (!in.read(reinterpret_cast<char*>(&size), sizeof size) || size > p.chunks_bytes) throw corrupt(-1, "cut");
      std::string bytes(size, '\0');
      if (!in.read(bytes.data(), static_cast<std::streamsize>(size)) || !in.read(reinterpret_cast<char*>(&hash), sizeof hash)) throw corrupt(-1, "cut");
      Fnv one;
      one.add(bytes);
      if (one.h != hash) throw corrupt(-1, "corrupt (its hash does not match)");
      whole.add(reinterpret_cast<const char*>(&size), sizeof size);
      whole.add(bytes);
      whole.add(reinterpret_cast<const char*>(&hash), sizeof hash);
      std::string_view view(bytes);
      ChunkResult chunk;
      try {
        chunk = read_chunk(view, results.trajectories(), results.chunk_size(), results.candidates());
      } catch (const std::runtime_error& e) {
        throw corrupt(-1, fmt::format("malformed: {}", e.what()));
      }
      if (!expected.count(chunk.chunk)) throw corrupt(chunk.chunk, fmt::format("not one of shard {}/{}'s", p.shard.index, p.shard.count));
      if (results.has(chunk.chunk)) throw corrupt(chunk.chunk, "in another part too");
      results.add(std::move(chunk));
    }
    if (whole.h != p.chunks_hash) throw corrupt(-1, "not the one part.json describes (the file's hash does not match)");
  }
  if (results.chunks_added() != results.chunks())
    throw InputError(fmt::format("the parts hold {} of the study's {} chunks", results.chunks_added(), results.chunks()), "give every part of the split");
}

}  // namespace wearplace::distributed
