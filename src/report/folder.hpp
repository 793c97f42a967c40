#pragma once
// An output folder of `wearplace run` as the report reads it (results.json, candidates.csv, task.csv,
// run.json, scene.json and its meshes), the locations in it, and the report's number formats.

#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/spatial.hpp"
#include "io/csv.hpp"
#include "io/json_reader.hpp"

namespace wearplace::report {

using io::Json;

struct Location {
  long candidate = -1;
  Vector3 p = Vector3::Zero();
  std::string mounting;
  double ff = 0.0;
};

struct Folder {
  std::string dir;
  Json results, run, scene, comparison;
  bool has_run = false, has_scene = false, has_comparison = false;  // comparison.json: `wearplace compare`
  io::TextCsvTable candidates;
  std::optional<io::TextCsvTable> task;
  std::map<std::string, std::vector<Vector3>> meshes;  // scene/*.stl by name, read once for every view
};

// Throws InputError naming the file and key when the folder is not a complete wearplace output.
Folder load_folder(const std::string& dir);

double to_double(std::string_view s, const io::TextCsvTable& t, std::size_t row);
Vector3 vec3(const Json& j);

// the valid locations of one trajectory (candidates.csv) and of the task (task.csv)
std::vector<Location> valid_locations(const Folder& f, const std::string& trajectory);
std::vector<Location> task_locations(const Folder& f);

struct RejectedPoint {
  Vector3 p;
  std::string reason;
};
// per candidate that some trajectory evaluated beyond the reach screen: the task's reason (the first
// trajectory that rejects it; a trajectory that screened it out counts as unreachable)
std::vector<RejectedPoint> task_rejections(const Folder& f, const std::vector<std::string>& trajectories, std::map<std::string, long>& counts,
                                           long& screened_everywhere);

// number formats of the report: 4 significant digits ("n/a" when not finite), percentages to 0.1,
// positions to the mm
std::string fnum(double v, int digits = 4);
std::string fpct(double v);
std::string fpos(double v);
std::string fpos4(double v);  // refined positions, to 0.1 mm
std::string fvec(const Vector3& v, int digits = 4);
std::string deg(double rad);
std::string rejection_text(const Json& rejections);
std::string robustness_text(const Json& stats);
// a best location's refinement past the grid (results.json best.refined), in a few sentences
std::string refined_text(const Json& refined);

}  // namespace wearplace::report
