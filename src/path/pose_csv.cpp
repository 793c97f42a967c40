#include "path/pose_csv.hpp"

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
  if (table.rows.size() < 3)
    throw InputError(Problem{{file, 0, 0, {}}, fmt::format("{} poses: at least 3 are needed", table.rows.size()),
                             "a timed pose list has one row per sample"});

  const std::size_t n = table.rows.size();
  std::vector<PathSample> out(n);
  std::vector<Matrix3> R(n);
  for (std::size_t i = 0; i < n; ++i) {
    const std::vector<double>& row = table.rows[i];
    PathSample& s = out[i];
    s.t = row[col[0]];
    s.p = Vector3(row[col[1]], row[col[2]], row[col[3]]);
    if (i > 0 && !(s.t > out[i - 1].t))
      throw InputError(Problem{{file, table.lines[i], 0, "t"},
                               fmt::format("time {} does not increase (the row before has {})", s.t, out[i - 1].t),
                               "times must be strictly increasing"});
    if (quaternion) {
      Eigen::Quaterniond q(row[col[7]], row[col[4]], row[col[5]], row[col[6]]);
      if (std::abs(q.norm() - 1.0) > 1e-3)
        throw InputError(Problem{{file, table.lines[i], 0, "qx..qw"},
                                 fmt::format("quaternion norm {:.6g}, not 1", q.norm()), "normalise the quaternions"});
      R[i] = q.normalized().toRotationMatrix();
    } else {
      const double k = M_PI / 180.0;
      R[i] = rotation_from_rpy(row[col[4]] * k, row[col[5]] * k, row[col[6]] * k);
    }
    s.q = Eigen::Quaterniond(R[i]);
    if (i > 0 && s.q.coeffs().dot(out[i - 1].q.coeffs()) < 0) s.q.coeffs() *= -1.0;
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
