#pragma once
// Body tilt for paths that need more sideways force than the level body gives. A tilted-rotor
// multirotor makes sideways force from the rotors' cant alone, up to side_force_capacity. When
// the commanded force F_W leans further from the body z-axis than `margin` of that capacity
// allows, the body z-axis is turned toward F_W by the excess angle, as an under-actuated
// multirotor does; the position law is unchanged (F_B = R_WB^T F_W uses the actual attitude).
// The raw [phi_d, theta_d] passes through a critically damped second-order filter, whose state
// gives the smooth eta_d, eta_d' and eta_d'' the backstepping attitude law needs.
#include <Eigen/Core>

#include "sacher/control/multirotor.h"

namespace sacher::control {

/// Settings of the tilt command (tracking.tilt in the config).
struct TiltParams {
  bool enabled = true;          ///< off: phi_d = theta_d = 0 always (the level body of the spec)
  double margin = 0.6;          ///< share of the level body's sideways capacity used before tilting
  double max_angle_deg = 35.0;  ///< largest commanded tilt of the body z-axis [deg]
  double bandwidth = 20.0;      ///< natural frequency of the command filter [rad/s]
};

/// The raw [phi_d, theta_d] [rad] that lets the body supply `force_W` [N] (W) at yaw `psi` [rad]:
/// zero while the sideways part fits `margin` of the level capacity (or tilting is off).
Eigen::Vector2d tilt_command(const MultirotorModel& model, const Eigen::Vector3d& force_W,
                             double psi, const TiltParams& params);

/// Critically damped second-order filter x'' = w^2 (r - x) - 2 w x' per channel (2 channels).
class TiltFilter {
 public:
  /// `bandwidth` w [rad/s] > 0.
  explicit TiltFilter(double bandwidth);
  /// Filtered angles [rad].
  const Eigen::Vector2d& angle() const { return angle_; }
  /// Their rates [rad/s].
  const Eigen::Vector2d& rate() const { return rate_; }
  /// Their accelerations for raw command `raw` [rad/s^2].
  Eigen::Vector2d acceleration(const Eigen::Vector2d& raw) const;
  /// Advances the filter by `dt` [s] with `raw` held (semi-implicit Euler).
  void step(const Eigen::Vector2d& raw, double dt);

 private:
  double bandwidth_;
  Eigen::Vector2d angle_ = Eigen::Vector2d::Zero();
  Eigen::Vector2d rate_ = Eigen::Vector2d::Zero();
};

}  // namespace sacher::control
