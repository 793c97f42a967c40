#include "search/results_writer.hpp"

#include <filesystem>

#include <fmt/format.h>

#include "io/json_writer.hpp"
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

void write_location(io::JsonWriter& j, const LocationSummary& l, bool task) {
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
    write_wear(j, l.record->wear, true);
    j.field("min_clearance_m", l.record->min_clearance).field("min_singularity", l.record->min_singularity);
  }
  j.end_object();
}

void write_statistics(io::JsonWriter& j, const Statistics& s, bool task) {
  j.field("candidates", s.candidates).field("screened_out", s.screened).field("valid", s.valid);
  j.key("best");
  if (s.best) write_location(j, *s.best, task);
  else j.null();
  j.key("worst");
  if (s.worst) write_location(j, *s.worst, task);
  else j.null();
  if (s.valid > 0) {
    j.field("ff_mean", s.ff_mean).field("imp_WB_pct", s.imp_WB_pct).field("imp_AB_pct", s.imp_AB_pct);
  } else {
    j.key("ff_mean").null().key("imp_WB_pct").null().key("imp_AB_pct").null();
  }
  j.key("quantile_locations").begin_array();
  for (const LocationSummary& q : s.quantiles) write_location(j, q, task);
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

std::string display_path(const std::string& path, const std::string& base_dir) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::path rel = fs::relative(fs::path(path), fs::path(base_dir.empty() ? "." : base_dir), ec);
  if (!ec && !rel.empty() && rel.string().rfind("..", 0) != 0) return rel.string();
  return fs::path(path).filename().string();
}

std::string results_json(const SearchResults& r) {
  const SearchProblem& p = *r.problem;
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
  j.field("urdf_hash", builtin ? io::text_hash(builtin_robot_urdf(study.robot_urdf)) : io::file_hash(study.robot_urdf));
  j.field("tip", p.model.tip_frame);
  j.key("joints").begin_array();
  for (const Joint& joint : p.model.joints) {
    j.begin_object();
    j.field("name", joint.name).field("tau_max", joint.tau_max).field("omega_max", joint.omega_max);
    j.field("q_min", joint.q_min).field("q_max", joint.q_max);
    j.end_object();
  }
  j.end_array();
  j.key("tool").begin_object();
  const Vector3 tcp = study.tool.X_Tool0Tcp.translation();
  j.key("tcp_xyz_m").values({tcp.x(), tcp.y(), tcp.z()});
  j.field("mass_kg", study.tool.mass);
  j.field("capsules", study.tool.capsules.size());
  j.end_object();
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
  j.end_object();

  j.key("simulation").begin_object();
  const SimulationSpec& sim = study.simulation;
  j.field("dt_s", sim.dt).field("dynamics_every", sim.dynamics_every);
  j.field("position_limits", sim.position_limits).field("speed_limits", sim.speed_limits);
  j.field("singularity_threshold", sim.singularity ? sim.singularity_threshold : 0.0);
  j.field("collisions", sim.collisions).field("torque_limits", sim.torque_limits);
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
    write_statistics(j, s, false);
    j.key("reference");
    if (s.reference && s.reference_record) {
      j.begin_object();
      j.key("position_m").values({s.reference->p.x(), s.reference->p.y(), s.reference->p.z()});
      j.field("mounting", s.reference->mounting).field("yaw_rad", s.reference->yaw);
      j.field("status", to_string(s.reference_record->status));
      if (s.reference_record->status == Rejection::kValid) {
        j.field("branch", s.reference_record->branch);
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
  write_statistics(j, r.task, true);
  j.end_object();
  j.end_object();
  return j.str();
}

std::string candidates_csv(const SearchResults& r) {
  const SearchProblem& p = *r.problem;
  const int n = p.model.dof();
  std::string out = "trajectory,candidate,x,y,z,mounting,yaw_rad,branch,status,first_failing_time_s,ff,A,sigma";
  for (int j = 1; j <= n; ++j) out += fmt::format(",w{}", j);
  out += ",energy_J,peak_tau_ratio,peak_omega_ratio,min_clearance_m,min_singularity,valid_branches\n";
  const long N = static_cast<long>(p.candidate_count());
  for (std::size_t t = 0; t < p.trajectories.size(); ++t)
    for (long c = 0; c < N; ++c) {
      const Record& rec = r.record(c, t);
      if (rec.screened) continue;
      const Candidate cand = r.candidate(c);
      out += fmt::format("{},{},{},{},{},{},{},{},{},", p.trajectories[t].name, c, cand.p.x(), cand.p.y(), cand.p.z(),
                         p.study.search.mountings[static_cast<std::size_t>(cand.mounting)].name,
                         p.study.search.yaw[static_cast<std::size_t>(cand.yaw)], rec.branch, to_string(rec.status));
      if (rec.status == Rejection::kValid) {
        out += fmt::format(",{},{},{}", rec.wear.ff, rec.wear.A, rec.wear.sigma);
        for (int j = 0; j < n; ++j) out += fmt::format(",{}", rec.wear.w[j]);
        out += fmt::format(",{},{},{},{},{},{}\n", rec.wear.energy, rec.wear.peak_tau_ratio.maxCoeff(), rec.wear.peak_omega_ratio.maxCoeff(),
                           std::isfinite(rec.min_clearance) ? fmt::format("{}", rec.min_clearance) : std::string(),
                           rec.min_singularity, rec.valid_branches);
      } else {
        out += fmt::format("{},,,", rec.failed_time);
        for (int j = 0; j < n; ++j) out += ",";
        out += fmt::format(",,,,{},{}\n", rec.min_singularity, rec.valid_branches);
      }
    }
  return out;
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

std::string run_json(const SearchResults& r, const RunInfo& info) {
  io::JsonWriter j;
  j.begin_object();
  j.field("version", info.version).field("git_revision", info.git_revision);
  j.field("command_line", info.command_line).field("host", info.host).field("started_utc", info.started_utc);
  j.field("threads", r.threads);
  j.key("seconds").begin_object();
  j.field("setup", r.times.setup).field("search", r.times.search).field("statistics", r.times.statistics);
  j.field("total", info.total_seconds);
  j.end_object();
  j.key("cpu_seconds_by_stage").begin_object();
  j.field("reach_screen", r.times.cpu.screen).field("kinematics", r.times.cpu.kinematics);
  j.field("clearance", r.times.cpu.clearance).field("dynamics", r.times.cpu.dynamics);
  j.end_object();
  j.end_object();
  return j.str();
}

}  // namespace wearplace
