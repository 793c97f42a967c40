#include "search/results_writer.hpp"

#include <cmath>
#include <filesystem>
#include <sstream>

#include <fmt/format.h>

#include "cell/collision_shapes.hpp"
#include "io/csv.hpp"
#include "io/json_writer.hpp"
#include "io/stl.hpp"
#include "problem/arms.hpp"
#include "kinematics/forward_kinematics.hpp"
#include "io/output_folder.hpp"

namespace wearplace {

namespace {

std::vector<double> to_vector(const VectorX& v) { return std::vector<double>(v.data(), v.data() + v.size()); }

void write_wear(io::JsonWriter& j, const WearMetrics& w, bool full) {
  j.field("ff", w.ff).field("A", w.A).field("sigma", w.sigma);
  j.key("w").values(to_vector(w.w));
  j.key("W_J").values(to_vector(w.W));
  if (!full) return;
  j.field("energy_J", w.energy);
  j.key("peak_tau_ratio").values(to_vector(w.peak_tau_ratio));
  j.key("rms_tau").values(to_vector(w.rms_tau));
  j.key("peak_omega_ratio").values(to_vector(w.peak_omega_ratio));
}

// best.refined: the best refined start, each start, and the ff around the refined point
void write_refinement(io::JsonWriter& j, const PreparedProblem& p, const Refinement& ref, bool task) {
  const RefinedStart& b = ref.refined();
  j.key("refined").begin_object();
  j.field("optimiser", "COBYLA");
  j.key("position_m").values({b.at.p.x(), b.at.p.y(), b.at.p.z()});
  j.field("mounting", p.study.search.mountings[static_cast<std::size_t>(b.at.mounting)].name);
  j.field("yaw_rad", p.study.search.yaw[static_cast<std::size_t>(b.at.yaw)] + b.turn[2]);
  if (b.base) {
    // the mounting turned: its tilt about the cell's x and y, and the base's rotation X_CB (row by row)
    j.key("tilt_rad").values({b.turn[0], b.turn[1]});
    const Matrix3& R = b.base->R_CB;
    j.key("base_rotation").values({R(0, 0), R(0, 1), R(0, 2), R(1, 0), R(1, 1), R(1, 2), R(2, 0), R(2, 1), R(2, 2)});
  }
  if (!task) j.field("branch", b.branch);
  if (!task && p.rolls.free) j.field("roll_rad", b.at.roll);
  write_wear(j, b.wear, !task);
  if (ref.record) j.field("min_clearance_m", ref.record->min_clearance).field("min_singularity", ref.record->min_singularity);
  j.field("improvement_over_grid_pct", improvement_pct(b.wear.ff, ref.grid_ff()));
  j.field("evaluations", b.evaluations).field("budget_spent", b.budget_spent).field("start_candidate", b.start_candidate);
  const Vector3 start = candidate_at(p, b.start_candidate).p;
  j.key("start_position_m").values({start.x(), start.y(), start.z()});
  j.key("starts").begin_array();
  for (const RefinedStart& s : ref.starts) {
    j.begin_object();
    j.field("start_candidate", s.start_candidate).field("start_ff", s.start_ff);
    const Vector3 from = candidate_at(p, s.start_candidate).p;
    j.key("start_position_m").values({from.x(), from.y(), from.z()});
    j.key("position_m").values({s.at.p.x(), s.at.p.y(), s.at.p.z()});
    j.field("ff", s.wear.ff).field("evaluations", s.evaluations).field("budget_spent", s.budget_spent);
    j.end_object();
  }
  j.end_array();
  const PlacementTolerance& t = ref.tolerance;
  j.key("tolerance").begin_object();
  j.field("radius_m", t.radius).field("points", t.points).field("invalid_points", t.invalid);
  j.field("ff_min", t.ff_min).field("ff_max", t.ff_max);
  j.field("gain_against", t.against_reference ? "reference" : "mean").field("ff_gain_lost", t.ff_lost);
  j.field("keeps_gain_within_m", t.keeps_gain);
  j.end_object();
  j.end_object();
}

void write_location(io::JsonWriter& j, const LocationSummary& l, bool task, const PreparedProblem* p = nullptr,
                    const Refinement* refined = nullptr) {
  j.begin_object();
  if (l.candidate >= 0) j.field("candidate", l.candidate);
  j.key("position_m").values({l.p.x(), l.p.y(), l.p.z()});
  if (l.candidate >= 0)
    j.key("grid_index").values({static_cast<double>(l.index[0]), static_cast<double>(l.index[1]), static_cast<double>(l.index[2])});
  j.field("mounting", l.mounting).field("yaw_rad", l.yaw);
  if (task) {
    write_wear(j, l.wear, false);
  } else if (l.record) {
    j.field("branch", l.record->branch);
    if (p && p->rolls.free) j.field("roll_rad", l.record->roll);
    write_wear(j, l.record->wear, true);
    j.field("min_clearance_m", l.record->min_clearance).field("min_singularity", l.record->min_singularity);
  }
  if (p && refined) write_refinement(j, *p, *refined, task);
  j.end_object();
}

void write_statistics(io::JsonWriter& j, const PreparedProblem& p, const Statistics& s, bool task) {
  j.field("candidates", s.candidates).field("screened_out", s.screened).field("valid", s.valid);
  j.key("best");
  if (s.best) write_location(j, *s.best, task, &p, s.refined ? &*s.refined : nullptr);
  else j.null();
  j.key("worst");
  if (s.worst) write_location(j, *s.worst, task, &p);
  else j.null();
  if (s.valid > 0) {
    j.field("ff_mean", s.ff_mean).field("imp_WB_pct", s.imp_WB_pct).field("imp_AB_pct", s.imp_AB_pct);
  } else {
    j.key("ff_mean").null().key("imp_WB_pct").null().key("imp_AB_pct").null();
  }
  j.key("quantile_locations").begin_array();
  for (const LocationSummary& q : s.quantiles) write_location(j, q, task, &p);
  j.end_array();
  j.key("robustness").begin_object();
  j.field("neighbours", s.robustness.neighbours).field("invalid_neighbours", s.robustness.invalid);
  j.field("ff_min", s.robustness.ff_min).field("ff_max", s.robustness.ff_max);
  j.end_object();
  j.key("rejections").begin_object();
  for (const auto& [reason, count] : s.rejections) j.field(to_string(reason), count);
  j.end_object();
  j.key("valid_ff").values(s.valid_ff);
}

}  // namespace

std::string display_path(const std::string& path, const std::string& base_dir);

// the robot's collision shapes: how many capsules, and every link pair not checked for self-collision and why
void write_robot_collision(io::JsonWriter& j, const PreparedProblem& p, const StudySpec& study) {
  const RobotShapes& shapes = p.world->shapes();
  j.key("collision").begin_object();
  j.field("capsules", static_cast<long>(shapes.capsules.size()));
  if (!study.robot_options.srdf.empty())
    j.field("srdf", display_path(study.robot_options.srdf, study.base_dir)).field("srdf_hash", io::file_hash(study.robot_options.srdf));
  j.field("self_collision", p.world->cell().collision.self_collision);
  j.key("unchecked_pairs").begin_array();
  for (const UncheckedPair& u : shapes.unchecked) {
    j.begin_object();
    j.key("links").begin_array().value(u.first).value(u.second).end_array();
    j.field("why", to_string(u.why));
    if (!u.detail.empty()) j.field("srdf_reason", u.detail);
    j.end_object();
  }
  j.end_array();
  j.end_object();
}

std::string display_path(const std::string& path, const std::string& base_dir) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::path rel = fs::relative(fs::path(path), fs::path(base_dir.empty() ? "." : base_dir), ec);
  if (!ec && !rel.empty() && rel.string().rfind("..", 0) != 0) return rel.string();
  return fs::path(path).filename().string();
}

