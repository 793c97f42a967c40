#include "kinematics/arm_lanes.hpp"

#include "core/simd.hpp"
#include "kinematics/arm_lanes_kernel.hpp"

namespace wearplace {

namespace {

using lanes::Lane2;
using lanes::LaneTargets;

void point_at(ArmEvaluation& e, double* scalars, int lane, LaneTargets& t) {
  for (int b = 0; b < 6; ++b) t.body[b][lane] = e.data->X_RB[static_cast<std::size_t>(b) + 1].matrix().data();
  t.body[6][lane] = e.data->X_RTip.matrix().data();
  t.S_inv[lane] = e.S_inv.data();
  t.residual[lane] = e.residual.data();
  t.newton[lane] = e.newton.data();
  t.rates[lane] = e.rates.data();
  t.accelerations[lane] = e.accelerations.data();
  t.scalars[lane] = scalars;
}

lanes::Layout layout_of(const KinematicsData& data) {
  lanes::Layout out{};
  for (int i = 0; i < 6; ++i) {
    const KinematicsData::Link& link = data.links[static_cast<std::size_t>(i)];
    lanes::Layout::Link& l = out.links[i];
    for (int j = 0; j < 3; ++j) {
      l.index[j] = link.turn.index[j];
      l.sign[j] = link.turn.sign[j];
      l.offset_axis[j] = link.offset.axis[j];
      l.offset_value[j] = link.offset.value[j];
    }
    l.offset_count = link.offset.count;
  }
  out.tip_body = data.tip_body;
  out.tip_exact = data.tip_turn.exact;
  for (int j = 0; j < 3; ++j) {
    out.tip_index[j] = data.tip_turn.index[j];
    out.tip_sign[j] = data.tip_turn.sign[j];
    out.tip_offset_axis[j] = data.tip_offset.axis[j];
    out.tip_offset_value[j] = data.tip_offset.value[j];
    for (int r = 0; r < 3; ++r) out.R_BTip[j][r] = data.X_BTip.linear()(r, j);
  }
  out.tip_offset_count = data.tip_offset.count;
  return out;
}

lanes::Target plain_target(const ArmTarget& target) {
  lanes::Target out{};
  for (int r = 0; r < 3; ++r) {
    for (int col = 0; col < 3; ++col) out.R_tip[r][col] = target.R_tip(r, col);
    out.p_tcp[r] = target.p_tcp[r];
    out.p_TipTcp[r] = target.p_TipTcp[r];
  }
  out.inv_reach = target.inv_reach;
  for (int r = 0; r < 6; ++r) {
    out.V_scaled[r] = target.V_scaled[r];
    out.A[r] = target.A[r];
  }
  return out;
}

}  // namespace

bool ArmLanes::supports(const KinematicsData& data) {
  if (data.links.size() != 6 || data.X_RB.size() < 7 || data.tip_body < 0 || data.tip_body > 6) return false;
  for (const KinematicsData::Link& link : data.links)
    if (!link.mapped) return false;
  return true;
}

ArmLanes::ArmLanes(const KinematicsData& data) : layout_(layout_of(data)) {}

void ArmLanes::set_target(const ArmTarget& target) {
  target_ = target;
  plain_ = plain_target(target);
}

void ArmLanes::evaluate(const Vector6* const* c, const Vector6* const* s, ArmEvaluation* const* out, int count, bool accelerations) const {
  int i = 0;
  for (; count - i >= 4; i += 4) run(c + i, s + i, out + i, 4, accelerations);
  const int rest = count - i;
  if (rest > 0) run(c + i, s + i, out + i, rest, accelerations);
}

// a lane whose blocks failed: S^-1 from invert6 (Gauss-Jordan where the blocks fail), and the products
// by the same lane arithmetic as the kernel's
void ArmLanes::finish_by_invert6(ArmEvaluation& e) const {
  Matrix6 S = arm_jacobian(e, target_.p_TipTcp);
  S.topRows<3>() *= target_.inv_reach;
  e.invertible = invert6(S, e.S_inv);
  if (!e.invertible) {
    e.newton.setZero();
    e.rates.setZero();
    e.accelerations.setZero();
    e.newton_size = INFINITY;
    e.inv_sq_norm = INFINITY;
    return;
  }
  double inv[6][6];
  for (int col = 0; col < 6; ++col)
    for (int r = 0; r < 6; ++r) inv[col][r] = e.S_inv(r, col);
  lanes::arm_products<double>(inv, e.residual.data(), plain_.V_scaled, e.newton.data(), e.newton_size, e.inv_sq_norm,
                              e.rates.data());
  // q'' from this S^-1 (calc_tip_bias_acceleration: the kernel's recursion, in Eigen)
  Vector6 x = target_.A - calc_tip_bias_acceleration(*e.data, e.rates, target_.p_TipTcp);
  x.head<3>() *= target_.inv_reach;
  e.accelerations = e.S_inv * x;
}

// the kernel over `count` states (1 to 4): the 4-lane kernel for 2 or more, the missing lanes repeating
// the last state into scratch
void ArmLanes::run(const Vector6* const* c, const Vector6* const* s, ArmEvaluation* const* out, int count, bool accelerations) const {
  double scalars[4][2];
  LaneTargets t;
  t.want_accelerations = accelerations;
  int failed = 0;
  if (count == 1) {
    point_at(*out[0], scalars[0], 0, t);
    const double* cp[1] = {c[0]->data()};
    const double* sp[1] = {s[0]->data()};
    failed = lanes::arm_kernel<double>(layout_, plain_, cp, sp, t);
  } else {
    struct Pad {
      double body[7][16], S_inv[36], residual[6], newton[6], rates[6], accelerations[6];
    } pad;
    const double* cp[4];
    const double* sp[4];
    for (int l = 0; l < 4; ++l) {
      const int from = l < count ? l : count - 1;
      cp[l] = c[from]->data();
      sp[l] = s[from]->data();
      if (l < count) {
        point_at(*out[l], scalars[l], l, t);
        continue;
      }
      for (int b = 0; b < 7; ++b) t.body[b][l] = pad.body[b];
      t.S_inv[l] = pad.S_inv;
      t.residual[l] = pad.residual;
      t.newton[l] = pad.newton;
      t.rates[l] = pad.rates;
      t.accelerations[l] = pad.accelerations;
      t.scalars[l] = scalars[l];
    }
    if (simd::use_avx2()) {
      failed = lanes::kernel4_avx2(layout_, plain_, cp, sp, t);
    } else {
      // two SSE2 pairs: lanes 0, 1 and lanes 2, 3
      LaneTargets upper = t;
      auto shift = [](double** p) {
        p[0] = p[2];
        p[1] = p[3];
      };
      for (auto& b : upper.body) shift(b);
      shift(upper.S_inv);
      shift(upper.residual);
      shift(upper.newton);
      shift(upper.rates);
      shift(upper.accelerations);
      shift(upper.scalars);
      failed = lanes::arm_kernel<Lane2>(layout_, plain_, cp, sp, t) | lanes::arm_kernel<Lane2>(layout_, plain_, cp + 2, sp + 2, upper) << 2;
    }
  }
  for (int l = 0; l < count; ++l) {
    ArmEvaluation& e = *out[l];
    e.J_ready = false;
    e.newton_size = scalars[l][0];
    e.inv_sq_norm = scalars[l][1];
    e.invertible = !(failed & (1 << l));
    if (!e.invertible) finish_by_invert6(e);
  }
}

const Matrix6& arm_jacobian(ArmEvaluation& e, const Vector3& p_TipTcp) {
  if (!e.J_ready) calc_tip_jacobian(*e.data, p_TipTcp, e.J);
  e.J_ready = true;
  return e.J;
}

}  // namespace wearplace
