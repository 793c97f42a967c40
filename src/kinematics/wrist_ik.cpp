#include "kinematics/wrist_ik.hpp"

#include <cmath>

namespace wearplace {

namespace {

Matrix3 rotation(const Vector3& axis, double angle) { return Eigen::AngleAxisd(angle, axis).toRotationMatrix(); }

// the closest points of two lines (point, unit direction): their distance, and the midpoint
double line_distance(const Vector3& p, const Vector3& u, const Vector3& q, const Vector3& v, Vector3& mid) {
  const Vector3 w = p - q;
  const double b = u.dot(v), d = u.dot(w), e = v.dot(w), den = 1.0 - b * b;
  if (den < 1e-12) {
    mid = p;
    return (w - v * e).norm();
  }
  const double s = (b * e - d) / den, t = (e - b * d) / den;
  const Vector3 x = p + s * u, y = q + t * v;
  mid = 0.5 * (x + y);
  return (x - y).norm();
}

}  // namespace

std::optional<WristGeometry> detect_wrist_geometry(const RobotModel& model) {
  const std::optional<ZeroAxes> zero = six_revolute_axes_at_zero(model);
  if (!zero) return std::nullopt;
  WristGeometry g;
  std::array<Vector3, 6> o;
  for (std::size_t i = 0; i < 6; ++i) {
    g.a[i] = zero->axis[i].normalized();
    o[i] = zero->point[i];
  }
  const auto& a = g.a;
  double dev = std::abs(a[0].dot(a[1]));                   // 1 perpendicular to 2
  dev = std::max(dev, a[1].cross(a[2]).norm());            // 2 parallel to 3
  dev = std::max(dev, std::abs(a[3].dot(a[4])));           // 4 perpendicular to 5
  dev = std::max(dev, std::abs(a[4].dot(a[5])));           // 5 perpendicular to 6
  dev = std::max(dev, a[3].cross(a[5]).norm());            // 4 parallel to 6 at q = 0
  Vector3 c;
  dev = std::max(dev, line_distance(o[3], a[3], o[4], a[4], c));  // 4 and 5 meet
  const Vector3 along = c - o[5];
  dev = std::max(dev, (along - a[5] * a[5].dot(along)).norm());   // ... and 6 passes there
  g.deviation = dev;
  if (!(dev <= kWristTolerance)) return std::nullopt;
  g.o1 = o[0];
  g.o2 = o[1];
  g.o3 = o[2];
  g.c0 = c;
  g.R_Tip0 = zero->X_RTip.linear();
  g.d_Tip = g.R_Tip0.transpose() * (c - zero->X_RTip.translation());
  g.b = a[1].dot(c - g.o1);
  g.s3 = a[2].dot(a[1]) > 0 ? 1.0 : -1.0;
  g.s6 = a[5].dot(a[3]) > 0 ? 1.0 : -1.0;
  // the arm's plane must not be degenerate: the links from axis 2 to axis 3 and on to the wrist centre
  const Vector3 n = a[1];
  auto proj = [&](const Vector3& v) { return Vector3(v - n * n.dot(v)); };
  if (proj(g.o3 - g.o2).norm() < 1e-6 || proj(c - g.o3).norm() < 1e-6) return std::nullopt;
  return g;
}

void solve_wrist_ik(const WristGeometry& g, const Pose& X_RTip, std::vector<IkSolution>& out, double q4_seed) {
  out.clear();
  const auto& a = g.a;
  const Matrix3& R = X_RTip.linear();
  const Vector3 c = X_RTip.translation() + R * g.d_Tip;  // the wrist centre
  // joint 1: axis 2 turned by q1 about axis 1 keeps the wrist centre at its lateral offset b:
  // A cos q1 + B sin q1 = b
  const Vector3 u1 = c - g.o1;
  const double A = a[1].dot(u1), B = a[0].cross(a[1]).dot(u1), r = std::hypot(A, B);
  if (!(r > 1e-12) || std::abs(g.b) > r * (1.0 + 1e-12)) return;
  const double phi = std::atan2(B, A), spread = std::acos(std::max(-1.0, std::min(1.0, g.b / r)));
  // the plane of axes 2 and 3 (at q1 = 0): angles about axis 2
  const Vector3& n = a[1];
  auto proj = [&](const Vector3& v) { return Vector3(v - n * n.dot(v)); };
  const Vector3 e1 = proj(g.o3 - g.o2).normalized(), e2 = n.cross(e1);
  auto angle = [&](const Vector3& v) { return std::atan2(v.dot(e2), v.dot(e1)); };
  const Vector3 v23 = proj(g.o3 - g.o2), v3c = proj(g.c0 - g.o3);
  const double L2 = v23.norm(), L3 = v3c.norm(), t23 = angle(v23), t3c = angle(v3c);
  const Vector3 u = a[3], v = a[4], w = u.cross(v);
  for (int shoulder = 0; shoulder < 2; ++shoulder) {
    const double q1 = phi + (shoulder == 0 ? spread : -spread);
    const Vector3 c1 = g.o1 + rotation(a[0], -q1) * u1;  // the wrist centre with joint 1 at 0
    const Vector3 wv = proj(c1 - g.o2);
    const double D = (wv.squaredNorm() - L2 * L2 - L3 * L3) / (2.0 * L2 * L3);
    if (std::abs(D) > 1.0 + 1e-12) continue;
    const double tw = angle(wv);
    for (int elbow = 0; elbow < 2; ++elbow) {
      const double alpha = (elbow == 0 ? 1.0 : -1.0) * std::acos(std::max(-1.0, std::min(1.0, D)));
      const double q3 = g.s3 * (alpha - t3c + t23);
      const double q2 = tw - t23 - std::atan2(L3 * std::sin(alpha), L2 + L3 * std::cos(alpha));
      // the wrist: Rot(a4, q4) Rot(a5, q5) Rot(a6, q6) = G, an Euler u-v-u rotation
      const Matrix3 R3 = rotation(a[0], q1) * rotation(a[1], q2) * rotation(a[2], q3);
      const Matrix3 G = R3.transpose() * R * g.R_Tip0.transpose();
      const Vector3 Gu = G * u, Gtu = G.transpose() * u;
      const double cb = std::max(-1.0, std::min(1.0, u.dot(Gu)));
      const double sb_abs = std::sqrt(std::max(0.0, 1.0 - cb * cb));
      for (int wrist = 0; wrist < 2; ++wrist) {
        const double sb = wrist == 0 ? sb_abs : -sb_abs;
        double q4, q5 = std::atan2(sb, cb), q6;
        if (sb_abs < 1e-12) {
          // singular: only q4 + s6 q6 is fixed (a turn about u); joint 4 keeps its seed
          const Vector3 Gv = G * v;
          const double total = std::atan2(w.dot(Gv), v.dot(Gv));
          q4 = q4_seed;
          q6 = g.s6 * (total - q4);
          if (wrist == 1) continue;  // (one solution)
        } else {
          q4 = std::atan2(v.dot(Gu) / sb, -w.dot(Gu) / sb);
          q6 = g.s6 * std::atan2(v.dot(Gtu) / sb, w.dot(Gtu) / sb);
        }
        JointVector q(6);
        q << q1, q2, q3, q4, q5, q6;
        for (int j = 0; j < 6; ++j) q[j] = std::remainder(q[j], 2.0 * M_PI);
        std::string name = {shoulder == 0 ? 'F' : 'B', elbow == 0 ? 'U' : 'D', wrist == 0 ? 'P' : 'N'};
        out.push_back(make_ik_solution(std::move(name), q));
      }
    }
  }
}

}  // namespace wearplace
