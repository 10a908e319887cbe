// Spec: hexarotor.md "Control law" and "Golden values".
#include <gtest/gtest.h>

#include <cmath>

#include "sacher/control/backstepping.h"
#include "sacher/control/multirotor.h"
#include "sacher/envs/uav_env.h"

namespace sacher::control {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;

BacksteppingController default_controller(const BacksteppingGains& gains = {}) {
  const VehicleParams p;
  return BacksteppingController(p.mass, MultirotorModel(p).inertia(), p.gravity, gains);
}

TEST(Backstepping, GoldenWrenchAndRotorSpeeds) {
  // GIVEN the golden state and reference of hexarotor.md, default vehicle and gains, ki = 0
  RigidBodyState state;
  state.p_WB = {0.02, -0.01, 9.99};
  state.v_WB = {1.40, 1.43, -0.5};
  state.q_WB = Eigen::Quaterniond(rotation_from_euler_zyx({1 * kDeg, -1 * kDeg, 46 * kDeg}));
  state.w_WB_B = {0.01, -0.01, 0.2};
  TrackingReference ref;
  ref.p_d = {0.0, 0.0, 10.0};
  ref.v_d = {std::sqrt(2.0), std::sqrt(2.0), -0.5};
  ref.a_d = {-0.3, 0.3, 0.0};
  ref.eta_d = {0.0, 0.0, kPi / 4};
  ref.eta_d_dot = {0.0, 0.0, 0.2};
  ref.eta_d_ddot = {0.0, 0.0, 0.1};
  // WHEN the law and the allocation run
  const ControlOutput out = default_controller().update(state, ref);
  const MultirotorModel model;
  AllocationWorkspace ws;
  model.allocate(out.wrench_B, ws);
  // THEN the wrench and the rotor speeds are the golden ones to 1e-6 relative.
  const double wrench[6] = {0.156715585,  1.02489001,  14.848903639,
                            -0.043741933, 0.061024633, -0.103128711};
  for (int i = 0; i < 6; ++i)
    EXPECT_NEAR(out.wrench_B(i), wrench[i], 1e-6 * std::abs(wrench[i])) << "component " << i;
  const double omega[6] = {507.5176, 576.3084, 632.2889, 501.1436, 628.6489, 608.1762};
  EXPECT_FALSE(ws.saturated);
  // The speeds are printed to 4 decimals: 1e-6 relative is below that for these magnitudes.
  for (int i = 0; i < 6; ++i)
    EXPECT_NEAR(ws.omega(i), omega[i], std::max(1e-6 * omega[i], 0.5e-4)) << "rotor " << i;
}

TEST(Backstepping, WrapAngleMapsIntoMinusPiInclusivePiExclusiveAsTheEnv) {
  // core/angles.h: one convention for the env and the controller, [-pi, pi).
  EXPECT_DOUBLE_EQ(wrap_angle(kPi), -kPi);
  EXPECT_DOUBLE_EQ(wrap_angle(-kPi), -kPi);
  EXPECT_NEAR(wrap_angle(1.5 * kPi), -0.5 * kPi, 1e-15);
  EXPECT_NEAR(wrap_angle(-7.0), -7.0 + 2.0 * kPi, 1e-15);
  EXPECT_NEAR(wrap_angle(40.0 * kPi + 0.3), 0.3, 1e-12);
  EXPECT_NEAR(wrap_angle(0.25), 0.25, 1e-15);
  EXPECT_EQ(&wrap_angle, &sacher::envs::wrap_angle);  // the same function
}

TEST(Backstepping, EulerZyxRoundTrip) {
  const Eigen::Vector3d eta(0.3, -0.4, 2.9);
  const Eigen::Matrix3d R = rotation_from_euler_zyx(eta);
  EXPECT_LT((euler_zyx_from_rotation(R) - eta).cwiseAbs().maxCoeff(), 1e-12);
  // R_WB = Rz(psi) Ry(theta) Rx(phi): the body x-axis has heading psi and pitch -theta.
  EXPECT_NEAR(std::atan2(R(1, 0), R(0, 0)), 2.9, 1e-12);
  EXPECT_NEAR(R(2, 0), -std::sin(-0.4), 1e-12);
}

TEST(Backstepping, OnAHoveringReferenceTheWrenchIsWeightAndNoTorque) {
  const VehicleParams p;
  RigidBodyState state;
  state.p_WB = {1.0, 2.0, 3.0};
  state.q_WB = Eigen::Quaterniond(rotation_from_euler_zyx({0.0, 0.0, 0.7}));
  TrackingReference ref;
  ref.p_d = state.p_WB;
  ref.eta_d = {0.0, 0.0, 0.7};
  const ControlOutput out = default_controller().update(state, ref);
  EXPECT_NEAR(out.wrench_B(2), p.mass * p.gravity, 1e-12);
  EXPECT_LT(out.wrench_B.head<2>().norm() + out.wrench_B.tail<3>().norm(), 1e-12);
}

// The spec's Lyapunov functions, checked by central differences along the closed loop
// (rigid body driven by the commanded wrench, no allocation limits):
//   position V = 1/2 chi^T Ki chi + 1/2 |e1|^2 + 1/2 |e2|^2, V' = -k1 |e1|^2 - k2 |e2|^2,
//   attitude V = 1/2 |e3|^2 + 1/2 |e4|^2,                     V' = -k3 |e3|^2 - k4 |e4|^2.
struct Flight {
  RigidBodyState state;
  Eigen::Vector3d chi;
};

// A reference that is polynomial in time, so its value at any t is exact.
TrackingReference reference_at(double t) {
  TrackingReference r;
  const Eigen::Vector3d p0(1.0, -2.0, 10.0), v0(1.5, 0.8, -0.5), a0(-0.3, 0.2, 0.05);
  r.p_d = p0 + v0 * t + 0.5 * a0 * t * t;
  r.v_d = v0 + a0 * t;
  r.a_d = a0;
  const Eigen::Vector3d e0(0.05, -0.04, 3.0), e1(0.1, 0.2, 0.4), e2(-0.3, 0.1, 0.25);
  r.eta_d = e0 + e1 * t + 0.5 * e2 * t * t;
  r.eta_d_dot = e1 + e2 * t;
  r.eta_d_ddot = e2;
  return r;
}

// W(eta) = T(eta)^-1 of the spec, written out independently of the controller.
Eigen::Matrix3d euler_rate_to_body_rate(const Eigen::Vector3d& eta) {
  const double sp = std::sin(eta(0)), cp = std::cos(eta(0));
  const double st = std::sin(eta(1)), ct = std::cos(eta(1));
  Eigen::Matrix3d W;
  W << 1, 0, -st, 0, cp, sp * ct, 0, -sp, cp * ct;
  return W;
}

double lyapunov_position(const Flight& f, double t, const BacksteppingGains& k) {
  const TrackingReference r = reference_at(t);
  const Eigen::Vector3d e1 = f.state.p_WB - r.p_d;
  const Eigen::Vector3d e2 = f.state.v_WB - (r.v_d - k.k1 * e1 - k.ki * f.chi);
  return 0.5 * k.ki * f.chi.squaredNorm() + 0.5 * e1.squaredNorm() + 0.5 * e2.squaredNorm();
}

double lyapunov_attitude(const Flight& f, double t, const BacksteppingGains& k) {
  const TrackingReference r = reference_at(t);
  const Eigen::Vector3d eta = euler_zyx_from_rotation(f.state.q_WB.toRotationMatrix());
  Eigen::Vector3d e3 = eta - r.eta_d;
  e3(2) = wrap_angle(e3(2));
  const Eigen::Vector3d e4 =
      f.state.w_WB_B - euler_rate_to_body_rate(eta) * (r.eta_d_dot - k.k3 * e3);
  return 0.5 * e3.squaredNorm() + 0.5 * e4.squaredNorm();
}

// x + h f(x) for the rigid body under the wrench the controller commands at (x, t).
Flight moved(const Flight& f, double t, double h, const BacksteppingController& c,
             const Eigen::Matrix3d& J) {
  const ControlOutput out = c.update(f.state, reference_at(t), f.chi);
  const Eigen::Matrix3d R = f.state.q_WB.toRotationMatrix();
  const Eigen::Vector3d& w = f.state.w_WB_B;
  Flight g = f;
  g.state.p_WB += h * f.state.v_WB;
  g.state.v_WB +=
      h * (R * out.wrench_B.head<3>() / c.mass() - c.gravity() * Eigen::Vector3d::UnitZ());
  g.state.q_WB.coeffs() +=
      h * 0.5 * (f.state.q_WB * Eigen::Quaterniond(0.0, w(0), w(1), w(2))).coeffs();
  g.state.q_WB.normalize();
  g.state.w_WB_B += h * J.inverse() * (out.wrench_B.tail<3>() - w.cross(J * w));
  g.chi += h * out.e_p;
  return g;
}

TEST(Backstepping, LyapunovFunctionsDecreaseAtTheSpecRates) {
  const VehicleParams p;
  const Eigen::Matrix3d J = MultirotorModel(p).inertia();
  for (const BacksteppingGains& gains : {BacksteppingGains{}, robust_gains()}) {
    const BacksteppingController controller(p.mass, J, p.gravity, gains);
    const double t = 0.7;
    Flight f;
    f.state.p_WB = reference_at(t).p_d + Eigen::Vector3d(0.3, -0.2, 0.1);
    f.state.v_WB = reference_at(t).v_d + Eigen::Vector3d(-0.4, 0.5, 0.2);
    f.state.q_WB = Eigen::Quaterniond(rotation_from_euler_zyx({0.2, -0.15, 2.5}));
    f.state.w_WB_B = {0.3, -0.2, 0.5};
    f.chi = {0.05, -0.02, 0.03};
    const double h = 1e-6;
    const Flight plus = moved(f, t, h, controller, J), minus = moved(f, t, -h, controller, J);
    const double dV_pos =
        (lyapunov_position(plus, t + h, gains) - lyapunov_position(minus, t - h, gains)) / (2 * h);
    const double dV_att =
        (lyapunov_attitude(plus, t + h, gains) - lyapunov_attitude(minus, t - h, gains)) / (2 * h);

    const TrackingReference r = reference_at(t);
    const Eigen::Vector3d e1 = f.state.p_WB - r.p_d;
    const Eigen::Vector3d e2 = f.state.v_WB - (r.v_d - gains.k1 * e1 - gains.ki * f.chi);
    const double expected_pos = -gains.k1 * e1.squaredNorm() - gains.k2 * e2.squaredNorm();
    const Eigen::Vector3d eta = euler_zyx_from_rotation(f.state.q_WB.toRotationMatrix());
    Eigen::Vector3d e3 = eta - r.eta_d;
    e3(2) = wrap_angle(e3(2));
    const Eigen::Vector3d e4 =
        f.state.w_WB_B - euler_rate_to_body_rate(eta) * (r.eta_d_dot - gains.k3 * e3);
    const double expected_att = -gains.k3 * e3.squaredNorm() - gains.k4 * e4.squaredNorm();
    EXPECT_NEAR(dV_pos, expected_pos, 1e-6 * std::abs(expected_pos)) << "ki " << gains.ki;
    EXPECT_NEAR(dV_att, expected_att, 1e-6 * std::abs(expected_att)) << "ki " << gains.ki;
  }
}

TEST(Backstepping, IntegralIsClampedToItsLimit) {
  const BacksteppingController c = default_controller(robust_gains());
  const Eigen::Vector3d chi =
      c.integrate(Eigen::Vector3d(0.99, -0.5, 0.0), Eigen::Vector3d(20.0, -1.0, 0.5), 0.001);
  EXPECT_DOUBLE_EQ(chi(0), 1.0);
  EXPECT_DOUBLE_EQ(chi(1), -0.501);
  EXPECT_DOUBLE_EQ(chi(2), 0.0005);
}

}  // namespace
}  // namespace sacher::control
