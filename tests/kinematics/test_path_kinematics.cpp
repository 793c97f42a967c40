#include "kinematics/path_kinematics.hpp"

#include <cstdio>
#include <cstring>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "core/simd.hpp"
#include "kinematics/arm_lanes.hpp"
#include "path/path_file.hpp"
#include "path/timed_path.hpp"
#include "robot/urdf_loader.hpp"
#include "test_arms.hpp"
#include "test_paths.hpp"
#include "test_support.hpp"

namespace wearplace {
namespace {

using testing::in_base_frame;

std::vector<PathSample> example(const std::string& letter, double speed, double dt) {
  PathSpec spec = load_path_file(testing::source_path("examples/paths/" + letter + ".yaml"));
  spec.timing.speed = speed;
  return TimedPath::build(spec).sample(dt);
}

const Pose kBase = make_pose(Vector3(0.0, -0.25, -0.05));  // a UR3 spot that reaches the example paths

std::vector<BranchResult> track(const RobotModel& model, const std::vector<TcpSample>& samples,
                                const KinematicChecks& checks = {}) {
  return track_branches(model, detect_ur_geometry(model), Pose::Identity(), samples, checks);
}

const BranchResult* find(const std::vector<BranchResult>& branches, const std::string& name) {
  for (const BranchResult& b : branches)
    if (b.name == name) return &b;
  return nullptr;
}

TEST(PathKinematics, TrackedBranchesFollowThePoseAndSpeedsMatchFiniteDifferences) {
  const RobotModel ur3 = load_robot("ur3");
  KinematicsData data(ur3);
  PathSpec spec = load_path_file(testing::source_path("examples/paths/D.yaml"));
  const TimedPath path = TimedPath::build(spec);
  const std::vector<double> breaks = path.breakpoints();
  double err_qd[2] = {0, 0}, err_qdd[2] = {0, 0};
  int valid = 0;
  for (int j = 0; j < 2; ++j) {
    const double dt = j == 0 ? 0.004 : 0.002;
    const std::vector<TcpSample> samples = in_base_frame(path.sample(dt), kBase);
    const std::vector<BranchResult> branches = track(ur3, samples);
    ASSERT_FALSE(branches.empty());
    for (const BranchResult& b : branches) {
      if (b.status != Rejection::kValid) continue;
      if (j == 0) ++valid;
      for (std::size_t k = 0; k < b.q.size(); ++k) {
        calc_forward_kinematics(ur3, b.q[k], data);
        ASSERT_LT((data.X_RTip.translation() - samples[k].X_BaseTcp.translation()).norm(), 1e-9) << b.name;
      }
      // centred differences of q against qdot and of qdot against qddot, at the same times for both
      // steps, away from breakpoints (where accelerations jump)
      for (std::size_t k = 1; k + 1 < b.q.size(); ++k) {
        const double t = samples[k].t;
        if (std::abs(std::remainder(t, 0.02)) > 1e-9) continue;
        double near = 1e9;
        for (double bp : breaks) near = std::min(near, std::abs(t - bp));
        if (near < 0.01) continue;
        err_qd[j] = std::max(err_qd[j], ((b.q[k + 1] - b.q[k - 1]) / (2 * dt) - b.qd[k]).lpNorm<Eigen::Infinity>());
        err_qdd[j] = std::max(err_qdd[j], ((b.qd[k + 1] - b.qd[k - 1]) / (2 * dt) - b.qdd[k]).lpNorm<Eigen::Infinity>());
      }
    }
  }
  EXPECT_GT(valid, 0);
  EXPECT_LT(err_qd[0], 1e-3);
  EXPECT_LT(err_qd[1], err_qd[0] / 3 + 1e-10) << "errors fall like dt^2";
  EXPECT_LT(err_qdd[0], 1e-2);
  EXPECT_LT(err_qdd[1], err_qdd[0] / 3 + 1e-9) << "errors fall like dt^2";
}

// Sample k of branch b against the exact rates at its q (calc_joint_rates, forward kinematics into
// `data`): the largest relative errors of q' and q'' so far, in qd_err and qdd_err
void add_rate_errors(const RobotModel& model, KinematicsData& data, const std::vector<TcpSample>& path, const BranchResult& b,
                     std::size_t k, double& qd_err, double& qdd_err) {
  calc_forward_kinematics(model, b.q[k], data);
  VectorX qd(6), qdd(6);
  ASSERT_TRUE(calc_joint_rates(model, data, Vector3::Zero(), path[k].V, path[k].A, qd, qdd));
  qd_err = std::max(qd_err, (qd - b.qd[k]).norm() / std::max(1.0, qd.norm()));
  qdd_err = std::max(qdd_err, (qdd - b.qdd[k]).norm() / std::max(1.0, qdd.norm()));
}

TEST(PathKinematics, NewtonStepsGiveTheClosedFormsSolutionAndItsRates) {
  // most samples are solved by one or two Newton steps from the prediction; each q must be a closed-form
  // solution to 1e-12 (the nearest of all 8), and q', q'' (evaluated at the prediction or at the first
  // step's end, within 1e-7 rad of q)
  // within 1e-6 of the exact rates at q (calc_joint_rates), relative to their size
  const RobotModel ur3 = load_robot("ur3");
  const std::optional<UrGeometry> g = detect_ur_geometry(ur3);
  ASSERT_TRUE(g);
  KinematicsData data(ur3);
  long samples = 0, newton = 0;
  double q_err = 0.0, qd_err = 0.0, qdd_err = 0.0;
  for (const char* letter : {"A", "C", "E"}) {
    for (const Vector3& p : {Vector3(0.0, -0.25, -0.05), Vector3(0.1, -0.3, 0.0)}) {
      const std::vector<TcpSample> samples_k = in_base_frame(example(letter, 0.1, 0.008), make_pose(p));
      for (const BranchResult& b : track(ur3, samples_k)) {
        samples += static_cast<long>(b.q.size());
        newton += b.newton_steps;
        for (std::size_t k = 0; k < b.q.size(); ++k) {
          double nearest = 1e9;
          for (const IkSolution& s : solve_ur_ik(ur3, *g, samples_k[k].X_BaseTcp, b.q[k][5], b.q[k][0])) {
            double d = 0.0;
            for (int j = 0; j < 6; ++j) d = std::max(d, std::abs(wrap_to_pi(s.q[j] - b.q[k][j])));
            nearest = std::min(nearest, d);
          }
          q_err = std::max(q_err, nearest);
          ASSERT_NO_FATAL_FAILURE(add_rate_errors(ur3, data, samples_k, b, k, qd_err, qdd_err));
        }
      }
    }
  }
  ASSERT_GT(samples, 10000);
  EXPECT_GT(newton, samples * 8 / 10) << "the Newton step solves most samples";
  EXPECT_LT(newton, samples) << "the closed form solves some (the first, corners)";
  EXPECT_LT(q_err, 1e-12);
  EXPECT_LT(qd_err, 1e-6);
  EXPECT_LT(qdd_err, 1e-6);
  fmt::print("samples {} newton {} ({:.1f} %), q error {:.2g} rad, rate errors {:.2g} {:.2g}\n", samples, newton,
             100.0 * static_cast<double>(newton) / static_cast<double>(samples), q_err, qd_err, qdd_err);
}

TEST(PathKinematics, ArmsTheLanesDoNotTakeAreTrackedByTheScalarFunctions) {
  // a UR5 URDF that rounds pi/2 to 11 digits: not for the lanes (ArmLanes::supports), so the tracker
  // evaluates its Newton starts one by one with the scalar functions. Each q must reach its sample's
  // pose and q' must be the exact rates at q, as for the lanes
  const RobotModel ur5 = load_robot(testing::source_path("tests/data/ur5_kinematics.urdf"));
  ASSERT_FALSE(ArmLanes::supports(KinematicsData(ur5)));
  KinematicsData data(ur5);
  long samples = 0, newton = 0;
  double p_err = 0.0, qd_err = 0.0, qdd_err = 0.0;
  for (const char* letter : {"A", "D"}) {
    const std::vector<TcpSample> path = in_base_frame(example(letter, 0.1, 0.008), make_pose(Vector3(0.0, -0.35, -0.1)));
    for (const BranchResult& b : track(ur5, path)) {
      samples += static_cast<long>(b.q.size());
      newton += b.newton_steps;
      for (std::size_t k = 0; k < b.q.size(); ++k) {
        ASSERT_NO_FATAL_FAILURE(add_rate_errors(ur5, data, path, b, k, qd_err, qdd_err));
        p_err = std::max(p_err, (data.X_RTip.translation() - path[k].X_BaseTcp.translation()).norm());
      }
    }
  }
  ASSERT_GT(samples, 2000);
  EXPECT_GT(newton, samples * 8 / 10) << "the Newton step solves most samples";
  EXPECT_LT(p_err, 1e-10);
  EXPECT_LT(qd_err, 1e-6);
  EXPECT_LT(qdd_err, 1e-6);
}

TEST(PathKinematics, TheBranchesAreTheSameBitsWithAvx2LanesAndWithSse2Pairs) {
  // the tracker evaluates the UR3's branches in SIMD lanes (arm_lanes.hpp): a CPU without AVX2 (its
  // SSE2 pairs) must give every branch the same outcome and the same q, q', q'' bit for bit
  const RobotModel ur3 = load_robot("ur3");
  ASSERT_TRUE(ArmLanes::supports(KinematicsData(ur3)));
  // without AVX2 both runs take the SSE2 pairs: the comparison then checks nothing across widths
  if (!simd::cpu_has_avx2())
    std::fprintf(stderr, "NOTE: this CPU has no AVX2; the 4-lane kernel is not run and the comparison is of the SSE2 pairs with themselves\n");
  auto same = [](const std::vector<JointVector>& a, const std::vector<JointVector>& b) {
    if (a.size() != b.size()) return false;
    for (std::size_t k = 0; k < a.size(); ++k)
      if (a[k].size() != b[k].size() || std::memcmp(a[k].data(), b[k].data(), sizeof(double) * static_cast<std::size_t>(a[k].size())) != 0)
        return false;
    return true;
  };
  long compared = 0;
  for (const char* letter : {"A", "B", "C", "D", "E"}) {
    for (const Vector3& p : {Vector3(0.0, -0.25, -0.05), Vector3(0.1, -0.3, 0.0), Vector3(-0.2, 0.2, 0.1)}) {
      const std::vector<TcpSample> samples = in_base_frame(example(letter, 0.2, 0.008), make_pose(p));
      const std::vector<BranchResult> best = track(ur3, samples);
      simd::set_isa(simd::Isa::kBaseline);
      const std::vector<BranchResult> pairs = track(ur3, samples);
      simd::set_isa(simd::Isa::kBest);
      ASSERT_EQ(best.size(), pairs.size()) << letter;
      for (std::size_t i = 0; i < best.size(); ++i) {
        const BranchResult &a = best[i], &b = pairs[i];
        EXPECT_EQ(a.name, b.name);
        EXPECT_EQ(a.status, b.status) << letter << " " << a.name;
        EXPECT_EQ(a.failed_sample, b.failed_sample) << letter << " " << a.name;
        EXPECT_EQ(a.newton_steps, b.newton_steps) << letter << " " << a.name;
        EXPECT_TRUE(same(a.q, b.q) && same(a.qd, b.qd) && same(a.qdd, b.qdd)) << letter << " " << a.name;
        EXPECT_EQ(std::memcmp(&a.min_singularity_measure, &b.min_singularity_measure, sizeof(double)), 0) << letter << " " << a.name;
        compared += static_cast<long>(a.q.size());
      }
    }
  }
  EXPECT_GT(compared, 20000);
}

TEST(PathKinematics, UnreachablePartOfAPathIsReportedAtItsFirstSample) {
  const RobotModel ur3 = load_robot("ur3");
  // from a base 0.45 m from the middle of path A, its far side is out of reach
  const std::vector<TcpSample> samples = in_base_frame(example("A", 0.1, 0.008), make_pose(Vector3(-0.45, 0.0, -0.05)));
  // near the edge of reach the joints race and the wrist straightens: with those checks on, a speed
  // limit or singularity comes first; off, the edge itself is found
  KinematicChecks edge_only;
  edge_only.speed_limits = false;
  edge_only.singularity = false;
  const std::vector<BranchResult> branches = track(ur3, samples, edge_only);
  ASSERT_FALSE(branches.empty());
  for (const BranchResult& b : branches) {
    EXPECT_TRUE(b.status == Rejection::kUnreachable || b.status == Rejection::kJump) << b.name << " " << b.detail;
    EXPECT_GT(b.failed_sample, 0);
    EXPECT_EQ(b.failed_time, samples[static_cast<std::size_t>(b.failed_sample)].t);
  }
  // and a base 2 m away: no solution even at the first sample, which the reach screen knew
  const std::vector<TcpSample> far = in_base_frame(example("A", 0.1, 0.008), make_pose(Vector3(2.0, 0.0, 0.0)));
  EXPECT_TRUE(track(ur3, far).empty());
  EXPECT_FALSE(make_reach_screen(ur3).passes(far[0].X_BaseTcp));
}

TEST(PathKinematics, PositionLimitNamesTheJointAndTheFirstSampleOutside) {
  std::string urdf = builtin_robot_urdf("ur3");
  const std::string pan = "<limit lower=\"-6.283185307179586\" upper=\"6.283185307179586\" effort=\"56\" velocity=\"3.141592653589793\"/>";
  urdf.replace(urdf.find(pan), pan.size(), "<limit lower=\"-0.3\" upper=\"0.3\" effort=\"56\" velocity=\"3.141592653589793\"/>");
  const RobotModel tight = load_robot_from_string(urdf, "tight.urdf", ".");
  const std::vector<TcpSample> samples = in_base_frame(example("A", 0.1, 0.008), kBase);
  const std::vector<BranchResult> branches = track(tight, samples);
  ASSERT_FALSE(branches.empty());
  for (const BranchResult& b : branches) {
    EXPECT_EQ(b.status, Rejection::kPositionLimit) << b.name;
    EXPECT_NE(b.detail.find("joint 1 (shoulder_pan_joint)"), std::string::npos) << b.detail;
  }
  // the unconstrained UR3 follows the same path on some branch, and where its joint 1 first leaves
  // [-0.3, 0.3] is the sample the tight robot reports
  int valid = 0;
  for (const BranchResult& free : track(load_robot("ur3"), samples)) {
    if (free.status != Rejection::kValid) continue;
    ++valid;
    const BranchResult* tight_branch = find(branches, free.name);
    ASSERT_TRUE(tight_branch);
    int first_out = -1;
    for (std::size_t k = 0; k < free.q.size() && first_out < 0; ++k)
      if (std::abs(free.q[k][0]) > 0.3) first_out = static_cast<int>(k);
    EXPECT_EQ(tight_branch->failed_sample, first_out) << free.name;
  }
  EXPECT_GT(valid, 0);
}

TEST(PathKinematics, SpeedLimitOnlyAtTheFasterSpeed) {
  const RobotModel ur3 = load_robot("ur3");
  const std::vector<BranchResult> slow = track(ur3, in_base_frame(example("B", 0.1, 0.008), kBase));
  const BranchResult* ok = nullptr;
  for (const BranchResult& b : slow)
    if (b.status == Rejection::kValid) ok = &b;
  ASSERT_TRUE(ok);
  // joint limits 1.5 times the peak speeds of that branch at 0.1 m/s: twice the speed breaks them
  RobotLoadOptions options;
  for (int j = 0; j < 6; ++j) {
    double peak = 0.0;
    for (const JointVector& qd : ok->qd) peak = std::max(peak, std::abs(qd[j]));
    options.omega_max[ur3.joints[static_cast<std::size_t>(j)].name] = 1.5 * peak + 1e-9;
  }
  const RobotModel limited = load_robot("ur3", options);
  const std::vector<BranchResult> slow_all = track(limited, in_base_frame(example("B", 0.1, 0.008), kBase));
  const BranchResult* at_slow = find(slow_all, ok->name);
  ASSERT_TRUE(at_slow);
  EXPECT_EQ(at_slow->status, Rejection::kValid) << at_slow->detail;
  const std::vector<BranchResult> fast_all = track(limited, in_base_frame(example("B", 0.2, 0.008), kBase));
  const BranchResult* at_fast = find(fast_all, ok->name);
  ASSERT_TRUE(at_fast);
  EXPECT_EQ(at_fast->status, Rejection::kSpeedLimit);
  EXPECT_NE(at_fast->detail.find("speed"), std::string::npos);
}

TEST(PathKinematics, PathThroughTheWristSingularity) {
  const RobotModel ur3 = load_robot("ur3");
  KinematicsData data(ur3);
  VectorX q(6);
  q << 0.3, -1.1, 1.3, -0.6, 0.0, 0.4;  // q5 = 0
  calc_forward_kinematics(ur3, q, data);
  const Pose X_s = data.X_RTip;
  // a straight line through that pose at fixed orientation, 0.05 m on either side
  const Vector3 d = Vector3(0.3, 0.5, -0.2).normalized();
  const std::string yaml = fmt::format(
      "start: [{}, {}, {}]\norientation: {{quaternion: [{}, {}, {}, {}]}}\nsegments:\n  - line: [{}, {}, {}]\n",
      (X_s.translation() - 0.05 * d).x(), (X_s.translation() - 0.05 * d).y(), (X_s.translation() - 0.05 * d).z(),
      Eigen::Quaterniond(X_s.linear()).x(), Eigen::Quaterniond(X_s.linear()).y(), Eigen::Quaterniond(X_s.linear()).z(),
      Eigen::Quaterniond(X_s.linear()).w(), (X_s.translation() + 0.05 * d).x(), (X_s.translation() + 0.05 * d).y(),
      (X_s.translation() + 0.05 * d).z());
  const io::YamlDocument doc = io::YamlDocument::parse(yaml, "line.yaml");
  const std::vector<PathSample> path = TimedPath::build(read_path(doc.root())).sample(0.008);
  const std::vector<BranchResult> branches = track(ur3, in_base_frame(path, Pose::Identity()));
  int singular = 0;
  for (const BranchResult& b : branches) {
    if (b.status != Rejection::kSingularity) continue;
    ++singular;
    // it fails before the middle, where q5 = 0, not at the start
    EXPECT_GT(b.failed_time, 0.0);
    EXPECT_LE(b.failed_time, path.back().t / 2 + 1e-9) << b.name;
  }
  EXPECT_GT(singular, 0);
}

TEST(PathKinematics, LeastSingularityMeasureIsTheLeastOverTheSamples) {
  // a valid branch's least measure against the eigen solve at every one of its samples (at q; the
  // tracker's Jacobian is at the Newton step's prediction, within 1e-7 rad of q)
  const RobotModel ur3 = load_robot("ur3");
  const double reach = arm_reach(ur3);
  KinematicsData data(ur3);
  Jacobian J(6, 6);
  int checked = 0;
  for (const std::string letter : {"A", "B", "C", "D", "E"})
    for (const Vector3& p : {Vector3(0.0, -0.25, -0.05), Vector3(0.1, 0.2, -0.1), Vector3(-0.2, 0.0, 0.05)}) {
      const std::vector<TcpSample> samples = in_base_frame(example(letter, 0.1, 0.008), make_pose(p));
      for (const BranchResult& b : track(ur3, samples)) {
        if (b.status != Rejection::kValid) continue;
        double least = 1e300;
        for (const JointVector& q : b.q) {
          calc_forward_kinematics(ur3, q, data);
          calc_tip_jacobian(ur3, data, Vector3::Zero(), J);
          least = std::min(least, calc_singularity_measure(J, reach));
        }
        EXPECT_NEAR(b.min_singularity_measure, least, 1e-5 * least + 1e-9) << letter << " " << b.name;
        ++checked;
      }
    }
  EXPECT_GT(checked, 20);
}

TEST(PathKinematics, SecondDerivativesAreSolvedWhereMarkedAndExtrapolatedBetween) {
  // the same path tracked with q'' solved at every sample and with only every 5th sample and those either
  // side of each breakpoint marked (as the search marks its dynamics samples): the same outcome; q to
  // rounding, q' and the marked q'' within the rates' own 1e-6 (they come from the predictions, which
  // differ, since q'' between the marked samples is extrapolated: it only feeds the next prediction).
  // Only the marked samples' q'' is kept, in order
  const RobotModel ur3 = load_robot("ur3");
  const std::optional<UrGeometry> ur = detect_ur_geometry(ur3);
  for (const std::string letter : {"A", "E"}) {
    PathSpec spec = load_path_file(testing::source_path("examples/paths/" + letter + ".yaml"));
    spec.timing.speed = 0.1;
    const TimedPath path = TimedPath::build(spec);
    const std::vector<TcpSample> samples = in_base_frame(path.sample(0.008), kBase);
    std::vector<PathPoint> points(samples.size());
    PathTiming timing;
    std::vector<char> marked(samples.size(), 0);
    for (std::size_t k = 0; k < samples.size(); ++k) {
      points[k] = {samples[k].t, samples[k].X_BaseTcp, samples[k].V, samples[k].A};
      timing.t.push_back(samples[k].t);
      timing.ud.push_back(1.0);
      timing.udd.push_back(0.0);
      marked[k] = k % 5 == 0;
    }
    for (const double t : path.breakpoints()) {
      const std::size_t k = static_cast<std::size_t>(std::lower_bound(timing.t.begin(), timing.t.end(), t - 1e-12) - timing.t.begin());
      for (std::size_t j = k > 0 ? k - 1 : 0; j <= k + 1 && j < samples.size(); ++j) marked[j] = 1;
    }
    std::vector<SharedBranchResult> all, some;
    const Pose X_TipTcp = Pose::Identity();
    const std::vector<const PathTiming*> timings{&timing};
    const KinematicChecks checks;
    TrackerData data;
    const TrackRequest every{ur3, ur, X_TipTcp, points, timings, checks};
    track_branches_shared(every, data, all);
    TrackRequest marked_only{ur3, ur, X_TipTcp, points, timings, checks};
    marked_only.solved_ddq = &marked;
    track_branches_shared(marked_only, data, some);
    ASSERT_EQ(all.size(), some.size());
    double dq_err = 0.0, marked_err = 0.0;
    int valid = 0;
    for (std::size_t i = 0; i < all.size(); ++i) {
      ASSERT_EQ(all[i].on[0].status, some[i].on[0].status) << letter << " " << all[i].name;
      ASSERT_EQ(all[i].dq.size(), some[i].dq.size());
      ASSERT_EQ(all[i].ddq.size(), all[i].dq.size());
      valid += all[i].on[0].status == Rejection::kValid;
      std::size_t c = 0;  // marked samples so far
      for (std::size_t k = 0; k < all[i].dq.size(); ++k) {
        EXPECT_LT((all[i].q[k] - some[i].q[k]).lpNorm<Eigen::Infinity>(), 1e-12);
        dq_err = std::max(dq_err, (all[i].dq[k] - some[i].dq[k]).norm() / (1.0 + all[i].dq[k].norm()));
        if (!marked[k]) continue;
        ASSERT_LT(c, some[i].ddq.size()) << letter << " " << all[i].name;
        marked_err = std::max(marked_err, (all[i].ddq[k] - some[i].ddq[c]).norm() / (1.0 + all[i].ddq[k].norm()));
        ++c;
      }
      EXPECT_EQ(c, some[i].ddq.size()) << letter << " " << all[i].name << ": q'' kept only at the marked samples";
    }
    EXPECT_GT(valid, 0) << letter;
    EXPECT_LT(dq_err, 1e-6) << letter;
    EXPECT_LT(marked_err, 1e-6) << letter;
    // solved at every sample, the predictions would be the same and so would every number
    EXPECT_GT(dq_err, 0.0) << letter << ": no sample extrapolated?";
  }
}

TEST(PathKinematics, AStepTheSpeedsDoNotExplainIsAJump) {
  const RobotModel ur3 = load_robot("ur3");
  // the TCP moves 20 mm between two samples 8 ms apart while the samples say it stands still
  std::vector<TcpSample> samples(2);
  samples[0].X_BaseTcp = make_pose(Vector3(0.3, 0.1, 0.2), Vector3(M_PI, 0, 0));
  samples[1] = samples[0];
  samples[1].t = 0.008;
  samples[1].X_BaseTcp.translation().x() += 0.02;
  for (const BranchResult& b : track(ur3, samples)) {
    EXPECT_EQ(b.status, Rejection::kJump) << b.name << " " << to_string(b.status);
    EXPECT_EQ(b.failed_sample, 1);
  }
}

TEST(PathKinematics, ReachScreenNeverRejectsASolvablePose) {
  for (const testing::Arm& arm : {testing::ur3_arm(), testing::tilted_arm()}) {
    const ReachScreen screen = make_reach_screen(arm.model);
    KinematicsData data(arm.model);
    testing::RandomStates random(41);
    for (int s = 0; s < 2000; ++s) {
      VectorX q = random.uniform(arm.model.dof(), M_PI);
      for (int j = 0; j < arm.model.dof(); ++j) {
        const Joint& joint = arm.model.joints[static_cast<std::size_t>(j)];
        if (!joint.is_revolute()) q[j] = joint.q_min + (joint.q_max - joint.q_min) * (q[j] + M_PI) / (2 * M_PI);
      }
      calc_forward_kinematics(arm.model, q, data);
      EXPECT_TRUE(screen.passes(data.X_RTip)) << arm.model.name;
    }
  }
}

TEST(PathKinematics, FirstSolutionCheckAgreesWithTheBranchesTheTrackerStarts) {
  // the search skips building a path whose first sample has no closed-form solution: that must be
  // exactly where the tracker would start no branch, in reach, out of reach and at its edge
  const testing::Arm arm = testing::ur3_arm();
  const std::optional<UrGeometry> ur = detect_ur_geometry(arm.model);
  ASSERT_TRUE(ur.has_value());
  const Pose X_TipTcp = make_pose(Vector3(0.0, 0.0, 0.1));
  KinematicsData data(arm.model);
  testing::RandomStates random(47);
  TrackerData tracker;
  int reachable = 0, unreachable = 0;
  for (int s = 0; s < 600; ++s) {
    calc_forward_kinematics(arm.model, random.uniform(6, M_PI), data);
    TcpSample sample;
    sample.X_BaseTcp = data.X_RTip * X_TipTcp;
    // stretched away from the shoulder by 0 to 30 %: from inside the workspace to beyond its boundary
    const double stretch = 1.0 + 0.3 * (s % 7) / 6.0;
    sample.X_BaseTcp.translation() *= stretch;
    const bool expected = !track_branches(arm.model, ur, X_TipTcp, {sample}, {}).empty();
    EXPECT_EQ(has_first_solution(arm.model, ur, X_TipTcp, sample.X_BaseTcp, tracker), expected) << "sample " << s;
    (expected ? reachable : unreachable)++;
  }
  EXPECT_GT(reachable, 100);
  EXPECT_GT(unreachable, 100);
  // no closed form: the tracker decides
  EXPECT_TRUE(has_first_solution(arm.model, std::nullopt, X_TipTcp, make_pose(Vector3(10.0, 0.0, 0.0)), tracker));
}

}  // namespace
}  // namespace wearplace
