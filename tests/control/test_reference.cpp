// Spec: hexarotor.md "References from the 10 Hz path".
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "sacher/control/reference.h"
#include "sacher/core/check.h"
#include "uav_paths.h"

namespace sacher::control {
namespace {

using testing::kPi;

TEST(Reference, SplinePassesThroughEverySample) {
  const std::vector<PathSample> path = testing::s_turn_path();
  const PathReference ref(path);
  for (const PathSample& s : path) {
    const TrackingReference r = ref.at(s.t);
    EXPECT_NEAR(r.p_d(0), s.x, 1e-12);
    EXPECT_NEAR(r.p_d(1), s.y, 1e-12);
    EXPECT_NEAR(r.p_d(2), s.z, 1e-12);
    EXPECT_NEAR(r.eta_d(2), s.psi, 1e-12);
  }
}

TEST(Reference, SplineIsC2AtInteriorKnots) {
  std::vector<double> t, y;
  for (int k = 0; k <= 20; ++k) {
    t.push_back(0.1 * k + 0.02 * std::sin(k));  // uneven knots
    y.push_back(std::cos(0.7 * k) + 0.1 * k * k);
  }
  const CubicSpline spline(t, y, 0.3, -0.2);
  const double eps = 1e-9;
  for (size_t k = 1; k + 1 < t.size(); ++k) {
    const SplineValue left = spline.evaluate(t[k] - eps), right = spline.evaluate(t[k] + eps);
    EXPECT_NEAR(left.value, right.value, 1e-7) << "knot " << k;
    EXPECT_NEAR(left.rate, right.rate, 1e-6) << "knot " << k;
    EXPECT_NEAR(left.acceleration, right.acceleration, 1e-4) << "knot " << k;
  }
  EXPECT_NEAR(spline.evaluate(t.front()).rate, 0.3, 1e-12);
  EXPECT_NEAR(spline.evaluate(t.back()).rate, -0.2, 1e-12);
}

TEST(Reference, ClampedSplineReproducesACubicGivenItsEndSlopes) {
  auto f = [](double x) { return 2.0 - x + 0.5 * x * x - 0.3 * x * x * x; };
  auto df = [](double x) { return -1.0 + x - 0.9 * x * x; };
  auto ddf = [](double x) { return 1.0 - 1.8 * x; };
  std::vector<double> t, y;
  for (int k = 0; k <= 7; ++k) {
    t.push_back(0.4 * k);
    y.push_back(f(0.4 * k));
  }
  const CubicSpline spline(t, y, df(0.0), df(2.8));
  for (double x = 0.0; x <= 2.8; x += 0.05) {
    const SplineValue v = spline.evaluate(x);
    EXPECT_NEAR(v.value, f(x), 1e-12);
    EXPECT_NEAR(v.rate, df(x), 1e-11);
    EXPECT_NEAR(v.acceleration, ddf(x), 1e-10);
  }
}

TEST(Reference, EndSlopesAreTheFirstAndLastChords) {
  // For eq. (7) the first chord is the exact start velocity v1 [cos psi0, sin psi0], -v2.
  const std::vector<PathSample> path = testing::s_turn_path();
  const PathReference ref(path);
  const TrackingReference start = ref.at(path.front().t);
  EXPECT_NEAR(start.v_d(0), 2.0 * std::cos(path[0].psi), 1e-12);
  EXPECT_NEAR(start.v_d(1), 2.0 * std::sin(path[0].psi), 1e-12);
  EXPECT_NEAR(start.v_d(2), -0.5, 1e-12);
  const size_t n = path.size() - 1;
  const TrackingReference end = ref.at(path.back().t);
  const double h = path[n].t - path[n - 1].t;
  EXPECT_NEAR(end.v_d(0), (path[n].x - path[n - 1].x) / h, 1e-12);
  EXPECT_NEAR(end.v_d(1), (path[n].y - path[n - 1].y) / h, 1e-12);
  EXPECT_NEAR(end.eta_d_dot(2), (path[n].psi - path[n - 1].psi) / h, 1e-12);
}

TEST(Reference, IsHeldAfterTheEnd) {
  const std::vector<PathSample> path = testing::s_turn_path();
  const PathReference ref(path);
  const TrackingReference after = ref.at(path.back().t + 3.0);
  EXPECT_DOUBLE_EQ(after.p_d(0), path.back().x);
  EXPECT_DOUBLE_EQ(after.p_d(1), path.back().y);
  EXPECT_DOUBLE_EQ(after.p_d(2), path.back().z);
  // The heading is unwrapped sample to sample (core::wrap_angle of each difference): equal up
  // to the rounding of those differences.
  EXPECT_NEAR(after.eta_d(2), path.back().psi, 1e-12);
  EXPECT_EQ(after.v_d.norm() + after.a_d.norm() + after.eta_d_dot.norm() + after.eta_d_ddot.norm(),
            0.0);
}

TEST(Reference, WrappedHeadingsGiveTheSameReferenceAsUnwrappedOnes) {
  // GIVEN a path turning through +-pi three times, once as eq. (7) writes psi and once wrapped
  const std::vector<PathSample> unwrapped = testing::circle_path(0.5, 20);
  ASSERT_GT(unwrapped.back().psi, 5.0 * kPi);  // crosses +-pi at pi, 3 pi and 5 pi
  std::vector<PathSample> wrapped = unwrapped;
  for (PathSample& s : wrapped) s.psi = std::atan2(std::sin(s.psi), std::cos(s.psi));
  const PathReference a(unwrapped), b(wrapped);
  // THEN the references agree everywhere, heading included
  for (double t = 0.0; t <= 20.0; t += 0.013) {
    const TrackingReference ra = a.at(t), rb = b.at(t);
    EXPECT_NEAR(ra.eta_d(2), rb.eta_d(2), 1e-9) << "t " << t;
    EXPECT_NEAR(ra.eta_d_dot(2), rb.eta_d_dot(2), 1e-9) << "t " << t;
    EXPECT_NEAR(ra.eta_d_ddot(2), rb.eta_d_ddot(2), 1e-7) << "t " << t;
  }
  const std::vector<double> psi = unwrap_angles({3.0, -3.0, -2.5, 3.1});
  EXPECT_NEAR(psi[1], 2.0 * kPi - 3.0, 1e-12);
  EXPECT_NEAR(psi[2], 2.0 * kPi - 2.5, 1e-12);
  EXPECT_NEAR(psi[3], 3.1, 1e-12);  // turned back by 0.68 rad, not on by 5.6
}

void expect_path_error(const std::vector<PathSample>& path, const std::string& words) {
  try {
    const PathReference ref(path);
    FAIL() << "expected an error containing '" << words << "'";
  } catch (const core::Error& e) {
    EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
  }
}

TEST(Reference, RejectsShortUnorderedOrNonFinitePaths) {
  expect_path_error({{0.0, 0, 0, 10, 0}}, "at least 2 samples, got 1");
  expect_path_error({{0.0, 0, 0, 10, 0}, {0.0, 1, 0, 10, 0}}, "increase strictly");
  expect_path_error({{0.0, 0, 0, 10, 0}, {0.1, std::numeric_limits<double>::quiet_NaN(), 0, 10, 0}},
                    "path sample 1 is not finite");
}

}  // namespace
}  // namespace sacher::control
