// RK4 rigid-body multirotor simulation; see plant.h.
#include "sacher/control/plant.h"

#include "sacher/core/check.h"

namespace sacher::control {

struct Plant::Derivative {
  Eigen::Vector3d p_dot, v_dot;
  Eigen::Vector4d q_dot;  // quaternion coefficients (x, y, z, w)
  Eigen::Vector3d w_dot;
};

namespace {

RigidBodyState advanced(const RigidBodyState& s, const Eigen::Vector3d& p_dot,
                        const Eigen::Vector3d& v_dot, const Eigen::Vector4d& q_dot,
                        const Eigen::Vector3d& w_dot, double h) {
  RigidBodyState out;
  out.p_WB = s.p_WB + h * p_dot;
  out.v_WB = s.v_WB + h * v_dot;
  out.q_WB.coeffs() = s.q_WB.coeffs() + h * q_dot;
  out.w_WB_B = s.w_WB_B + h * w_dot;
  return out;
}

}  // namespace

Plant::Plant(const MultirotorModel& model, const PlantMismatch& mismatch)
    : model_(model), mismatch_(mismatch) {
  SACHER_CHECK(mismatch.mass_scale > 0.0, "mass_scale must be > 0, got " << mismatch.mass_scale);
  SACHER_CHECK(mismatch.inertia_scale > 0.0,
               "inertia_scale must be > 0, got " << mismatch.inertia_scale);
  SACHER_CHECK(mismatch.rotor_lag >= 0.0, "rotor_lag must be >= 0, got " << mismatch.rotor_lag);
  SACHER_CHECK(mismatch.drag >= 0.0, "drag must be >= 0, got " << mismatch.drag);
  mass_ = model.params().mass * mismatch.mass_scale;
  inertia_ = model.inertia() * mismatch.inertia_scale;
  inertia_inv_ = inertia_.inverse();
}

Plant::Derivative Plant::derivative(const RigidBodyState& s, const Wrench& wrench) const {
  Derivative d;
  // Intermediate RK4 stages carry a slightly non-unit quaternion; use its rotation.
  const Eigen::Quaterniond q = s.q_WB.normalized();
  const Eigen::Vector3d& w = s.w_WB_B;
  d.p_dot = s.v_WB;
  d.v_dot = (q * wrench.head<3>() - mismatch_.drag * s.v_WB) / mass_ -
            model_.params().gravity * Eigen::Vector3d::UnitZ();
  d.q_dot = 0.5 * (s.q_WB * Eigen::Quaterniond(0.0, w(0), w(1), w(2))).coeffs();
  d.w_dot = inertia_inv_ * (wrench.tail<3>() - w.cross(inertia_ * w));
  return d;
}

void Plant::step(PlantState& state, const RotorVector& omega_cmd, double dt) const {
  SACHER_DEMAND(omega_cmd.size() == model_.rotor_count(),
                "rotor command has " << omega_cmd.size() << " entries, the model "
                                     << model_.rotor_count() << " rotors");
  // The rotor ODE omega' = (omega_cmd - omega) / T_m does not depend on the body, so its RK4
  // stages come first and give the wrench of each body stage; without lag the rotors sit at the
  // command and one wrench serves all four stages.
  Wrench wrench[4];
  if (mismatch_.rotor_lag > 0.0) {
    const double rate = 1.0 / mismatch_.rotor_lag;
    const RotorVector& o1 = state.omega;
    const RotorVector r1 = rate * (omega_cmd - o1);
    const RotorVector o2 = o1 + 0.5 * dt * r1;
    const RotorVector r2 = rate * (omega_cmd - o2);
    const RotorVector o3 = o1 + 0.5 * dt * r2;
    const RotorVector r3 = rate * (omega_cmd - o3);
    const RotorVector o4 = o1 + dt * r3;
    const RotorVector r4 = rate * (omega_cmd - o4);
    wrench[0] = model_.wrench(o1.cwiseAbs2());
    wrench[1] = model_.wrench(o2.cwiseAbs2());
    wrench[2] = model_.wrench(o3.cwiseAbs2());
    wrench[3] = model_.wrench(o4.cwiseAbs2());
    state.omega = o1 + (dt / 6.0) * (r1 + 2.0 * r2 + 2.0 * r3 + r4);
  } else {
    state.omega = omega_cmd;
    wrench[0] = wrench[1] = wrench[2] = wrench[3] = model_.wrench(omega_cmd.cwiseAbs2());
  }
  RigidBodyState& b = state.body;
  const Derivative k1 = derivative(b, wrench[0]);
  const Derivative k2 =
      derivative(advanced(b, k1.p_dot, k1.v_dot, k1.q_dot, k1.w_dot, 0.5 * dt), wrench[1]);
  const Derivative k3 =
      derivative(advanced(b, k2.p_dot, k2.v_dot, k2.q_dot, k2.w_dot, 0.5 * dt), wrench[2]);
  const Derivative k4 =
      derivative(advanced(b, k3.p_dot, k3.v_dot, k3.q_dot, k3.w_dot, dt), wrench[3]);
  b = advanced(b, k1.p_dot + 2.0 * k2.p_dot + 2.0 * k3.p_dot + k4.p_dot,
               k1.v_dot + 2.0 * k2.v_dot + 2.0 * k3.v_dot + k4.v_dot,
               k1.q_dot + 2.0 * k2.q_dot + 2.0 * k3.q_dot + k4.q_dot,
               k1.w_dot + 2.0 * k2.w_dot + 2.0 * k3.w_dot + k4.w_dot, dt / 6.0);
  b.q_WB.normalize();
}

}  // namespace sacher::control
