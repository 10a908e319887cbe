// Spec: hexarotor.md "Vehicle" and "Allocation with saturation".
#include <gtest/gtest.h>

#include <cmath>

#include "sacher/control/multirotor.h"
#include "sacher/core/check.h"

namespace sacher::control {
namespace {

constexpr double kPi = 3.14159265358979323846;

// hexarotor.md: "For the defaults, A * 1e6 is".
const double kTable[6][6] = {
    {0., -3.7016, 3.7016, 0., -3.7016, 3.7016},
    {-4.2743, 2.1371, 2.1371, -4.2743, 2.1371, 2.1371},
    {7.4033, 7.4033, 7.4033, 7.4033, 7.4033, 7.4033},
    {0., 1.3192, 1.3192, 0., -1.3192, -1.3192},
    {-1.5233, -0.7617, 0.7617, 1.5233, 0.7617, -0.7617},
    {-1.0374, 1.0374, -1.0374, 1.0374, -1.0374, 1.0374},
};

TEST(Multirotor, AllocationMatrixMatchesTheSpecTableToItsPrintedPrecision) {
  // GIVEN the default tilted hexarotor WHEN A * 1e6 is rounded to 4 decimals THEN it is the table.
  const MultirotorModel model;
  const AllocationMatrix& A = model.allocation_matrix();
  ASSERT_EQ(A.cols(), 6);
  for (int r = 0; r < 6; ++r)
    for (int c = 0; c < 6; ++c) {
      // The table rounds half away from zero; 2.13714... and 2.13715... both print as 2.1371.
      EXPECT_NEAR(A(r, c) * 1e6, kTable[r][c], 0.5e-4 + 1e-9) << "row " << r << " col " << c;
    }
}

TEST(Multirotor, AllocationMatrixEqualsTheClosedFormColumns) {
  // Column i = k_f [sin g sin a_i, -cos g sin a_i, cos a, L sin g cos a - s k_m' sin g sin a_i,
  // -L cos g cos a + s k_m' cos g sin a_i, -L sin a_i - s k_m' cos a], with a_i = s_i a,
  // s_i = (-1)^(i-1), g = (i-1) pi/3, k_m' = k_m / k_f (r_i x z_i written out for beta = 0).
  const VehicleParams p;
  const MultirotorModel model(p);
  const double a = p.cant_deg * kPi / 180.0, kf = p.k_f, km = p.k_m_ratio, L = p.arm_length;
  const AllocationMatrix& A = model.allocation_matrix();
  for (int i = 0; i < 6; ++i) {
    const double g = i * kPi / 3.0, s = (i % 2 == 0) ? 1.0 : -1.0;
    const double sa = s * std::sin(a), ca = std::cos(a);
    const double column[6] = {kf * std::sin(g) * sa,
                              -kf * std::cos(g) * sa,
                              kf * ca,
                              kf * (L * std::sin(g) * ca - s * km * std::sin(g) * sa),
                              kf * (-L * std::cos(g) * ca + s * km * std::cos(g) * sa),
                              kf * (-L * sa - s * km * ca)};
    for (int r = 0; r < 6; ++r)
      EXPECT_NEAR(A(r, i), column[r], 1e-9 * 7.4033e-6) << "row " << r << " col " << i;
  }
  // Two entries pinned to all digits: k_f cos 30 deg and the yaw entry of rotor 1.
  EXPECT_NEAR(A(2, 0), 7.403287446283577e-06, 1e-9 * 7.4e-6);
  EXPECT_NEAR(A(5, 0), -1.0374249491405372e-06, 1e-9 * 1.04e-6);
}

TEST(Multirotor, ConditionNumberIsAbout7_14) {
  const MultirotorModel model;
  EXPECT_NEAR(model.condition_number(), 7.14, 0.005);
}

TEST(Multirotor, HoverGivesSixEqualSpeedsOf575_6AndZeroTorque) {
  const VehicleParams p;
  const MultirotorModel model(p);
  Wrench hover = Wrench::Zero();
  hover(2) = p.mass * p.gravity;
  AllocationWorkspace ws;
  model.allocate(hover, ws);
  EXPECT_FALSE(ws.saturated);
  const double expected = std::sqrt(p.mass * p.gravity / (6.0 * p.k_f * std::cos(kPi / 6.0)));
  EXPECT_NEAR(expected, 575.6, 0.05);
  for (int i = 0; i < 6; ++i) EXPECT_NEAR(ws.omega(i), expected, 1e-9 * expected) << "rotor " << i;
  const Wrench produced = model.wrench(ws.u);
  EXPECT_NEAR(produced(2), p.mass * p.gravity, 1e-9);
  for (int r : {0, 1, 3, 4, 5}) EXPECT_NEAR(produced(r), 0.0, 1e-12) << "row " << r;
}

TEST(Multirotor, WorstSidewaysAccelerationAtHoverMatchesTheSpec) {
  // hexarotor.md: 1.19 m/s^2 at 13.6 deg, 1.79 at 20 deg, 2.83 at 30 deg.
  for (const auto& [cant, accel] : {std::pair{13.6, 1.19}, {20.0, 1.79}, {30.0, 2.83}}) {
    VehicleParams p;
    p.cant_deg = cant;
    const MultirotorModel model(p);
    EXPECT_NEAR(model.worst_side_force_capacity(p.mass * p.gravity, 3600) / p.mass, accel, 0.005)
        << "cant " << cant;
  }
}

TEST(Multirotor, SaturatedWrenchShrinksSidewaysForceKeepsVerticalForceAndTorques) {
  // GIVEN a sideways request far beyond the level capacity (10 N vs ~4.2 N)
  const MultirotorModel model;
  Wrench request;
  request << 9.0, -4.0, 15.0, 0.02, -0.03, 0.01;
  AllocationWorkspace ws;
  model.allocate(request, ws);
  // THEN it saturates, every rotor command is feasible, F_Bz and tau_B are kept exactly and the
  // sideways force keeps its direction with the factor side_scale.
  EXPECT_TRUE(ws.saturated);
  EXPECT_GT(ws.side_scale, 0.0);
  EXPECT_LT(ws.side_scale, 1.0);
  EXPECT_GE(ws.u.minCoeff(), 0.0);
  EXPECT_LE(ws.u.maxCoeff(), model.u_max());
  const Wrench produced = model.wrench(ws.u);
  for (int r = 2; r < 6; ++r) EXPECT_NEAR(produced(r), request(r), 1e-9 * 15.0) << "row " << r;
  EXPECT_NEAR(produced(0), ws.side_scale * request(0), 1e-9 * 15.0);
  EXPECT_NEAR(produced(1), ws.side_scale * request(1), 1e-9 * 15.0);
  // AND the factor is the largest feasible one: bisection on it gives the same value.
  auto feasible = [&](double s) {
    Wrench w = request;
    w(0) *= s;
    w(1) *= s;
    const Eigen::VectorXd u = model.allocation_inverse() * w;
    return u.minCoeff() >= 0.0 && u.maxCoeff() <= model.u_max();
  };
  double lo = 0.0, hi = 1.0;
  ASSERT_TRUE(feasible(lo));
  for (int it = 0; it < 60; ++it) (feasible(0.5 * (lo + hi)) ? lo : hi) = 0.5 * (lo + hi);
  EXPECT_NEAR(ws.side_scale, lo, 1e-12);
  EXPECT_EQ(ws.calls, 1);
  EXPECT_EQ(ws.saturated_calls, 1);
}

TEST(Multirotor, FeasibleWrenchIsAllocatedExactlyAndCountedUnsaturated) {
  const MultirotorModel model;
  Wrench request;
  request << 1.0, -0.5, 16.0, 0.05, -0.04, 0.02;
  AllocationWorkspace ws;
  model.allocate(request, ws);
  model.allocate(request, ws);
  EXPECT_FALSE(ws.saturated);
  EXPECT_EQ(ws.side_scale, 1.0);
  EXPECT_EQ(ws.calls, 2);
  EXPECT_EQ(ws.saturated_calls, 0);
  const Wrench produced = model.wrench(ws.u);
  for (int r = 0; r < 6; ++r) EXPECT_NEAR(produced(r), request(r), 1e-9 * 16.0);
  for (int i = 0; i < 6; ++i) EXPECT_NEAR(ws.omega(i) * ws.omega(i), ws.u(i), 1e-9 * ws.u(i));
}

TEST(Multirotor, ClampModeClampsEachRotorAlone) {
  const MultirotorModel model;
  Wrench request;
  request << 9.0, -4.0, 15.0, 0.02, -0.03, 0.01;
  AllocationWorkspace ws;
  model.allocate(request, ws, SaturationMode::kClamp);
  EXPECT_TRUE(ws.saturated);
  const Eigen::VectorXd raw = model.allocation_inverse() * request;
  for (int i = 0; i < 6; ++i)
    EXPECT_DOUBLE_EQ(ws.u(i), std::clamp(raw(i), 0.0, model.u_max())) << "rotor " << i;
}

TEST(Multirotor, SidewaysCapacityIsExactlyTheBoundary) {
  // GIVEN a direction and a vertical force WHEN the capacity is requested THEN it allocates
  // without saturation and 0.1 % more saturates.
  const VehicleParams p;
  const MultirotorModel model(p);
  const Eigen::Vector2d direction(std::cos(0.7), std::sin(0.7));
  const double capacity = model.side_force_capacity(direction, p.mass * p.gravity);
  ASSERT_GT(capacity, 0.0);
  for (const auto& [scale, saturates] : {std::pair{0.999, false}, {1.001, true}}) {
    Wrench w = Wrench::Zero();
    w.head<2>() = scale * capacity * direction;
    w(2) = p.mass * p.gravity;
    AllocationWorkspace ws;
    model.allocate(w, ws);
    EXPECT_EQ(ws.saturated, saturates) << "scale " << scale;
  }
}

TEST(Multirotor, EightRotorStarHasAFullRankRightInverse) {
  VehicleParams p;
  p.rotors = 8;
  const MultirotorModel model(p);
  EXPECT_EQ(model.rotor_count(), 8);
  const Eigen::Matrix<double, 6, 6> product =
      model.allocation_matrix() * model.allocation_inverse();
  EXPECT_LT((product - Eigen::Matrix<double, 6, 6>::Identity()).cwiseAbs().maxCoeff(), 1e-9);
}

TEST(Multirotor, UntiltedHexarotorIsRejectedAsNotFullyActuated) {
  VehicleParams p;
  p.cant_deg = 0.0;  // all thrust along body z: no sideways force, rank 4
  try {
    const MultirotorModel model(p);
    FAIL() << "expected an error";
  } catch (const core::Error& e) {
    EXPECT_NE(std::string(e.what()).find("rank < 6"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace sacher::control
