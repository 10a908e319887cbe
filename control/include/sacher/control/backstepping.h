#pragma once
// Backstepping position and attitude control of a fully actuated multirotor (paper Sec. 3.1,
// "the standard backstepping controller", Bouabdallah and Siegwart, ICRA 2005; the law and its
// Lyapunov functions are written out in hexarotor.md, "Control law").
//
// Position (world W):  e1 = p - p_d, chi' = e1, v* = v_d - K1 e1 - Ki chi, e2 = v - v*,
//   F_W = m (g e3 + a_d - K1 (v - v_d) - Ki e1 - e1 - K2 e2),  F_B = R_WB^T F_W.
// Attitude (ZYX Euler eta = [phi, theta, psi], eta' = T(eta) w, W = T^-1):
//   e3 = [phi - phi_d, theta - theta_d, wrap(psi - psi_d)], w* = W (eta_d' - K3 e3),
//   e4 = w - w*, w*' = W'(eta, eta') (eta_d' - K3 e3) + W (eta_d'' - K3 e3'),
//   tau_B = w x J w + J (w*' - T^T e3 - K4 e4).
#include <Eigen/Core>
#include <Eigen/Geometry>

#include "sacher/control/multirotor.h"
#include "sacher/core/angles.h"

namespace sacher::control {

/// Wraps an angle into [-pi, pi) [rad] (core/angles.h: the project's one convention).
using core::wrap_angle;
/// R_WB = Rz(psi) Ry(theta) Rx(phi) from eta = [phi, theta, psi] [rad].
Eigen::Matrix3d rotation_from_euler_zyx(const Eigen::Vector3d& eta);
/// eta = [phi, theta, psi] [rad] of R_WB (ZYX; psi in (-pi, pi], theta in [-pi/2, pi/2]).
Eigen::Vector3d euler_zyx_from_rotation(const Eigen::Matrix3d& R_WB);

/// The rigid-body state the controller reads.
struct RigidBodyState {
  Eigen::Vector3d p_WB = Eigen::Vector3d::Zero();            ///< position of B in W [m]
  Eigen::Vector3d v_WB = Eigen::Vector3d::Zero();            ///< velocity of B in W [m/s]
  Eigen::Quaterniond q_WB = Eigen::Quaterniond::Identity();  ///< attitude R_WB (unit)
  Eigen::Vector3d w_WB_B = Eigen::Vector3d::Zero();          ///< angular velocity in B [rad/s]
};

/// What the vehicle should do at one instant.
struct TrackingReference {
  Eigen::Vector3d p_d = Eigen::Vector3d::Zero();         ///< desired position in W [m]
  Eigen::Vector3d v_d = Eigen::Vector3d::Zero();         ///< desired velocity in W [m/s]
  Eigen::Vector3d a_d = Eigen::Vector3d::Zero();         ///< desired acceleration in W [m/s^2]
  Eigen::Vector3d eta_d = Eigen::Vector3d::Zero();       ///< desired [phi, theta, psi] [rad]
  Eigen::Vector3d eta_d_dot = Eigen::Vector3d::Zero();   ///< its rate [rad/s]
  Eigen::Vector3d eta_d_ddot = Eigen::Vector3d::Zero();  ///< its acceleration [rad/s^2]
};

/// Backstepping gains (hexarotor.md defaults: the plain law, ki = 0).
struct BacksteppingGains {
  double k1 = 3.0;              ///< position error gain [1/s]
  double k2 = 3.0;              ///< velocity error gain [1/s]
  double k3 = 8.0;              ///< attitude error gain [1/s]
  double k4 = 8.0;              ///< angular-rate error gain [1/s]
  double ki = 0.0;              ///< integral gain [1/s^2] (0: plain law)
  double integral_limit = 1.0;  ///< |chi_i| bound [m s]
};

/// The robust variant for model mismatch: k1 = k2 = 4, ki = 4, integral clamped to 1 m s.
BacksteppingGains robust_gains();

/// One evaluation of the control law.
struct ControlOutput {
  Wrench wrench_B = Wrench::Zero();                   ///< [F_B [N]; tau_B [N m]]
  Eigen::Vector3d force_W = Eigen::Vector3d::Zero();  ///< F_W [N]
  Eigen::Vector3d e_p = Eigen::Vector3d::Zero();      ///< e1 = p - p_d [m]
  Eigen::Vector3d e_eta = Eigen::Vector3d::Zero();    ///< e3, yaw part wrapped [rad]
};

/// The backstepping law as a pure function of state, reference and integral (no I/O, no state).
class BacksteppingController {
 public:
  /// `mass` [kg], `inertia` J in B [kg m^2], `gravity` [m/s^2] are the controller's model.
  BacksteppingController(double mass, const Eigen::Matrix3d& inertia, double gravity,
                         const BacksteppingGains& gains);
  /// The commanded wrench for `state` tracking `ref`, with position integral `chi_W` [m s].
  ControlOutput update(const RigidBodyState& state, const TrackingReference& ref,
                       const Eigen::Vector3d& chi_W = Eigen::Vector3d::Zero()) const;
  /// The position law alone: F_W [N] in W (what update() puts into its output's force_W).
  Eigen::Vector3d force_W(const RigidBodyState& state, const TrackingReference& ref,
                          const Eigen::Vector3d& chi_W = Eigen::Vector3d::Zero()) const;
  /// chi after one step of chi' = e1 (explicit Euler over `dt` [s]), clamped to the limit.
  Eigen::Vector3d integrate(const Eigen::Vector3d& chi_W, const Eigen::Vector3d& e_p,
                            double dt) const;

  const BacksteppingGains& gains() const { return gains_; }
  double mass() const { return mass_; }
  double gravity() const { return gravity_; }

 private:
  double mass_;
  Eigen::Matrix3d inertia_;
  double gravity_;
  BacksteppingGains gains_;
};

}  // namespace sacher::control
