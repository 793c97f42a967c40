#pragma once
// A recording of the real robot against the simulation of the same location (the paper's section 4):
// where in the log the trajectory runs, the measured criterion over those runs (W_j by the trapezoid
// rule on the log's own sample times, summed over the runs and divided by their number), and how far
// the torques are from the simulated ones.
//
// Runs are found by the TCP's linear and angular speed, computed from the log's q and q' through the
// robot's kinematics: those do not depend on where the base stands, so a log of another location still
// lines up (and is flagged by its joint positions), while a log of another path does not. Each run's
// time shift is then refined to a fraction of a sample on the joint positions where they match.

#include <limits>
#include <string>
#include <vector>

#include "measure/rtde_log.hpp"
#include "robot/robot_model.hpp"
#include "search/wear.hpp"

namespace wearplace {

// One location's simulation along one trajectory, at the search's kinematic samples.
struct SimulatedMotion {
  std::vector<double> t;             // s from 0 to the duration
  std::vector<VectorX> q, qd, tau;
  WearMetrics wear;                  // ff_sim: the search's own evaluation of the location
};

struct CompareOptions {
  int repetitions = 0;  // runs the log must hold (the best matches); 0: every run found
  double window_from = -std::numeric_limits<double>::infinity();  // s of the log's clock
  double window_to = std::numeric_limits<double>::infinity();
  // a stretch of the log is a run when the RMS difference of its TCP speeds from the simulation's is at
  // most this share of the peak (linear, and angular: each on its own scale)
  double match_limit = 0.25;
  double location_limit = 0.03;  // rad RMS of the joint positions: a log of this location
};

struct MeasuredRun {
  double start = 0.0, end = 0.0;  // s of the log's clock; start - 0 is the run's time shift
  double speed_mismatch = 0.0;    // RMS TCP speed difference over the peak speed
  double q_rms = 0.0;             // rad, joint positions against the simulation's (angles wrapped)
  int samples = 0;                // log samples inside the run
  WearMetrics wear;               // of this run alone
};

struct Comparison {
  std::vector<MeasuredRun> runs;  // in time order
  WearMetrics real;               // W_j of the runs summed and divided by their number; w, A, sigma, ff
  VectorX rms_tau_error;          // N m per joint: measured - simulated over every run's samples
  VectorX rms_omega_error;        // rad/s per joint
  double q_rms = 0.0;             // rad over every run
  bool same_location = true;      // q_rms within CompareOptions::location_limit
  double log_step = 0.0;          // s, the median
  int gaps = 0;                   // steps over 1.5 times the median (dropped samples)
  double largest_gap = 0.0;       // s
  std::vector<std::string> warnings;
  // the first run at the log's samples in the simulation's time, for the report's torque plots
  std::vector<double> t;
  std::vector<VectorX> tau_sim, tau_real;
};

// `what` names the trajectory in messages. InputError when the log is shorter than the trajectory (or
// its window), or holds no stretch that follows the trajectory (another path), or fewer runs than
// `repetitions`.
Comparison compare_with_log(const RobotModel& model, const Pose& X_TipTcp, const SimulatedMotion& sim, const RtdeLog& log,
                            const VectorX& tau_max, const VectorX& omega_max, const CompareOptions& options, const std::string& what);

// Spearman's rank correlation of two equally long lists (average ranks for ties); NaN below 2 items or
// when one list is constant.
double rank_correlation(const std::vector<double>& a, const std::vector<double>& b);

}  // namespace wearplace