std::string results_json(const SearchResults& r) {
  const PreparedProblem& p = *r.problem;
  const StudySpec& study = p.study;
  io::JsonWriter j;
  j.begin_object();
  j.field("schema_version", 1);
  j.field("study", study.name);
  j.field("slug", slug(study.name));

  j.key("robot").begin_object();
  j.field("name", p.model.name);
  const bool builtin = is_builtin_robot(study.robot_urdf);
  j.field("urdf", builtin ? "builtin:" + study.robot_urdf : display_path(study.robot_urdf, study.base_dir));
  j.field("urdf_hash", urdf_hash(study));
  j.field("tip", p.model.tip_frame);
  j.key("joints").begin_array();
  for (const Joint& joint : p.model.joints) {
    j.begin_object();
    j.field("name", joint.name).field("tau_max", joint.tau_max).field("omega_max", joint.omega_max);
    j.field("q_min", joint.q_min).field("q_max", joint.q_max);
    j.end_object();
  }
  j.end_array();
  if (p.arms.front().held >= 0) {
    // a 7-axis arm's free joint and the values it is held at (rad or m, and as branch names show them)
    const Joint& held = p.model.joints[static_cast<std::size_t>(p.arms.front().held)];
    j.key("redundancy").begin_object();
    j.field("free_joint", held.name).field("joint", p.arms.front().held + 1).field("unit", held.is_revolute() ? "deg" : "m");
    std::vector<double> values;
    for (const ArmVariant& arm : p.arms) values.push_back(arm.value);
    j.key("values").values(values);
    j.key("names").begin_array();
    for (const ArmVariant& arm : p.arms) j.value(held_value(held, arm.value));
    j.end_array();
    j.end_object();
  }
  j.key("tool").begin_object();
  const Vector3 tcp = study.tool.X_Tool0Tcp.translation();
  j.key("tcp_xyz_m").values({tcp.x(), tcp.y(), tcp.z()});
  j.field("mass_kg", study.tool.mass);
  j.field("capsules", study.tool.capsules.size());
  if (p.rolls.free) {
    j.key("roll").begin_object().field("free", true).field("samples", static_cast<long>(p.rolls.angles.size()));
    j.field("tip_on_axis", p.rolls.tip_on_axis).end_object();
  }
  j.end_object();
  if (p.world) write_robot_collision(j, p, study);
  if (study.criterion.torque == JointTorque::kMotor) {
    // which torque wears the joints, and the drives it carries (absent: the gear's, the paper's)
    j.key("criterion").begin_object().field("torque", "motor");
    j.field("coulomb_smoothing_speed", kCoulombSmoothingSpeed);
    j.key("drives").begin_array();
    for (const Joint& joint : p.model.joints) {
      j.begin_object().field("joint", joint.name).field("armature", joint.drive.armature).field("viscous", joint.drive.viscous);
      j.field("coulomb", joint.drive.coulomb).field("offset", joint.drive.offset).end_object();
    }
    j.end_array().end_object();
  }
  j.key("warnings").begin_array();
  for (const std::string& w : p.robot_warnings) j.value(w);
  for (const std::string& w : r.robot_warnings) j.value(w);
  j.end_array();
  j.end_object();

  j.key("gravity").values({study.gravity.x(), study.gravity.y(), study.gravity.z()});
  j.key("cell").begin_array();
  if (p.world) {
    for (const CellObject& o : p.world->cell().objects) {
      j.begin_object();
      j.field("name", o.spec.name).field("role", to_string(o.spec.role)).field("shape", to_string(o.spec.shape));
      j.field("follows_base", o.spec.follows_base);
      if (o.spec.shape == ShapeKind::kMesh) {
        j.field("file", display_path(o.spec.mesh.file, study.base_dir)).field("file_hash", io::file_hash(o.spec.mesh.file));
        j.field("scale", o.info.scale_source);
      }
      j.field("triangles", o.info.triangles).field("closed", o.info.watertight);
      if (o.spec.shape != ShapeKind::kPlane) {
        j.key("bounds_min_m").values({o.bounds.min().x(), o.bounds.min().y(), o.bounds.min().z()});
        j.key("bounds_max_m").values({o.bounds.max().x(), o.bounds.max().y(), o.bounds.max().z()});
      }
      j.end_object();
    }
  }
  j.end_array();

  j.key("grid").begin_object();
  j.field("spacing_m", p.grid.spacing);
  j.key("anchor_m").values({p.grid.anchor.x(), p.grid.anchor.y(), p.grid.anchor.z()});
  j.key("region_min_m").values({p.grid.region.min.x(), p.grid.region.min.y(), p.grid.region.min.z()});
  j.key("region_max_m").values({p.grid.region.max.x(), p.grid.region.max.y(), p.grid.region.max.z()});
  j.field("region_is_default", p.grid.region_is_default);
  j.field("points", p.grid.points.size()).field("excluded_points", p.grid.excluded_keep_out);
  j.key("mountings").begin_array();
  for (const Mounting& m : study.search.mountings) j.value(m.name);
  j.end_array();
  j.key("yaw_rad").values(study.search.yaw);
  j.field("candidates", static_cast<long>(p.candidate_count()));
  j.field("branches", study.search.branches == SearchSpec::Branches::kBest ? "best"
                      : study.search.branches == SearchSpec::Branches::kAll ? "all"
                                                                            : "list");
  const SearchSpec::Refine& refine = study.search.refine;
  j.key("refine");
  if (refine.enabled) {
    j.begin_object();
    j.field("starts", refine.starts).field("max_evaluations", refine.max_evaluations).field("tolerance_m", refine.tolerance_m);
    j.end_object();
  } else {
    j.value(false);
  }
  j.end_object();

  j.key("simulation").begin_object();
  const SimulationSpec& sim = study.simulation;
  j.field("dt_s", sim.dt).field("dynamics_every", sim.dynamics_every);
  j.field("position_limits", sim.position_limits).field("speed_limits", sim.speed_limits);
  j.field("singularity_threshold", sim.singularity ? sim.singularity_threshold : 0.0);
  j.field("collisions", sim.collisions).field("torque_limits", sim.torque_limits);
  if (sim.simbody_dynamics) j.field("dynamics", "simbody");  // (the default, newton-euler, is not written)
  j.end_object();

  j.key("trajectories").begin_array();
  for (std::size_t t = 0; t < p.trajectories.size(); ++t) {
    const PreparedTrajectory& pt = p.trajectories[t];
    const TrajectorySpec& ts = study.trajectories[t];
    const Statistics& s = r.trajectories[t];
    j.begin_object();
    j.field("name", pt.name);
    j.field("path", ts.path.file.empty() ? std::string("inline") : display_path(ts.path.file, study.base_dir));
    if (!ts.path.file.empty()) j.field("path_hash", io::file_hash(ts.path.file));
    j.field("speed_m_s", pt.speed).field("weight", pt.weight).field("length_m", pt.length).field("duration_s", pt.duration);
    j.field("samples", pt.samples.size()).field("dt_s", sim.dt);
    j.key("timeseries").begin_object();
    if (s.best) j.field("best", timeseries_file(pt.name, "best"));
    if (s.worst) j.field("worst", timeseries_file(pt.name, "worst"));
    j.end_object();
    write_statistics(j, p, s, false);
    j.key("reference");
    if (s.reference && s.reference_record) {
      j.begin_object();
      j.key("position_m").values({s.reference->p.x(), s.reference->p.y(), s.reference->p.z()});
      j.field("mounting", s.reference->mounting).field("yaw_rad", s.reference->yaw);
      j.field("status", to_string(s.reference_record->status));
      if (s.reference_record->status == Rejection::kValid) {
        j.field("branch", s.reference_record->branch);
        if (p.rolls.free) j.field("roll_rad", s.reference_record->roll);
        write_wear(j, s.reference_record->wear, true);
      } else {
        j.field("first_failing_time_s", s.reference_record->failed_time).field("detail", s.reference_record->detail);
      }
      j.end_object();
    } else {
      j.null();
    }
    j.key("imp_reference_pct");
    if (s.imp_reference_pct) j.value(*s.imp_reference_pct);
    else j.null();
    j.end_object();
  }
  j.end_array();

  j.key("task").begin_object();
  j.field("note", "locations valid for every trajectory; each trajectory uses its own policy branch; W_j weighted by the "
                  "trajectories' weights");
  write_statistics(j, p, r.task, true);
  j.end_object();
  j.end_object();
  return j.str();
}

