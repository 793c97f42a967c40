#include "cell/capsule_fit.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

#include <Eigen/Eigenvalues>

#include "cell/distance.hpp"

namespace wearplace {

double FittedCapsule::volume() const { return M_PI * radius * radius * ((b - a).norm() + 4.0 / 3.0 * radius); }

namespace {

using Polygon = std::vector<Vector3>;

struct Circle {
  Eigen::Vector2d c = Eigen::Vector2d::Zero();
  double r = 0.0;
  bool holds(const Eigen::Vector2d& p) const { return (p - c).norm() <= r * (1.0 + 1e-12) + 1e-15; }
};

Circle circle_of(const Eigen::Vector2d& p, const Eigen::Vector2d& q) { return {0.5 * (p + q), 0.5 * (p - q).norm()}; }

Circle circle_of(const Eigen::Vector2d& p, const Eigen::Vector2d& q, const Eigen::Vector2d& s) {
  const Eigen::Vector2d b = q - p, c = s - p;
  const double d = 2.0 * (b.x() * c.y() - b.y() * c.x());
  if (std::abs(d) < 1e-300) {  // collinear: the circle of the farthest two
    Circle best = circle_of(p, q);
    for (const Circle& k : {circle_of(p, s), circle_of(q, s)})
      if (k.r > best.r) best = k;
    return best;
  }
  const Eigen::Vector2d u((c.y() * b.squaredNorm() - b.y() * c.squaredNorm()) / d, (b.x() * c.squaredNorm() - c.x() * b.squaredNorm()) / d);
  return {p + u, u.norm()};
}

// the smallest circle holding every point (Welzl's incremental form, on a seeded shuffle)
Circle min_enclosing_circle(std::vector<Eigen::Vector2d> pts) {
  std::mt19937_64 rng(7);
  for (std::size_t i = pts.size(); i > 1; --i) std::swap(pts[i - 1], pts[rng() % i]);
  Circle c{pts[0], 0.0};
  for (std::size_t i = 1; i < pts.size(); ++i) {
    if (c.holds(pts[i])) continue;
    c = {pts[i], 0.0};
    for (std::size_t j = 0; j < i; ++j) {
      if (c.holds(pts[j])) continue;
      c = circle_of(pts[i], pts[j]);
      for (std::size_t k = 0; k < j; ++k)
        if (!c.holds(pts[k])) c = circle_of(pts[i], pts[j], pts[k]);
    }
  }
  return c;
}

Matrix3 principal_axes(const std::vector<Vector3>& pts) {
  Vector3 mean = Vector3::Zero();
  for (const Vector3& p : pts) mean += p;
  mean /= static_cast<double>(pts.size());
  Matrix3 cov = Matrix3::Zero();
  for (const Vector3& p : pts) cov += (p - mean) * (p - mean).transpose();
  const Eigen::SelfAdjointEigenSolver<Matrix3> eig(cov);
  return eig.eigenvectors();  // columns, ascending variance
}

// the capsule of least volume with its axis along u through the centre of the points' smallest circle
// across u, its radius swept from that circle's to the ball's
FittedCapsule fit_about_axis(const std::vector<Vector3>& pts, const Vector3& u, int radius_steps) {
  const Vector3 v = u.unitOrthogonal(), w = u.cross(v);
  std::vector<Eigen::Vector2d> across(pts.size());
  std::vector<double> t(pts.size());
  for (std::size_t i = 0; i < pts.size(); ++i) {
    across[i] = {v.dot(pts[i]), w.dot(pts[i])};
    t[i] = u.dot(pts[i]);
  }
  const Circle circle = min_enclosing_circle(across);
  std::vector<double> rho(pts.size());
  double r0 = 0.0;
  for (std::size_t i = 0; i < pts.size(); ++i) r0 = std::max(r0, rho[i] = (across[i] - circle.c).norm());
  const auto [t_lo, t_hi] = std::minmax_element(t.begin(), t.end());
  const double half = 0.5 * (*t_hi - *t_lo);
  const double r1 = std::hypot(r0, half);
  double best_volume = std::numeric_limits<double>::infinity(), best_r = r0, best_s0 = 0.0, best_s1 = 0.0;
  for (int k = 0; k <= radius_steps; ++k) {
    const double r = r0 + (r1 - r0) * k / radius_steps;
    double s0 = std::numeric_limits<double>::infinity(), s1 = -s0;
    for (std::size_t i = 0; i < pts.size(); ++i) {
      const double reach = std::sqrt(std::max(0.0, r * r - rho[i] * rho[i]));
      s0 = std::min(s0, t[i] + reach);
      s1 = std::max(s1, t[i] - reach);
    }
    if (s0 > s1) s0 = s1 = 0.5 * (s0 + s1);  // a ball
    const double volume = M_PI * r * r * ((s1 - s0) + 4.0 / 3.0 * r);
    if (volume < best_volume) best_volume = volume, best_r = r, best_s0 = s0, best_s1 = s1;
  }
  const Vector3 centre = circle.c.x() * v + circle.c.y() * w;
  FittedCapsule c{centre + best_s0 * u, centre + best_s1 * u, best_r};
  // rounding never leaves a point outside
  double far = 0.0;
  for (const Vector3& p : pts) far = std::max(far, point_segment_distance(p, c.a, c.b));
  c.radius = std::max(c.radius, far) * (1.0 + 1e-12) + 1e-12;
  return c;
}

// the best of the capsules about the points' principal axes and the mesh frame's axes (which CAD
// exports of turned parts often align with)
FittedCapsule fit_points(const std::vector<Vector3>& pts, int radius_steps) {
  const Matrix3 principal = principal_axes(pts);
  FittedCapsule best;
  double best_volume = std::numeric_limits<double>::infinity();
  for (int k = 5; k >= 0; --k) {
    const Vector3 u = k >= 3 ? Vector3(principal.col(k - 3)) : Vector3(Vector3::Unit(k));
    const FittedCapsule c = fit_about_axis(pts, u, radius_steps);
    if (c.volume() < best_volume) best_volume = c.volume(), best = c;
  }
  return best;
}

// one side of a polygon cut by the plane n.x = d (side +1: n.x >= d)
Polygon clip(const Polygon& poly, const Vector3& n, double d, int side) {
  Polygon out;
  for (std::size_t i = 0; i < poly.size(); ++i) {
    const Vector3& p = poly[i];
    const Vector3& q = poly[(i + 1) % poly.size()];
    const double dp = side * (n.dot(p) - d), dq = side * (n.dot(q) - d);
    if (dp >= 0.0) out.push_back(p);
    if ((dp > 0.0 && dq < 0.0) || (dp < 0.0 && dq > 0.0)) out.push_back(p + (q - p) * (dp / (dp - dq)));
  }
  return out;
}

std::vector<Vector3> points_of(const std::vector<Polygon>& polys) {
  std::vector<Vector3> pts;
  for (const Polygon& p : polys) pts.insert(pts.end(), p.begin(), p.end());
  std::sort(pts.begin(), pts.end(), [](const Vector3& x, const Vector3& y) {
    return std::lexicographical_compare(x.data(), x.data() + 3, y.data(), y.data() + 3);
  });
  pts.erase(std::unique(pts.begin(), pts.end()), pts.end());
  return pts;
}

// at most this many points, evenly taken, to judge a cut (the kept pieces are fitted on all of theirs)
std::vector<Vector3> thinned(const std::vector<Vector3>& pts, std::size_t most) {
  if (pts.size() <= most) return pts;
  std::vector<Vector3> out;
  for (std::size_t i = 0; i < most; ++i) out.push_back(pts[i * pts.size() / most]);
  return out;
}

constexpr int kRadiusSteps = 24;
constexpr int kJudgeRadiusSteps = 8;
constexpr std::size_t kJudgePoints = 1500;

struct Piece {
  std::vector<Polygon> polygons;
  FittedCapsule capsule;
};

Piece make_piece(std::vector<Polygon> polygons) {
  Piece p;
  p.polygons = std::move(polygons);
  p.capsule = fit_points(points_of(p.polygons), kRadiusSteps);
  return p;
}

// The best cut of a piece across one of its principal axes: the two sides' polygons and their judged
// volume (on thinned points; +inf when no cut leaves two sides).
struct Cut {
  std::vector<Polygon> sides[2];
  double volume = std::numeric_limits<double>::infinity();
};

Cut best_cut(const Piece& piece) {
  const std::vector<Vector3> pts = points_of(piece.polygons);
  const Matrix3 axes = principal_axes(pts);
  Cut best;
  for (int k = 2; k >= 0; --k) {
    const Vector3 n = axes.col(k);
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (const Vector3& p : pts) lo = std::min(lo, n.dot(p)), hi = std::max(hi, n.dot(p));
    if (hi - lo < 1e-9) continue;
    for (double f : {0.2, 0.35, 0.5, 0.65, 0.8}) {
      const double d = lo + f * (hi - lo);
      Cut cut;
      for (const Polygon& poly : piece.polygons)
        for (int s = 0; s < 2; ++s) {
          Polygon part = clip(poly, n, d, s == 0 ? -1 : 1);
          if (part.size() >= 3) cut.sides[s].push_back(std::move(part));
        }
      if (cut.sides[0].empty() || cut.sides[1].empty()) continue;
      cut.volume = 0.0;
      for (const auto& side : cut.sides) cut.volume += fit_points(thinned(points_of(side), kJudgePoints), kJudgeRadiusSteps).volume();
      if (cut.volume < best.volume) best = std::move(cut);
    }
  }
  return best;
}

}  // namespace

std::vector<FittedCapsule> fit_mesh_capsules(const TriangleMesh& mesh, const CapsuleFitOptions& options) {
  std::vector<Polygon> polygons;
  for (const auto& t : mesh.triangles)
    polygons.push_back({mesh.vertices[static_cast<std::size_t>(t[0])], mesh.vertices[static_cast<std::size_t>(t[1])],
                        mesh.vertices[static_cast<std::size_t>(t[2])]});
  std::vector<Piece> pieces;
  pieces.push_back(make_piece(std::move(polygons)));
  // cut the piece whose cut saves the most volume, while the saving is worth a capsule more
  std::vector<Cut> cuts;
  cuts.push_back(best_cut(pieces[0]));
  while (static_cast<int>(pieces.size()) < options.max_capsules) {
    std::size_t pick = pieces.size();
    double saved = 0.0;
    for (std::size_t i = 0; i < pieces.size(); ++i) {
      const double v = pieces[i].capsule.volume();
      if (cuts[i].volume <= (1.0 - options.min_gain) * v && v - cuts[i].volume > saved) saved = v - cuts[i].volume, pick = i;
    }
    if (pick == pieces.size()) break;
    Piece a = make_piece(std::move(cuts[pick].sides[0]));
    Piece b = make_piece(std::move(cuts[pick].sides[1]));
    pieces[pick] = std::move(a);
    cuts[pick] = best_cut(pieces[pick]);
    pieces.push_back(std::move(b));
    cuts.push_back(best_cut(pieces.back()));
  }
  std::vector<FittedCapsule> out;
  for (const Piece& p : pieces) out.push_back(p.capsule);
  return out;
}

double capsule_fit_excess(const TriangleMesh& mesh, const std::vector<FittedCapsule>& capsules, int samples_per_capsule) {
  std::vector<Triangle> tris;
  for (const auto& t : mesh.triangles)
    tris.push_back({mesh.vertices[static_cast<std::size_t>(t[0])], mesh.vertices[static_cast<std::size_t>(t[1])],
                    mesh.vertices[static_cast<std::size_t>(t[2])]});
  double excess = 0.0;
  const double golden = M_PI * (3.0 - std::sqrt(5.0));
  for (std::size_t c = 0; c < capsules.size(); ++c) {
    const FittedCapsule& cap = capsules[c];
    const Vector3 axis = cap.b - cap.a;
    const double length = axis.norm();
    const Vector3 u = length > 0.0 ? Vector3(axis / length) : Vector3::UnitZ();
    const Vector3 v = u.unitOrthogonal(), w = u.cross(v);
    // the samples' share on the side in proportion to its area (2 pi r L against 4 pi r^2 for the caps)
    const int side = static_cast<int>(samples_per_capsule * length / (length + 2.0 * cap.radius));
    const int caps = std::max(16, samples_per_capsule - side);
    std::vector<Vector3> points;
    for (int i = 0; i < caps; ++i) {  // a Fibonacci sphere split into the two end caps
      const double z = 1.0 - (2.0 * i + 1.0) / caps, s = std::sqrt(1.0 - z * z), phi = golden * i;
      const Vector3 d = z * u + s * std::cos(phi) * v + s * std::sin(phi) * w;
      points.push_back((z <= 0.0 ? cap.a : cap.b) + cap.radius * d);
    }
    const int rings = std::max(1, static_cast<int>(std::sqrt(static_cast<double>(side))));
    for (int i = 0; i < side; ++i) {
      const double along = (i / rings + 0.5) / ((side + rings - 1) / rings), phi = golden * i;
      points.push_back(cap.a + along * axis + cap.radius * (std::cos(phi) * v + std::sin(phi) * w));
    }
    for (const Vector3& p : points) {
      bool inside_other = false;
      for (std::size_t k = 0; k < capsules.size() && !inside_other; ++k)
        inside_other = k != c && point_segment_distance(p, capsules[k].a, capsules[k].b) < capsules[k].radius - 1e-9;
      if (inside_other) continue;
      double d = std::numeric_limits<double>::infinity();
      for (const Triangle& t : tris) d = std::min(d, (closest_point_on_triangle(p, t) - p).squaredNorm());
      excess = std::max(excess, std::sqrt(d));
    }
  }
  return excess;
}

}  // namespace wearplace
