// Spec: hexarotor.md "Numerics", "Tests a user would trust" and "Figures the reference model
// gives"; every closed-loop case prints its figures for comparison with that table.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>

#include "sacher/control/tracking.h"
#include "sacher/core/csv.h"
#include "sacher/core/files.h"
#include "uav_paths.h"

namespace sacher::control {
namespace {

using testing::kPi;

void print_figures(const char* name, const TrackingResult& r) {
  const TrackingMetrics& m = r.metrics;
  std::printf(
      "[figures] %-34s RMS %.4g mm, max %.4g mm (%.4g mm after %g s), yaw %.3g deg, "
      "saturated %.2f %%, tilt %.3g deg, %.2f ms\n          verdict: %s\n",
      name, m.rms_position_error * 1e3, m.max_position_error * 1e3,
      m.max_position_error_after_settle * 1e3, r.config.settle_time, m.max_yaw_error_deg,
      100.0 * m.saturated_fraction, m.max_tilt_deg, m.wall_time_s * 1e3,
      r.feasibility.message.c_str());
}

bool rows_finite(const TrackingResult& r) {
  for (const TrackingRow& row : r.rows) {
    for (double v : {row.t, row.x, row.y, row.z, row.psi, row.ex, row.ey, row.ez, row.epsi})
      if (!std::isfinite(v)) return false;
    for (double w : row.omega)
      if (!std::isfinite(w)) return false;
  }
  return !r.rows.empty();
}

TrackingConfig level_body() {
  TrackingConfig cfg;
  cfg.tilt.enabled = false;  // the plain law of hexarotor.md: phi_d = theta_d = 0
  return cfg;
}

TrackingConfig mismatch(bool robust) {
  TrackingConfig cfg;
  cfg.mismatch.mass_scale = 1.1;
  cfg.mismatch.inertia_scale = 1.1;
  cfg.mismatch.rotor_lag = 0.025;
  cfg.mismatch.drag = 0.1;
  cfg.robust = robust;
  return cfg;
}

void expect_ideal(const TrackingResult& r) {
  EXPECT_LT(r.metrics.rms_position_error, 1e-3);
  EXPECT_LT(r.metrics.max_position_error, 5e-3);
  EXPECT_LT(r.metrics.max_yaw_error_deg, 0.1);
  EXPECT_EQ(r.metrics.saturated_steps, 0);
  EXPECT_EQ(r.metrics.steps, 20000);
  EXPECT_TRUE(r.feasibility.feasible) << r.feasibility.message;
  EXPECT_FALSE(r.feasibility.needs_tilt);
  EXPECT_EQ(r.metrics.max_tilt_deg, 0.0);
}

TEST(Tracking, IdealSTurnStartedOnTheReferenceIsTrackedToMillimetres) {
  const TrackingResult r = track_path(testing::s_turn_path(), TrackingConfig{});
  print_figures("ideal S-turn", r);
  expect_ideal(r);
}

TEST(Tracking, IdealRandomTauPathStartedOnTheReferenceIsTrackedToMillimetres) {
  for (uint64_t seed : {1u, 2u, 3u}) {
    const TrackingResult r = track_path(testing::random_tau_path(seed), TrackingConfig{});
    print_figures(("ideal random tau, seed " + std::to_string(seed)).c_str(), r);
    expect_ideal(r);
  }
}

TEST(Tracking, StartAtRestSettlesWithinFiveSeconds) {
  for (const bool tilt : {false, true}) {
    TrackingConfig cfg;
    cfg.tilt.enabled = tilt;
    cfg.start = StartMode::kAtRest;
    const TrackingResult r = track_path(testing::s_turn_path(), cfg);
    print_figures(tilt ? "S-turn at rest, tilting" : "S-turn at rest, level body", r);
    EXPECT_LT(r.metrics.max_position_error, 1.0);
    EXPECT_LT(r.metrics.max_position_error_after_settle, 5e-3);
    EXPECT_GT(r.metrics.saturated_steps, 0);  // the transient saturates the rotors
    EXPECT_TRUE(r.feasibility.feasible) << r.feasibility.message;
  }
}

TEST(Tracking, ReferenceTableAtRestRowIsWhatPlainClampingGives) {
  // The reference model's at-rest row (123 mm RMS, 632 mm max, 1.8 deg, 4 %) is reproduced by
  // clamping each rotor without protecting the torques; shrink_sideways keeps the torques (yaw
  // stays exact) at the price of a larger position transient.
  TrackingConfig cfg = level_body();
  cfg.start = StartMode::kAtRest;
  cfg.saturation = SaturationMode::kClamp;
  const TrackingResult r = track_path(testing::s_turn_path(), cfg);
  print_figures("S-turn at rest, level, clamp", r);
  EXPECT_NEAR(r.metrics.rms_position_error, 0.123, 0.002);
  EXPECT_NEAR(r.metrics.max_position_error, 0.632, 0.002);
  EXPECT_NEAR(r.metrics.max_yaw_error_deg, 1.8, 0.1);
  EXPECT_NEAR(r.metrics.saturated_fraction, 0.04, 0.002);
}

TEST(Tracking, MismatchWithThePlainLawSagsAsPredicted) {
  // +10 % m and J, 25 ms rotor lag, drag 0.1 N s/m, ki = 0: the steady z error of the plain law
  // is -(dm g + c_d v_z) / (m (1 + k1 k2)) with v_z = -0.5 m/s.
  const TrackingResult r = track_path(testing::s_turn_path(), mismatch(false));
  print_figures("mismatch, plain gains", r);
  const double dm = 0.15, m = 1.5, g = 9.81, c = 0.1, vz = -0.5, k1k2 = 9.0;
  const double predicted = -(dm * g + c * vz) / (m * (1.0 + k1k2));
  double sum = 0.0;
  int count = 0;
  for (const TrackingRow& row : r.rows)
    if (row.t >= 5.0) {
      sum += row.ez;
      ++count;
    }
  EXPECT_NEAR(sum / count, predicted, 0.01 * std::abs(predicted));
  EXPECT_NEAR(r.metrics.max_position_error, 0.096, 0.002);
  EXPECT_EQ(r.metrics.saturated_steps, 0);
}

TEST(Tracking, MismatchWithRobustGainsStaysWithinTwoCentimetres) {
  const TrackingResult r = track_path(testing::s_turn_path(), mismatch(true));
  print_figures("mismatch, robust gains", r);
  EXPECT_LT(r.metrics.rms_position_error, 0.02);
  EXPECT_LT(r.metrics.max_position_error_after_settle, 0.02);
  EXPECT_EQ(r.metrics.saturated_steps, 0);
  EXPECT_TRUE(r.feasibility.feasible) << r.feasibility.message;
}

TEST(Tracking, HeadingWindingThroughPiTracksLikeTheSamePathShiftedByTwoPi) {
  // GIVEN a path whose heading crosses +-pi three times, given wrapped into (-pi, pi]
  std::vector<PathSample> wrapped = testing::circle_path(0.5, 20);
  ASSERT_GT(wrapped.back().psi, 5.0 * kPi);
  std::vector<PathSample> shifted = wrapped;
  for (PathSample& s : wrapped) s.psi = std::atan2(std::sin(s.psi), std::cos(s.psi));
  for (PathSample& s : shifted) s.psi += 2.0 * kPi;
  const TrackingResult a = track_path(wrapped, TrackingConfig{});
  const TrackingResult b = track_path(shifted, TrackingConfig{});
  print_figures("heading through +-pi, wrapped", a);
  print_figures("same path, psi + 2 pi", b);
  // THEN both fly the same: same errors, and small ones.
  EXPECT_NEAR(a.metrics.rms_position_error, b.metrics.rms_position_error, 1e-9);
  EXPECT_NEAR(a.metrics.max_position_error, b.metrics.max_position_error, 1e-9);
  EXPECT_NEAR(a.metrics.max_yaw_error_deg, b.metrics.max_yaw_error_deg, 1e-6);
  EXPECT_EQ(a.metrics.saturated_steps, b.metrics.saturated_steps);
  ASSERT_EQ(a.rows.size(), b.rows.size());
  for (size_t i = 0; i < a.rows.size(); ++i) {
    EXPECT_NEAR(a.rows[i].epsi, b.rows[i].epsi, 1e-8) << "row " << i;
    EXPECT_NEAR(a.rows[i].psi + 2.0 * kPi, b.rows[i].psi, 1e-8) << "row " << i;
  }
  EXPECT_LT(a.metrics.max_position_error, 5e-3);
  EXPECT_LT(a.metrics.max_yaw_error_deg, 0.1);
}

TEST(Tracking, TooAggressiveTurnIsTrackedByTiltingTheBody) {
  // GIVEN a 2.5 rad/s turn at 2 m/s: 5 m/s^2 sideways, the level body gives 2.83 m/s^2
  const std::vector<PathSample> path = testing::circle_path(2.5, 10);
  const TrackingResult r = track_path(path, TrackingConfig{});
  print_figures("2.5 rad/s turn, tilting", r);
  // THEN the verdict names the need, the body tilts and the path is followed
  EXPECT_TRUE(r.feasibility.needs_tilt);
  EXPECT_TRUE(r.feasibility.feasible) << r.feasibility.message;
  EXPECT_GT(r.feasibility.needed_side_accel, 5.0);
  EXPECT_NEAR(r.feasibility.available_side_accel, 2.83, 0.05);
  EXPECT_GT(r.metrics.max_tilt_deg, 10.0);
  EXPECT_LT(r.metrics.max_position_error, 0.02);
  EXPECT_LT(r.metrics.max_yaw_error_deg, 0.1);
  EXPECT_TRUE(rows_finite(r));
  EXPECT_NE(r.feasibility.message.find("feasible by tilting"), std::string::npos);
}

TEST(Tracking, TooAggressiveTurnWithALevelBodyIsReportedInfeasible) {
  const std::vector<PathSample> path = testing::circle_path(2.5, 10);
  const TrackingResult r = track_path(path, level_body());
  print_figures("2.5 rad/s turn, level body", r);
  EXPECT_FALSE(r.feasibility.feasible);
  EXPECT_TRUE(r.feasibility.needs_tilt);
  EXPECT_FALSE(r.feasibility.diverged);
  const std::string& msg = r.feasibility.message;
  EXPECT_NE(msg.find("infeasible for this vehicle with a level body"), std::string::npos) << msg;
  EXPECT_NE(msg.find("m/s^2 sideways at t = "), std::string::npos) << msg;
  EXPECT_NE(msg.find("the level body gives 2.8"), std::string::npos) << msg;
  EXPECT_TRUE(rows_finite(r));
  EXPECT_GT(r.metrics.saturated_fraction, 0.5);
}

TEST(Tracking, TurnBeyondTheTiltLimitIsReportedInfeasible) {
  // 5 rad/s at 2 m/s: 10 m/s^2 sideways needs about 45 deg of lean, beyond the 35 deg limit.
  const TrackingResult r = track_path(testing::circle_path(2.5, 20), TrackingConfig{});
  print_figures("5 rad/s turn, tilting", r);
  EXPECT_FALSE(r.feasibility.feasible);
  EXPECT_GT(r.feasibility.needed_tilt_deg, 35.0);
  EXPECT_NE(r.feasibility.message.find("tracking.tilt.max_angle_deg = 35"), std::string::npos)
      << r.feasibility.message;
  EXPECT_LE(r.metrics.max_tilt_deg, 35.0 + 1.0);
  EXPECT_TRUE(rows_finite(r));
}

TEST(Tracking, DivergingFlightIsStoppedAndReported) {
  // GIVEN a path that jumps 80 m sideways within one 0.1 s sample
  std::vector<PathSample> path = testing::s_turn_path();
  for (size_t k = 100; k < path.size(); ++k) path[k].y += 80.0;
  const TrackingResult r = track_path(path, TrackingConfig{});
  print_figures("80 m jump", r);
  EXPECT_TRUE(r.feasibility.diverged);
  EXPECT_FALSE(r.feasibility.feasible);
  EXPECT_NE(r.feasibility.message.find("tracking diverged at t = "), std::string::npos)
      << r.feasibility.message;
  EXPECT_LT(r.metrics.flown_time, 20.0);
  EXPECT_LE(r.metrics.max_position_error, r.config.divergence_error);
  EXPECT_TRUE(rows_finite(r));
}

TEST(Tracking, WritesTheCsvAndMarkdownFiles) {
  const std::string dir = std::string(SACHER_BINARY_DIR) + "/test_control_files";
  core::make_dirs(dir);
  const TrackingResult r = track_path(testing::s_turn_path(), TrackingConfig{});
  write_tracking_csv(dir + "/tracking.csv", r);
  write_tracking_md(dir + "/tracking.md", r);
  const core::CsvTable table = core::read_csv(dir + "/tracking.csv");
  const std::vector<std::string> columns = {
      "t",       "x_ref",   "y_ref",   "z_ref",   "psi_ref", "x",        "y",
      "z",       "psi",     "ex",      "ey",      "ez",      "epsi",     "omega_1",
      "omega_2", "omega_3", "omega_4", "omega_5", "omega_6", "saturated"};
  EXPECT_EQ(table.columns, columns);
  ASSERT_EQ(table.rows.size(), 2001u);  // every 10 ms over 20 s, both ends
  ASSERT_EQ(r.rows.size(), 2001u);
  EXPECT_DOUBLE_EQ(table.rows[1000][0], 10.0);
  EXPECT_NEAR(table.rows[1000][table.column("x")], r.rows[1000].x, 1e-9 * std::abs(r.rows[1000].x));
  EXPECT_NEAR(table.rows[1000][table.column("omega_3")], r.rows[1000].omega[2], 1e-6);
  EXPECT_EQ(table.rows[1000][table.column("saturated")], 0.0);
  const std::string md = core::read_file(dir + "/tracking.md");
  EXPECT_NE(md.find("**Verdict:** feasible"), std::string::npos);
  EXPECT_NE(md.find("| RMS position error |"), std::string::npos);
  // The file is what the path and the config make it (regenerated docs repeat it): no timings.
  EXPECT_EQ(md.find("wall time"), std::string::npos) << md;
}

TEST(Tracking, LogIntervalSetsTheRowCount) {
  TrackingConfig cfg;
  cfg.log_interval = 0.05;
  cfg.hold_time = 1.0;
  const TrackingResult r = track_path(testing::s_turn_path(), cfg);
  EXPECT_EQ(r.rows.size(), 421u);  // 21 s every 50 ms, both ends
  EXPECT_NEAR(r.rows.back().t, 21.0, 1e-9);
  EXPECT_EQ(r.rows.back().x_ref, r.rows[400].x_ref);  // held after the last sample
}

TEST(Tracking, TwentySecondFlightIsTwentyThousandStepsAndRecordsItsWallTime) {
  // Speed is the benchmark's business (bench/); this pins the work a flight does.
  const TrackingResult r = track_path(testing::s_turn_path(), TrackingConfig{});
  EXPECT_EQ(r.metrics.steps, 20000);
  EXPECT_GT(r.metrics.wall_time_s, 0.0);
  std::printf("[figures] 20 s flight (20000 RK4 steps at 1 kHz): %.2f ms\n",
              r.metrics.wall_time_s * 1e3);
}

}  // namespace
}  // namespace sacher::control