namespace {

std::string candidates_csv_header(const PreparedProblem& p) {
  std::string out = "trajectory,candidate,x,y,z,mounting,yaw_rad,branch,status,first_failing_time_s,ff,A,sigma";
  for (int j = 1; j <= p.model.dof(); ++j) out += fmt::format(",w{}", j);
  out += ",energy_J,peak_tau_ratio,peak_omega_ratio,min_clearance_m,min_singularity,valid_branches";
  out += p.rolls.free ? ",roll_rad\n" : "\n";  // (a free roll's: its best sample, or the furthest one's)
  return out;
}

std::string task_csv_header(const PreparedProblem& p) {
  std::string out = "candidate,x,y,z,mounting,yaw_rad,ff,A,sigma";
  for (int j = 1; j <= p.model.dof(); ++j) out += fmt::format(",w{}", j);
  return out + '\n';
}

}  // namespace

void append_candidate_row(std::string& out, const PreparedProblem& p, long c, std::size_t t, const Record& rec) {
  const int n = p.model.dof();
  const Candidate cand = candidate_at(p, c);
  out += fmt::format("{},{},{},{},{},{},{},{},{},", io::csv_field(p.trajectories[t].name), c, cand.p.x(), cand.p.y(), cand.p.z(),
                     io::csv_field(p.study.search.mountings[static_cast<std::size_t>(cand.mounting)].name),
                     p.study.search.yaw[static_cast<std::size_t>(cand.yaw)], rec.branch, to_string(rec.status));
  if (rec.status == Rejection::kValid) {
    out += fmt::format(",{},{},{}", rec.wear.ff, rec.wear.A, rec.wear.sigma);
    for (int j = 0; j < n; ++j) out += fmt::format(",{}", rec.wear.w[j]);
    out += fmt::format(",{},{},{},{},{},{}", rec.wear.energy, rec.wear.peak_tau_ratio.maxCoeff(), rec.wear.peak_omega_ratio.maxCoeff(),
                       std::isfinite(rec.min_clearance) ? fmt::format("{}", rec.min_clearance) : std::string(), rec.min_singularity,
                       rec.valid_branches);
  } else {
    out += fmt::format("{},,,,", rec.failed_time);
    for (int j = 0; j < n; ++j) out += ",";
    out += fmt::format(",,,,{},{}", rec.min_singularity, rec.valid_branches);
  }
  if (p.rolls.free) out += fmt::format(",{}", rec.roll);
  out += '\n';
}

