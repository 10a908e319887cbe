// Backstepping position + attitude law of hexarotor.md ("Control law"); see backstepping.h.
#include "sacher/control/backstepping.h"

#include <algorithm>
#include <cmath>

#include "sacher/core/check.h"

namespace sacher::control {

Eigen::Matrix3d rotation_from_euler_zyx(const Eigen::Vector3d& eta) {
  return (Eigen::AngleAxisd(eta(2), Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(eta(1), Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(eta(0), Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

Eigen::Vector3d euler_zyx_from_rotation(const Eigen::Matrix3d& R) {
  const double phi = std::atan2(R(2, 1), R(2, 2));
  const double theta = std::asin(std::clamp(-R(2, 0), -1.0, 1.0));
  const double psi = wrap_angle(std::atan2(R(1, 0), R(0, 0)));
  return {phi, theta, psi};
}

BacksteppingGains robust_gains() {
  BacksteppingGains gains;
  gains.k1 = 4.0;
  gains.k2 = 4.0;
  gains.ki = 4.0;
  gains.integral_limit = 1.0;
  return gains;
}

BacksteppingController::BacksteppingController(double mass, const Eigen::Matrix3d& inertia,
                                               double gravity, const BacksteppingGains& gains)
    : mass_(mass), inertia_(inertia), gravity_(gravity), gains_(gains) {
  SACHER_CHECK(mass > 0.0, "controller mass must be > 0, got " << mass);
  SACHER_CHECK(gains.k1 > 0.0 && gains.k2 > 0.0 && gains.k3 > 0.0 && gains.k4 > 0.0,
               "backstepping gains k1..k4 must be > 0, got " << gains.k1 << ", " << gains.k2 << ", "
                                                             << gains.k3 << ", " << gains.k4);
  SACHER_CHECK(gains.ki >= 0.0, "integral gain ki must be >= 0, got " << gains.ki);
  SACHER_CHECK(gains.integral_limit >= 0.0,
               "integral limit must be >= 0, got " << gains.integral_limit);
}

Eigen::Vector3d BacksteppingController::force_W(const RigidBodyState& state,
                                                const TrackingReference& ref,
                                                const Eigen::Vector3d& chi_W) const {
  const BacksteppingGains& k = gains_;
  const Eigen::Vector3d e1 = state.p_WB - ref.p_d;
  const Eigen::Vector3d v_star = ref.v_d - k.k1 * e1 - k.ki * chi_W;
  const Eigen::Vector3d e2 = state.v_WB - v_star;
  return mass_ * (gravity_ * Eigen::Vector3d::UnitZ() + ref.a_d - k.k1 * (state.v_WB - ref.v_d) -
                  k.ki * e1 - e1 - k.k2 * e2);
}

ControlOutput BacksteppingController::update(const RigidBodyState& state,
                                             const TrackingReference& ref,
                                             const Eigen::Vector3d& chi_W) const {
  const BacksteppingGains& k = gains_;
  const Eigen::Matrix3d R = state.q_WB.toRotationMatrix();
  ControlOutput out;

  out.force_W = force_W(state, ref, chi_W);
  out.e_p = state.p_WB - ref.p_d;

  // Attitude loop on ZYX Euler angles.
  const Eigen::Vector3d eta = euler_zyx_from_rotation(R);
  const double sphi = std::sin(eta(0)), cphi = std::cos(eta(0));
  const double sth = std::sin(eta(1)), cth = std::cos(eta(1));
  const double tth = sth / cth;
  Eigen::Matrix3d T;
  T << 1.0, sphi * tth, cphi * tth,  //
      0.0, cphi, -sphi,              //
      0.0, sphi / cth, cphi / cth;
  Eigen::Matrix3d W;
  W << 1.0, 0.0, -sth,        //
      0.0, cphi, sphi * cth,  //
      0.0, -sphi, cphi * cth;
  const Eigen::Vector3d& w = state.w_WB_B;
  const Eigen::Vector3d eta_dot = T * w;
  const double phi_dot = eta_dot(0), theta_dot = eta_dot(1);
  Eigen::Matrix3d W_dot;
  W_dot << 0.0, 0.0, -cth * theta_dot,                                      //
      0.0, -sphi * phi_dot, cphi * cth * phi_dot - sphi * sth * theta_dot,  //
      0.0, -cphi * phi_dot, -sphi * cth * phi_dot - cphi * sth * theta_dot;

  Eigen::Vector3d e3 = eta - ref.eta_d;
  e3(2) = wrap_angle(e3(2));
  const Eigen::Vector3d e3_dot = eta_dot - ref.eta_d_dot;
  const Eigen::Vector3d shaped_rate = ref.eta_d_dot - k.k3 * e3;
  const Eigen::Vector3d w_star = W * shaped_rate;
  const Eigen::Vector3d e4 = w - w_star;
  const Eigen::Vector3d w_star_dot = W_dot * shaped_rate + W * (ref.eta_d_ddot - k.k3 * e3_dot);
  const Eigen::Vector3d tau_B =
      w.cross(inertia_ * w) + inertia_ * (w_star_dot - T.transpose() * e3 - k.k4 * e4);
  out.e_eta = e3;

  out.wrench_B.head<3>() = R.transpose() * out.force_W;
  out.wrench_B.tail<3>() = tau_B;
  return out;
}

Eigen::Vector3d BacksteppingController::integrate(const Eigen::Vector3d& chi_W,
                                                  const Eigen::Vector3d& e_p, double dt) const {
  const double limit = gains_.integral_limit;
  return (chi_W + dt * e_p).cwiseMax(-limit).cwiseMin(limit);
}

}  // namespace sacher::control
