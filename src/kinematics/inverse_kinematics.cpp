#include "kinematics/inverse_kinematics.hpp"

#include <cmath>
#include <random>

#include <Eigen/LU>

namespace wearplace {

namespace {

constexpr double kPi = M_PI;

// An angle with its cosine and sine. The closed form gets the cosine and sine of every root from the
// coefficients of its equation (no trigonometric call) and needs the angle itself only for the answer.
struct Angle {
  double q = 0.0, c = 1.0, s = 0.0;
  static Angle of(double angle) { return {angle, std::cos(angle), std::sin(angle)}; }
  Angle operator-() const { return {-q, c, -s}; }
  Angle operator+(const Angle& o) const { return {q + o.q, c * o.c - s * o.s, s * o.c + c * o.s}; }
  Angle operator-(const Angle& o) const { return *this + (-o); }
};

Matrix3 rot(const Vector3& w, const Angle& a) { return rotation_about(w, a.c, a.s); }

// v without its component along the unit vector n (in the plane of the parallel axes 2, 3, 4)
Vector3 in_plane(const Vector3& n, const Vector3& v) { return v - n * n.dot(v); }

// the cosines and sines of q
void set_cos_sin(const JointVector& q, JointVector& cos_q, JointVector& sin_q) {
  cos_q.resize(q.size());
  sin_q.resize(q.size());
  for (Eigen::Index i = 0; i < q.size(); ++i) {
    cos_q[i] = std::cos(q[i]);
    sin_q[i] = std::sin(q[i]);
  }
}

// rotation of point p about the line through o along the unit axis w (Rodrigues on the vector)
Vector3 rotate_point(const Vector3& p, const Vector3& o, const Vector3& w, const Angle& a) {
  const Vector3 v = p - o;
  return o + a.c * v + a.s * w.cross(v) + ((1.0 - a.c) * w.dot(v)) * w;
}

// the angle about unit w that turns vector a towards b (components along w ignored);
// nullopt when either is (nearly) parallel to w
std::optional<Angle> angle_between_about(const Vector3& a, const Vector3& b, const Vector3& w, double eps = 1e-9) {
  const Vector3 ap = a - w * w.dot(a), bp = b - w * w.dot(b);
  if (ap.norm() < eps || bp.norm() < eps) return std::nullopt;
  const double y = w.dot(ap.cross(bp)), x = ap.dot(bp), r = std::sqrt(x * x + y * y);
  return Angle{std::atan2(y, x), x / r, y / r};
}

// the solutions theta of A cos(theta) + B sin(theta) = C: phi +- psi, with phi = atan2(B, A) and
// cos psi = C / R; their cosines and sines by the sum formulas, from cos phi = A / R, sin phi = B / R
struct TrigRoots {
  bool ok = false;
  Angle plus, minus;     // phi + psi, phi - psi (not wrapped)
  bool clamped = false;  // |C / R| was a little above 1: the roots meet, with a small pose error
};
TrigRoots solve_trig(double A, double B, double C, double slack = 1e-10) {
  const double R = std::sqrt(A * A + B * B);  // hypot's care for overflow costs several times more
  if (R < 1e-12) return {};
  double ratio = C / R;
  if (std::abs(ratio) > 1.0 + slack) return {};
  const bool clamped = std::abs(ratio) > 1.0;
  ratio = std::clamp(ratio, -1.0, 1.0);
  const Angle phi{std::atan2(B, A), A / R, B / R};
  const Angle psi{std::acos(ratio), ratio, std::sqrt((1.0 - ratio) * (1.0 + ratio))};
  return {true, phi + psi, phi - psi, clamped};
}

// closest points of two lines (p + s u, q + t v); returns their midpoint and distance
std::pair<Vector3, double> closest_midpoint(const Vector3& p, const Vector3& u, const Vector3& q, const Vector3& v) {
  const Vector3 r = p - q;
  const double a = u.dot(u), b = u.dot(v), c = v.dot(v), d = u.dot(r), e = v.dot(r);
  const double den = a * c - b * b;
  if (std::abs(den) < 1e-14) return {p, (r - u * (d / a)).norm()};
  const double s = (b * e - c * d) / den, t = (a * e - b * d) / den;
  const Vector3 P = p + s * u, Q = q + t * v;
  return {0.5 * (P + Q), (P - Q).norm()};
}

Eigen::Matrix<double, 6, 1> newton_step_error(const RobotModel& model, KinematicsData& data, const Pose& X_target,
                                              VectorX& q, Jacobian& J) {
  calc_forward_kinematics(model, q, data);
  const Eigen::Matrix<double, 6, 1> e = pose_error(X_target, data.X_RTip);
  calc_tip_jacobian(model, data, Vector3::Zero(), J);
  return e;
}

bool converged(const Eigen::Matrix<double, 6, 1>& e, const NumericIkOptions& o) {
  return e.head<3>().norm() <= o.position_tolerance && e.tail<3>().norm() <= o.rotation_tolerance;
}

}  // namespace

Eigen::Matrix<double, 6, 1> pose_error(const Pose& X_target, const Pose& X) {
  Eigen::Matrix<double, 6, 1> e;
  e.head<3>() = X_target.translation() - X.translation();
  const Eigen::AngleAxisd aa(Matrix3(X_target.linear() * X.linear().transpose()));
  e.tail<3>() = aa.axis() * aa.angle();
  return e;
}

IkSolution make_ik_solution(std::string branch, const JointVector& q) {
  IkSolution s{std::move(branch), q, {}, {}};
  set_cos_sin(q, s.cos_q, s.sin_q);
  return s;
}

std::optional<ZeroAxes> six_revolute_axes_at_zero(const RobotModel& model) {
  if (model.dof() != 6) return std::nullopt;
  for (const Joint& j : model.joints)
    if (!j.is_revolute()) return std::nullopt;
  KinematicsData data(model);
  calc_forward_kinematics(model, VectorX::Zero(6), data);
  ZeroAxes z;
  z.X_RTip = data.X_RTip;
  for (int i = 0; i < model.dof(); ++i) {
    const Pose& X = data.X_RB[static_cast<std::size_t>(i) + 1];  // joint i's frame at q = 0
    z.axis.push_back(X.linear() * model.joints[static_cast<std::size_t>(i)].axis_J);
    z.point.push_back(X.translation());
  }
  return z;
}

std::optional<UrGeometry> detect_ur_geometry(const RobotModel& model) {
  const std::optional<ZeroAxes> zero = six_revolute_axes_at_zero(model);
  if (!zero) return std::nullopt;
  UrGeometry g;
  for (std::size_t i = 0; i < 6; ++i) {
    g.w[i] = zero->axis[i];
    g.o[i] = zero->point[i];
  }
  // axes 2, 3, 4 parallel (the same sense or opposite); axis 1 and axis 5 perpendicular to them
  auto parallel_error = [](const Vector3& a, const Vector3& b) { return a.cross(b).norm(); };
  auto perpendicular_error = [](const Vector3& a, const Vector3& b) { return std::abs(a.dot(b)); };
  Vector3 n0 = g.w[1];
  const Vector3 w3 = g.w[2].dot(n0) < 0 ? Vector3(-g.w[2]) : g.w[2];
  const Vector3 w4 = g.w[3].dot(n0) < 0 ? Vector3(-g.w[3]) : g.w[3];
  n0 = (n0 + w3 + w4).normalized();
  double deviation = std::max({parallel_error(g.w[1], n0), parallel_error(g.w[2], n0), parallel_error(g.w[3], n0),
                               perpendicular_error(g.w[0], n0), perpendicular_error(g.w[4], n0),
                               perpendicular_error(g.w[5], g.w[4])});
  if (deviation > kUrAngleTolerance) return std::nullopt;
  // axis 1 meets axis 2; axes 5 and 6 meet at the wrist point W
  const auto [p12, d12] = closest_midpoint(g.o[0], g.w[0], g.o[1], g.w[1]);
  const auto [W, d56] = closest_midpoint(g.o[4], g.w[4], g.o[5], g.w[5]);
  (void)p12;
  if (d56 > kUrDistanceTolerance || d12 > kUrDistanceTolerance) return std::nullopt;
  deviation = std::max({deviation, d56, d12});
  g.n0 = n0;
  g.X_RTip0 = zero->X_RTip;
  g.p_TipW = zero->X_RTip.inverse() * W;
  g.w6_Tip = zero->X_RTip.linear().transpose() * g.w[5];
  g.c = n0.dot(W - g.o[0]);
  g.deviation = deviation;
  g.exact = deviation < 1e-9;
  UrGeometry::Constants& k = g.k;
  k.m5 = n0.dot(g.w[4]) * g.w[4].dot(g.w[5]);
  k.A5 = n0.dot(g.w[5]) - k.m5;
  k.B5 = n0.dot(g.w[4].cross(g.w[5]));
  const Vector3 l = in_plane(n0, g.o[2] - g.o[1]), u = in_plane(n0, g.o[3] - g.o[2]);  // upper arm, forearm
  k.A3 = l.dot(u);
  k.B3 = l.dot(n0.cross(u));
  k.C3 = 0.5 * (l.squaredNorm() + u.squaredNorm());
  k.e = n0.unitOrthogonal();
  k.f = n0.cross(k.e);
  k.s2 = g.w[1].dot(n0) >= 0 ? 1.0 : -1.0;
  k.s3 = g.w[2].dot(n0) >= 0 ? 1.0 : -1.0;
  k.s4 = g.w[3].dot(n0) >= 0 ? 1.0 : -1.0;
  return g;
}

int ur_branch_index(char shoulder_letter, char elbow_letter, char wrist_letter) {
  const int shoulder = shoulder_letter == 'L' ? 0 : shoulder_letter == 'R' ? 1 : -1;
  const int elbow = elbow_letter == 'U' ? 0 : elbow_letter == 'D' ? 1 : -1;
  const int wrist = wrist_letter == 'F' ? 0 : wrist_letter == 'N' ? 1 : -1;
  if (shoulder < 0 || elbow < 0 || wrist < 0) return -1;
  return 4 * shoulder + 2 * elbow + wrist;
}

int ur_branch_index(const std::string& name) { return name.size() == 3 ? ur_branch_index(name[0], name[1], name[2]) : -1; }

std::vector<IkSolution> solve_ur_ik(const RobotModel& model, const UrGeometry& ur, const Pose& X_RTip, double q6_seed,
                                    double q1_seed, unsigned branches) {
  std::vector<IkSolution> out;
  out.reserve(8);
  solve_ur_ik(model, ur, X_RTip, out, q6_seed, q1_seed, branches);
  return out;
}

void solve_ur_ik(const RobotModel& model, const UrGeometry& ur, const Pose& X_RTip, std::vector<IkSolution>& out,
                 double q6_seed, double q1_seed, unsigned branches) {
  out.clear();
  auto wanted = [&](char shoulder, char elbow, char wrist) { return (branches >> ur_branch_index(shoulder, elbow, wrist)) & 1u; };
  std::optional<KinematicsData> data;  // made only when a solution needs checking
  // a calibrated model is solved on its nominal structure: allow the roots a little slack, then polish
  const double slack = ur.exact ? 1e-10 : 1e-3;
  const auto& w = ur.w;
  const auto& o = ur.o;
  const Vector3 n0 = ur.n0;
  const Matrix3 R_target = X_RTip.linear();
  const Vector3 W = X_RTip * ur.p_TipW;
  const Vector3 z6 = R_target * ur.w6_Tip;
  const Pose G = X_RTip * ur.X_RTip0.inverse();  // target times M^-1 (product of exponentials)
  const UrGeometry::Constants& k = ur.k;
  const Matrix3 R0_Rt = ur.X_RTip0.linear() * R_target.transpose();  // R_tip0 R_target^T
  const Matrix3 Rt_R0 = R0_Rt.transpose();

  // q1: n(q1) . (W - o1) = c, n(q1) = Rot(w1, q1) n0, written A cos + B sin = C
  const Vector3 r = W - o[0];
  const double k1 = w[0].dot(n0) * w[0].dot(r);
  TrigRoots s1 = solve_trig(n0.dot(r) - k1, w[0].cross(n0).dot(r), ur.c - k1, slack);
  if (!s1.ok && std::hypot(n0.dot(r) - k1, w[0].cross(n0).dot(r)) < 1e-9 && std::abs(ur.c - k1) < 1e-9) {
    s1.ok = true;  // shoulder singularity: every q1 reaches; keep the seed
    s1.plus = s1.minus = Angle::of(q1_seed);
  }
  if (!s1.ok) return;
  // names compare the two roots of each step (distinct names, swapping only where the roots meet):
  // shoulder L: the wrist point further in front of the arm's plane; wrist N: the larger sin q5;
  // elbow U: the elbow higher above the shoulder-wrist line along axis 1 (the base's up)
  const Angle q1_roots[2] = {s1.plus, s1.minus};
  const Matrix3 R1_roots[2] = {rot(w[0], q1_roots[0]), rot(w[0], q1_roots[1])};
  const double side[2] = {w[0].cross(R1_roots[0] * n0).dot(r), w[0].cross(R1_roots[1] * n0).dot(r)};
  // axes 2, 3, 4 may point along n0 or against it
  const double s2 = k.s2, s3 = k.s3, s4 = k.s4;
  auto signed_angle = [](double sign, const Angle& a) { return sign > 0 ? a : -a; };
  for (int shoulder = 0; shoulder < 2; ++shoulder) {
    const Angle& q1 = q1_roots[shoulder];
    const char shoulder_name = (shoulder == 0) == (side[0] >= side[1]) ? 'L' : 'R';
    const Matrix3& R1 = R1_roots[shoulder];
    const Vector3 n1 = R1 * n0;
    // q5: n1 . z6 = n0 . Rot(w5, q5) w6
    const TrigRoots s5 = solve_trig(k.A5, k.B5, n1.dot(z6) - k.m5, slack);
    if (!s5.ok) continue;
    const bool plus_has_larger_sine = s5.plus.s >= s5.minus.s;
    for (int wrist = 0; wrist < 2; ++wrist) {
      const Angle& q5 = wrist == 0 ? s5.plus : s5.minus;
      const char wrist_name = (wrist == 0) == plus_has_larger_sine ? 'N' : 'F';
      if (!wanted(shoulder_name, 'U', wrist_name) && !wanted(shoulder_name, 'D', wrist_name)) continue;
      const Matrix3 R5 = rot(w[4], q5);
      // q6: Rot(w6, -q6) (R5^T n0) = R_tip0 R_target^T n1
      const Vector3 a = R5.transpose() * n0;
      const Vector3 b = R0_Rt * n1;
      const std::optional<Angle> minus_q6 = angle_between_about(a, b, w[5], 1e-7);
      const Angle q6 = minus_q6 ? -*minus_q6 : Angle::of(q6_seed);  // wrist singularity: keep the seed
      const Matrix3 R6 = rot(w[5], q6);
      // q2 + q3 + q4: the rotation left about n0, R234 = R1^T R_target R_tip0^T R6^T R5^T, applied to e
      const Vector3 R234_e = R1.transpose() * (Rt_R0 * (R6.transpose() * (R5.transpose() * k.e)));
      const double y234 = k.f.dot(R234_e), x234 = k.e.dot(R234_e), r234 = std::sqrt(x234 * x234 + y234 * y234);
      const Angle q234{std::atan2(y234, x234), x234 / r234, y234 / r234};  // about n0
      // the planar arm: e2 e3 o4 = T with T = e1^-1 G e6^-1 e5^-1 o4
      const Vector3 p5 = rotate_point(o[3], o[4], w[4], -q5);
      const Vector3 p6 = rotate_point(p5, o[5], w[5], -q6);
      const Vector3 T = rotate_point(G * p6, o[0], w[0], -q1);
      const Vector3 line = in_plane(n0, T - o[1]);
      const TrigRoots s3_roots = solve_trig(k.A3, k.B3, 0.5 * line.squaredNorm() - k.C3, slack);
      if (!s3_roots.ok) continue;
      // both elbow roots: theta3 and theta2 about n0, and the elbow's height above the shoulder-wrist
      // line in the arm's plane (T is in the frame before q1, where heights along axis 1 are the same)
      Angle theta3_roots[2], theta2_roots[2];
      double height[2];
      bool has_theta2[2];
      for (int e3 = 0; e3 < 2; ++e3) {
        theta3_roots[e3] = e3 == 0 ? s3_roots.plus : s3_roots.minus;
        const Vector3 P = rotate_point(o[3], o[2], n0, theta3_roots[e3]);
        const std::optional<Angle> t2 = angle_between_about(P - o[1], T - o[1], n0);
        has_theta2[e3] = t2.has_value();
        theta2_roots[e3] = t2.value_or(Angle{});
        const Vector3 to_elbow = in_plane(n0, rotate_point(o[2], o[1], n0, theta2_roots[e3]) - o[1]);
        height[e3] = t2 ? (to_elbow - line * (line.dot(to_elbow) / line.squaredNorm())).dot(w[0]) : 0.0;
      }
      for (int elbow = 0; elbow < 2; ++elbow) {
        const char elbow_name = (elbow == 0) == (height[0] >= height[1]) ? 'U' : 'D';
        if (!has_theta2[elbow] || !wanted(shoulder_name, elbow_name, wrist_name)) continue;
        const Angle& theta3 = theta3_roots[elbow];
        const Angle& theta2 = theta2_roots[elbow];
        const Angle joints[6] = {q1, signed_angle(s2, theta2), signed_angle(s3, theta3), signed_angle(s4, q234 - theta2 - theta3),
                                 q5, q6};
        JointVector q(6), cos_q(6), sin_q(6);
        for (int i = 0; i < 6; ++i) {
          q[i] = wrap_to_pi(joints[i].q);
          cos_q[i] = joints[i].c;
          sin_q[i] = joints[i].s;
        }

        // calibrated models: damped Newton (Levenberg-Marquardt) steps on the true model from the
        // closed form of the nominal structure; keep only what meets the tolerances
        if (!ur.exact) {
          NumericIkOptions polish;
          polish.max_iterations = 30;
          const std::optional<VectorX> polished = solve_numeric_ik(model, X_RTip, q, polish);
          if (!polished) continue;
          q = *polished;
          set_cos_sin(q, cos_q, sin_q);
        } else if (s1.clamped || s5.clamped || s3_roots.clamped || !minus_q6) {
          // the exact closed form is exact but where a root was clamped at the edge of reach or the
          // wrist is singular: check those by forward kinematics (position, |R - R_target|_F / sqrt(2))
          if (!data) data.emplace(model);
          calc_forward_kinematics(model, q, cos_q, sin_q, *data);
          const double dp = (data->X_RTip.translation() - X_RTip.translation()).norm();
          const double dR = (data->X_RTip.linear() - R_target).norm() / std::sqrt(2.0);
          if (!(dp <= 1e-10 && dR <= 1e-9)) continue;
        }

        out.emplace_back();
        out.back().branch = std::string{shoulder_name, elbow_name, wrist_name};
        out.back().q = q;
        out.back().cos_q = cos_q;
        out.back().sin_q = sin_q;
      }
    }
  }
}

std::optional<VectorX> solve_numeric_ik(const RobotModel& model, const Pose& X_RTip, const VectorX& seed,
                                        const NumericIkOptions& options) {
  const int n = model.dof();
  KinematicsData data(model);
  // (the normal equations in fixed-capacity storage: no allocation per iteration)
  using Normal = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxJointVector, kMaxJointVector>;
  using Step = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxJointVector, 1>;
  Jacobian J(6, n), J_try(6, n);
  VectorX q = seed, q_try(n);
  Eigen::Matrix<double, 6, 1> e = newton_step_error(model, data, X_RTip, q, J);
  double lambda = 1e-3;
  int stalled = 0;  // iterations in a row that cut |e|^2 by less than the stall factor
  Normal JtJ(n, n), A(n, n);
  Step g(n), dq(n);
  Eigen::LDLT<Normal> ldlt(n);
  for (int it = 0; it < options.max_iterations; ++it) {
    if (converged(e, options)) {
      for (int i = 0; i < n; ++i)
        if (model.joints[static_cast<std::size_t>(i)].is_revolute()) q[i] = wrap_to_pi(q[i]);
      return q;
    }
    // Levenberg-Marquardt: (J^T J + lambda diag) dq = J^T e, lambda adapted to the progress
    JtJ.noalias() = J.transpose() * J;
    g.noalias() = J.transpose() * e;
    A = JtJ;
    A.diagonal().array() += lambda * (1.0 + JtJ.diagonal().array());
    ldlt.compute(A);
    dq = ldlt.solve(g);
    q_try = q + dq;
    const Eigen::Matrix<double, 6, 1> e_try = newton_step_error(model, data, X_RTip, q_try, J_try);
    const double before = e.squaredNorm(), after = e_try.squaredNorm();
    stalled = after > options.stall_factor * before ? stalled + 1 : 0;
    if (after < before) {
      q.swap(q_try);
      e = e_try;
      J.swap(J_try);
      lambda = std::max(lambda * 0.1, 1e-12);
    } else {
      lambda *= 10.0;
      if (lambda > 1e8) break;
    }
    // a seed stuck at a local minimum of |e| (a pose out of reach, or another basin) crawls on for all
    // its iterations: given up
    if (options.stop_when_stalled && stalled >= options.stall_iterations) break;
  }
  return std::nullopt;
}

std::vector<IkSolution> solve_numeric_ik_all(const RobotModel& model, const Pose& X_RTip, int seeds,
                                             const NumericIkOptions& options) {
  std::vector<IkSolution> out;
  std::mt19937_64 engine(12345);
  std::uniform_real_distribution<double> angle(-kPi, kPi);
  const int n = model.dof();
  for (int s = 0; s < seeds; ++s) {
    VectorX seed = VectorX::Zero(n);
    if (s > 0)
      for (int i = 0; i < n; ++i) seed[i] = angle(engine);
    const std::optional<VectorX> q = solve_numeric_ik(model, X_RTip, seed, options);
    if (!q) continue;
    bool known = false;
    for (const IkSolution& other : out) {
      double d = 0.0;
      for (int i = 0; i < n; ++i) d = std::max(d, std::abs(wrap_to_pi((*q)[i] - other.q[i])));
      known = known || d < 1e-6;
    }
    if (!known) out.push_back(make_ik_solution("n" + std::to_string(out.size()), *q));
  }
  return out;
}

}  // namespace wearplace