void write_candidates_csv(const SearchResults& r, std::ostream& out) {
  out << candidates_csv_header(*r.problem);
  for (std::size_t t = 0; t < r.problem->trajectories.size(); ++t) r.candidates->write_rows(t, out);
}

std::string candidates_csv(const SearchResults& r) {
  std::ostringstream out;
  write_candidates_csv(r, out);
  return out.str();
}

void append_task_row(std::string& out, const PreparedProblem& p, long c, const WearMetrics& w) {
  const Candidate cand = candidate_at(p, c);
  out += fmt::format("{},{},{},{},{},{},{},{},{}", c, cand.p.x(), cand.p.y(), cand.p.z(),
                     io::csv_field(p.study.search.mountings[static_cast<std::size_t>(cand.mounting)].name),
                     p.study.search.yaw[static_cast<std::size_t>(cand.yaw)], w.ff, w.A, w.sigma);
  for (int j = 0; j < p.model.dof(); ++j) out += fmt::format(",{}", w.w[j]);
  out += '\n';
}

void write_task_csv(const SearchResults& r, std::ostream& out) {
  out << task_csv_header(*r.problem);
  r.candidates->write_rows(r.problem->trajectories.size(), out);
}

std::string task_csv(const SearchResults& r) {
  std::ostringstream out;
  write_task_csv(r, out);
  return out.str();
}

