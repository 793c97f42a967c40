#include "path/pose_csv.hpp"

#include <algorithm>
#include <cmath>
#include <ostream>

#include <fmt/format.h>

#include "core/text.hpp"
#include "io/csv.hpp"

namespace wearplace {

namespace {

// derivative and second derivative at t1 of the quadratic through (t0, y0), (t1, y1), (t2, y2),
// evaluated at `at` (0, 1 or 2)
template <typename V>
void quadratic_derivatives(double t0, double t1, double t2, const V& y0, const V& y1, const V& y2, int at, V& d1, V& d2) {
  const double h0 = t1 - t0, h1 = t2 - t1;
  // divided differences: y = y0 + f01 (t - t0) + f012 (t - t0)(t - t1)
  const V f01 = (y1 - y0) / h0;
  const V f12 = (y2 - y1) / h1;
  const V f012 = (f12 - f01) / (h0 + h1);
  const double t = at == 0 ? t0 : (at == 1 ? t1 : t2);
  d1 = f01 + f012 * ((t - t0) + (t - t1));
  d2 = 2.0 * f012;
}

Vector3 rotation_vector(const Matrix3& R) {
  const Eigen::AngleAxisd aa(R);
  return aa.axis() * aa.angle();
}

}  // namespace

std::vector<PathSample> import_pose_csv(const std::string& file) {
  const io::CsvTable table = io::read_numeric_csv(file);
  const bool quaternion = table.column("qw") >= 0;
  const std::vector<std::string> needed =
      quaternion ? std::vector<std::string>{"t", "x", "y", "z", "qx", "qy", "qz", "qw"}
                 : std::vector<std::string>{"t", "x", "y", "z", "roll_deg", "pitch_deg", "yaw_deg"};
  std::vector<std::size_t> col;
  for (const std::string& name : needed) col.push_back(table.require_column(name));
  TimedPoses poses;
  poses.file = file;
  for (std::size_t i = 0; i < table.rows.size(); ++i) {
    const std::vector<double>& row = table.rows[i];
    Matrix3 R;
    if (quaternion) {
      Eigen::Quaterniond q(row[col[7]], row[col[4]], row[col[5]], row[col[6]]);
      if (std::abs(q.norm() - 1.0) > 1e-3)
        throw InputError(Problem{{file, table.lines[i], 0, "qx..qw"},
                                 fmt::format("quaternion norm {:.6g}, not 1", q.norm()), "normalise the quaternions"});
      R = q.normalized().toRotationMatrix();
    } else {
      const double k = M_PI / 180.0;
      R = rotation_from_rpy(row[col[4]] * k, row[col[5]] * k, row[col[6]] * k);
    }
    poses.add(row[col[0]], Vector3(row[col[1]], row[col[2]], row[col[3]]), R, table.lines[i]);
  }
  return timed_samples(poses);
}

std::string rtde_column_name(const std::map<std::string, std::string>& columns, const std::string& field, int j) {
  const auto it = columns.find(field);
  if (it == columns.end()) return j < 0 ? field : fmt::format("{}_{}", field, j);
  std::string name = it->second;
  if (j >= 0) {
    for (const auto& [token, value] : {std::pair<const char*, int>{"{j}", j}, {"{J}", j + 1}})
      for (std::size_t at = name.find(token); at != std::string::npos; at = name.find(token)) name.replace(at, 3, std::to_string(value));
  }
  return name;
}

std::vector<PathSample> import_rtde_tcp_poses(const std::string& file, const std::map<std::string, std::string>& columns) {
  const io::CsvTable table = io::read_numeric_csv(file, io::CsvDelimiter::kCommaOrWhitespace);
  std::vector<std::size_t> col{table.require_column(rtde_column_name(columns, "timestamp", -1))};
  for (int j = 0; j < 6; ++j) col.push_back(table.require_column(rtde_column_name(columns, "actual_TCP_pose", j)));
  TimedPoses poses;
  poses.file = file;
  poses.time_key = rtde_column_name(columns, "timestamp", -1);
  for (std::size_t i = 0; i < table.rows.size(); ++i) {
    const std::vector<double>& row = table.rows[i];
    const Matrix3 R = rotation_from_vector(Vector3(row[col[4]], row[col[5]], row[col[6]]));
    poses.add(row[col[0]], Vector3(row[col[1]], row[col[2]], row[col[3]]), R, table.lines[i]);
  }
  return timed_samples(poses);
}

void TimedPoses::add(double time, const Vector3& position, const Matrix3& rotation, int line) {
  if (!t.empty() && !(time > t.back()))
    throw InputError(Problem{{file, line, 0, time_key}, fmt::format("time {} does not increase (the row before has {})", time, t.back()),
                             "times must be strictly increasing"});
  t.push_back(time);
  p.push_back(position);
  R.push_back(rotation);
}

std::vector<PathSample> timed_samples(const TimedPoses& poses) {
  const std::size_t n = poses.t.size();
  if (n < 3)
    throw InputError(Problem{{poses.file, 0, 0, {}}, fmt::format("{} poses: at least 3 are needed", n), "a timed pose list has one row per sample"});
  if (static_cast<double>(n) > kMaxPathSamples)
    throw InputError(Problem{{poses.file, 0, 0, {}}, fmt::format("{} poses, over the {:g} samples a path may have", n, kMaxPathSamples),
                             "record or export the path at a coarser step"});
  std::vector<PathSample> out(n);
  const std::vector<Matrix3>& R = poses.R;
  for (std::size_t i = 0; i < n; ++i) {
    out[i].t = poses.t[i];
    out[i].p = poses.p[i];
    out[i].q = Eigen::Quaterniond(R[i]);
    if (i > 0 && out[i].q.coeffs().dot(out[i - 1].q.coeffs()) < 0) out[i].q.coeffs() *= -1.0;
  }

  // centred differences (one-sided at the ends) on positions and on rotation vectors about sample i
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t c = std::clamp<std::size_t>(i, 1, n - 2);  // centre of the three samples used
    const int at = i < c ? 0 : (i > c ? 2 : 1);
    quadratic_derivatives(out[c - 1].t, out[c].t, out[c + 1].t, out[c - 1].p, out[c].p, out[c + 1].p, at, out[i].v,
                          out[i].a);
    // rotation vectors of the three samples relative to sample i (world frame), zero at i
    const Vector3 r0 = rotation_vector(R[c - 1] * R[i].transpose());
    const Vector3 r1 = rotation_vector(R[c] * R[i].transpose());
    const Vector3 r2 = rotation_vector(R[c + 1] * R[i].transpose());
    quadratic_derivatives(out[c - 1].t, out[c].t, out[c + 1].t, r0, r1, r2, at, out[i].w, out[i].alpha);
  }
  // path parameter: arc length of the polyline; speed and its rate from the velocity
  for (std::size_t i = 0; i < n; ++i) {
    out[i].s = i == 0 ? 0.0 : out[i - 1].s + (out[i].p - out[i - 1].p).norm();
    out[i].sd = out[i].v.norm();
    out[i].sdd = out[i].sd > 1e-12 ? out[i].v.dot(out[i].a) / out[i].sd : out[i].a.norm();
  }
  return out;
}

void write_samples_csv(const std::vector<PathSample>& samples, std::ostream& out) {
  std::string text = "t,x,y,z,qx,qy,qz,qw,vx,vy,vz,wx,wy,wz,ax,ay,az,alx,aly,alz,s,sd,sdd\n";
  for (const PathSample& s : samples) {
    const auto& q = s.q;
    text += fmt::format("{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},", s.t, s.p.x(), s.p.y(),
                        s.p.z(), q.x(), q.y(), q.z(), q.w());
    for (const Vector3* v : {&s.v, &s.w, &s.a, &s.alpha})
      text += fmt::format("{:.17g},{:.17g},{:.17g},", v->x(), v->y(), v->z());
    text += fmt::format("{:.17g},{:.17g},{:.17g}\n", s.s, s.sd, s.sdd);
  }
  out << text;
}

}  // namespace wearplace
