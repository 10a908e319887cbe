#pragma once
// The simulated vehicle (hexarotor.md, "Dynamics" and "Numerics"):
//   p' = v,  m v' = -m g e3 + R_WB F_B - c_d v,  q' = 1/2 q (x) [0, w],
//   J w' = -w x J w + tau_B,  [F_B; tau_B] = A omega^2,
// optionally with first-order rotor lag omega' = (omega_cmd - omega) / T_m, linear drag c_d and
// mass/inertia differing from the controller's model. Integrated by classic RK4 with the rotor
// command held over each step; the quaternion is renormalised after every step.
#include "sacher/control/backstepping.h"
#include "sacher/control/multirotor.h"

namespace sacher::control {

/// Plant-only deviations from the controller's model (all off by default).
struct PlantMismatch {
  double mass_scale = 1.0;     ///< plant mass / model mass
  double inertia_scale = 1.0;  ///< plant J / model J
  double rotor_lag = 0.0;      ///< T_m [s]; 0: rotors follow the command at once
  double drag = 0.0;           ///< linear drag c_d [N s/m], force -c_d v_WB
};

/// The plant's state: rigid body and rotor speeds.
struct PlantState {
  RigidBodyState body;
  RotorVector omega;  ///< rotor speeds [rad/s]: [N]
};

/// The vehicle as simulated; const, so one plant can serve many flights.
class Plant {
 public:
  /// Geometry, rotor constants and nominal m, J from `model`, scaled by `mismatch`.
  Plant(const MultirotorModel& model, const PlantMismatch& mismatch);
  /// Advances `state` by `dt` [s] (RK4) with rotor speed command `omega_cmd` [rad/s] held.
  void step(PlantState& state, const RotorVector& omega_cmd, double dt) const;
  double mass() const { return mass_; }
  const Eigen::Matrix3d& inertia() const { return inertia_; }

 private:
  struct Derivative;
  Derivative derivative(const RigidBodyState& body, const Wrench& wrench_B) const;

  MultirotorModel model_;
  PlantMismatch mismatch_;
  double mass_;
  Eigen::Matrix3d inertia_;
  Eigen::Matrix3d inertia_inv_;
};

}  // namespace sacher::control