std::string series_csv(const Series& s, int n) {
  std::string out = "t";
  for (const char* prefix : {"q", "qd", "qdd", "tau", "p"})
    for (int j = 1; j <= n; ++j) out += fmt::format(",{}{}", prefix, j);
  out += '\n';
  for (std::size_t k = 0; k < s.t.size(); ++k) {
    out += fmt::format("{}", s.t[k]);
    for (const auto* v : {&s.q, &s.qd, &s.qdd, &s.tau})
      for (int j = 0; j < n; ++j) out += fmt::format(",{}", (*v)[k][j]);
    for (int j = 0; j < n; ++j) out += fmt::format(",{}", s.tau[k][j] * s.qd[k][j]);
    out += '\n';
  }
  return out;
}

std::string urdf_hash(const StudySpec& study) {
  return is_builtin_robot(study.robot_urdf) ? io::text_hash(builtin_robot_urdf(study.robot_urdf)) : io::file_hash(study.robot_urdf);
}

std::string run_json(const SearchResults& r, const RunInfo& info) {
  io::JsonWriter j;
  j.begin_object();
  j.field("version", info.version).field("git_revision", info.git_revision);
  j.field("command_line", info.command_line).field("study_file", info.study_file).field("host", info.host).field("started_utc", info.started_utc);
  j.key("cpu").begin_object().field("model", info.cpu.model).field("logical_cpus", info.cpu.logical_cpus);
  j.key("vector_extensions").begin_array();
  for (const std::string& e : info.cpu.vector_extensions) j.value(e);
  j.end_array();
  if (info.cpu.load_average >= 0) j.field("load_average_at_start", info.cpu.load_average);
  j.end_object();
  j.field("threads", r.threads).field("ranks", info.ranks);
  j.key("seconds").begin_object();
  j.field("setup", r.times.setup).field("search", r.times.search).field("statistics", r.times.statistics).field("refine", r.times.refine);
  if (info.report_seconds >= 0) j.field("report", info.report_seconds);
  j.field("total", info.total_seconds);
  j.end_object();
  j.key("cpu_seconds_by_stage").begin_object();
  j.field("reach_screen", r.times.cpu.screen).field("kinematics", r.times.cpu.kinematics);
  j.field("clearance", r.times.cpu.clearance).field("dynamics", r.times.cpu.dynamics);
  j.end_object();
  j.key("dynamics_layouts").begin_object();
  j.field("smooth", r.times.layouts.smooth).field("breakpoints", r.times.layouts.breakpoints);
  j.end_object();
  j.key("diagnostics").begin_array();
  for (const Diagnostic& d : info.diagnostics)
    j.begin_object().field("severity", d.severity == Severity::kWarning ? "warning" : "note").field("text", d.to_string()).end_object();
  j.end_array();
  j.end_object();
  return j.str();
}

}  // namespace wearplace

namespace wearplace {

std::string timeseries_file(const std::string& trajectory, const std::string& which) {
  return fmt::format("timeseries/{}-{}.csv", slug(trajectory), which);
}

namespace {

std::string mesh_file_name(const std::string& object, std::size_t index) {
  return fmt::format("scene/{:02d}-{}.stl", index, slug(object).empty() ? std::string("object") : slug(object));
}

void write_pose(io::JsonWriter& j, const Pose& X) {
  const Matrix3 R = X.linear();
  j.key("position_m").values({X.translation().x(), X.translation().y(), X.translation().z()});
  j.key("rotation").values({R(0, 0), R(0, 1), R(0, 2), R(1, 0), R(1, 1), R(1, 2), R(2, 0), R(2, 1), R(2, 2)});
}

// every corner of every triangle, in order (binary STL's layout)
std::vector<Vector3> triangle_corners(const TriangleMesh& mesh) {
  std::vector<Vector3> corners;
  corners.reserve(3 * mesh.triangles.size());
  for (const auto& t : mesh.triangles)
    for (int v : t) corners.push_back(mesh.vertices[static_cast<std::size_t>(v)]);
  return corners;
}

// the robot's capsules (cell frame) at the start of `trajectory` from a candidate, on its policy branch,
// and its bodies' poses there (for their visual meshes); a capsule of a body drawn by its visual says so
void write_robot(io::JsonWriter& j, const SearchResults& r, const std::string& label, long candidate, std::size_t trajectory,
                 const std::vector<TriangleMesh>& visuals, EvaluationScratch& scratch) {
  const PreparedProblem& p = *r.problem;
  const Candidate c = r.candidate(candidate);
  Series series;
  const Outcome o = evaluate_candidate(p, c, trajectory, scratch, &series, r.record(candidate, trajectory).branch);
  if (o.status != Rejection::kValid || series.q.empty()) return;
  const Pose X_CB = candidate_pose(p, c);
  KinematicsData fk(p.model);
  calc_forward_kinematics(p.model, series.q.front(), fk);
  j.begin_object();
  j.field("label", label).field("trajectory", p.trajectories[trajectory].name).field("candidate", candidate);
  j.field("branch", r.record(candidate, trajectory).branch);
  write_pose(j, X_CB);
  j.key("q_rad").values(std::vector<double>(series.q.front().data(), series.q.front().data() + series.q.front().size()));
  j.key("body_poses").begin_array();
  for (std::size_t b = 0; b < p.model.bodies.size(); ++b) {
    j.begin_object();
    write_pose(j, X_CB * fk.X_RB[b]);
    j.end_object();
  }
  j.end_array();
  j.key("capsules").begin_array();
  if (p.world)
    for (const Capsule& cap : p.world->shapes().capsules) {
      const Pose X = X_CB * fk.X_RB[static_cast<std::size_t>(cap.body)];
      const Vector3 a = X * cap.a, b = X * cap.b;
      const bool drawn = !cap.tool && !visuals[static_cast<std::size_t>(cap.body)].triangles.empty();
      j.begin_object().field("link", cap.link).field("tool", cap.tool).field("has_visual", drawn);
      j.key("a_m").values({a.x(), a.y(), a.z()});
      j.key("b_m").values({b.x(), b.y(), b.z()});
      j.field("radius_m", cap.radius).end_object();
    }
  j.end_array();
  j.end_object();
}

}  // namespace

std::vector<std::pair<std::string, std::string>> scene_files(const SearchResults& r) {
  const PreparedProblem& p = *r.problem;
  std::vector<std::pair<std::string, std::string>> files;
  io::JsonWriter j;
  j.begin_object().field("schema_version", 1);
  j.key("objects").begin_array();
  if (p.world) {
    const std::vector<CellObject>& objects = p.world->cell().objects;
    for (std::size_t i = 0; i < objects.size(); ++i) {
      const CellObject& o = objects[i];
      j.begin_object().field("name", o.spec.name).field("role", to_string(o.spec.role)).field("shape", to_string(o.spec.shape));
      j.field("follows_base", o.spec.follows_base);
      if (o.colour) j.key("colour").values({(*o.colour)[0], (*o.colour)[1], (*o.colour)[2]});
      if (!o.mesh.triangles.empty()) {
        const std::string name = mesh_file_name(o.spec.name, i);
        files.emplace_back(name, io::binary_stl(triangle_corners(o.mesh), "wearplace scene: " + o.spec.name));
        j.field("mesh", name).field("triangles", o.mesh.triangles.size());
      } else if (o.spec.shape == ShapeKind::kSphere) {
        j.key("centre_m").values({o.center.x(), o.center.y(), o.center.z()});
        j.field("radius_m", o.spec.radius);
      } else if (o.spec.shape == ShapeKind::kPlane) {
        j.key("point_m").values({o.center.x(), o.center.y(), o.center.z()});
        j.key("normal").values({o.normal.x(), o.normal.y(), o.normal.z()});
      }
      j.end_object();
    }
  }
  j.end_array();
  // the paths: every trajectory's TCP positions, at most about 500 points each (trajectories of one
  // path at several speeds draw the same line)
  j.key("paths").begin_array();
  for (const PreparedTrajectory& t : p.trajectories) {
    j.begin_object().field("trajectory", t.name);
    j.key("points_m").begin_array();
    const std::size_t step = std::max<std::size_t>(1, t.samples.size() / 500);
    for (std::size_t k = 0; k < t.samples.size(); k += step) j.values({t.samples[k].p.x(), t.samples[k].p.y(), t.samples[k].p.z()});
    if (!t.samples.empty() && (t.samples.size() - 1) % step != 0)
      j.values({t.samples.back().p.x(), t.samples.back().p.y(), t.samples.back().p.z()});
    j.end_array().end_object();
  }
  j.end_array();
  // the robot's look: each body's visual meshes once, in its own frame (the robots below give the poses)
  Diagnostics visual_notes;  // (a missing visual is drawn as capsules, and the scene says which)
  const std::vector<TriangleMesh> visuals = robot_visual_meshes(p.model, visual_notes);
  j.key("robot_visuals").begin_array();
  for (std::size_t b = 0; b < visuals.size(); ++b) {
    if (visuals[b].triangles.empty()) continue;
    const std::string name = fmt::format("scene/robot-{:02d}-{}.stl", b, slug(p.model.bodies[b].name));
    files.emplace_back(name, io::binary_stl(triangle_corners(visuals[b]), "wearplace robot visual: " + p.model.bodies[b].name));
    j.begin_object().field("body", b).field("link", p.model.bodies[b].name).field("mesh", name).field("triangles", visuals[b].triangles.size());
    j.end_object();
  }
  j.end_array();
  // the robot at the task's best location, in the start pose of the first trajectory; and at each
  // trajectory's best
  EvaluationScratch scratch(p);
  j.key("robots").begin_array();
  if (r.task.best) write_robot(j, r, "task best", r.task.best->candidate, 0, visuals, scratch);
  for (std::size_t t = 0; t < p.trajectories.size(); ++t)
    if (r.trajectories[t].best) write_robot(j, r, "best of " + p.trajectories[t].name, r.trajectories[t].best->candidate, t, visuals, scratch);
  j.end_array();
  j.end_object();
  files.emplace(files.begin(), "scene.json", j.str() + "\n");
  return files;
}

}  // namespace wearplace
