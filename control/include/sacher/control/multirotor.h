#pragma once
// Multirotor model from rotor geometry (paper Sec. 3.1; the tilted hexarotor of Rajappa et al.,
// ICRA 2015). Frames: world W (z up), body B (x forward, y left, z up). Rotor i pushes
// k_f omega_i^2 [N] along its unit thrust axis z_i (in B) and adds the drag torque
// -s_i k_m omega_i^2 z_i [N m], s_i = +-1 its spin sign. With u_i = omega_i^2 the body wrench is
// [F_B; tau_B] = A u, column i of A = [k_f z_i; k_f (r_i x z_i) - s_i k_m z_i].
//
// The model is const after construction; everything that changes per step lives in an
// AllocationWorkspace (model/data split as in Pinocchio and Crocoddyl).
#include <Eigen/Core>
#include <vector>

namespace sacher::control {

/// The most rotors a model may have (fixed capacity keeps the per-step code free of heap use).
constexpr int kMaxRotors = 12;

/// One value per rotor: [N] with N <= kMaxRotors, stored without heap allocation.
using RotorVector = Eigen::Matrix<double, Eigen::Dynamic, 1, Eigen::ColMajor, kMaxRotors, 1>;
/// The allocation matrix: [6, N], rows F_B (3) then tau_B (3).
using AllocationMatrix = Eigen::Matrix<double, 6, Eigen::Dynamic, Eigen::ColMajor, 6, kMaxRotors>;
/// Its (pseudo-)inverse: [N, 6].
using AllocationInverse = Eigen::Matrix<double, Eigen::Dynamic, 6, Eigen::ColMajor, kMaxRotors, 6>;
/// A body wrench [F_B [N]; tau_B [N m]]: [6].
using Wrench = Eigen::Matrix<double, 6, 1>;

/// One rotor: where it sits, where it pushes and which way it spins.
struct Rotor {
  Eigen::Vector3d p_BR;    ///< rotor centre in B [m]
  Eigen::Vector3d axis_B;  ///< unit thrust axis z_i in B
  double spin = 1.0;       ///< s_i = +1 or -1: sign of the drag torque -s_i k_m u_i z_i
};

/// Rigid-body and rotor constants of the vehicle (defaults: RotorS "firefly", hexarotor.md).
struct VehicleParams {
  double mass = 1.5;                                              ///< m [kg]
  Eigen::Vector3d inertia_diag = {0.0347563, 0.0458929, 0.0977};  ///< diag of J in B [kg m^2]
  double arm_length = 0.215;                                      ///< L [m]
  double k_f = 8.54858e-6;                                        ///< thrust [N/(rad/s)^2]
  double k_m_ratio = 0.016;                                       ///< k_m = k_m_ratio k_f [m]
  double omega_max = 838.0;                                       ///< rotor limit [rad/s]
  double cant_deg = 30.0;                                         ///< alpha [deg]
  double dihedral_deg = 0.0;                                      ///< beta [deg]
  int rotors = 6;                                                 ///< N
  double gravity = 9.81;                                          ///< g [m/s^2]
};

/// The star layout of hexarotor.md for N rotors: arm angle gamma_i = 2 pi (i-1) / N,
/// r_i = L [cos gamma_i, sin gamma_i, 0], spin s_i = (-1)^(i-1), cant alpha_i = s_i alpha,
/// z_i = Rz(gamma_i) Rx(alpha_i) Ry(beta) e3 (for alpha > 0, s_i = sign(alpha_i) as in the spec).
std::vector<Rotor> star_rotors(int count, double arm_length, double cant_rad, double dihedral_rad);

/// What the allocation does when u = A^-1 w leaves [0, omega_max^2].
enum class SaturationMode {
  kShrinkSideways,  ///< shrink (F_Bx, F_By) as far as needed, keep F_Bz and tau_B, then clamp
  kClamp,           ///< clamp each u_i alone (vertical force and torques are not protected)
};

/// Per-step results of the allocation, kept outside the const model.
struct AllocationWorkspace {
  RotorVector u;            ///< commanded omega_i^2 after saturation handling [(rad/s)^2]: [N]
  RotorVector omega;        ///< commanded rotor speeds sqrt(u) [rad/s]: [N]
  double side_scale = 1.0;  ///< factor applied to (F_Bx, F_By) in the last call, in [0, 1]
  bool saturated = false;   ///< whether the last call had to shrink or clamp
  long long calls = 0;      ///< allocations done
  long long saturated_calls = 0;  ///< allocations that saturated
};

/// A multirotor: inertial constants, rotors and the allocation matrix built from them.
class MultirotorModel {
 public:
  /// The default hexarotor of hexarotor.md (star_rotors with the params' cant and dihedral).
  explicit MultirotorModel(const VehicleParams& params = {});
  /// Any rotor geometry; throws Error when A has rank < 6 or the rotor count is out of [6, 12].
  MultirotorModel(const VehicleParams& params, std::vector<Rotor> rotors);

  const VehicleParams& params() const { return params_; }
  const std::vector<Rotor>& rotors() const { return rotors_; }
  int rotor_count() const { return static_cast<int>(rotors_.size()); }
  /// The allocation matrix A: [6, N].
  const AllocationMatrix& allocation_matrix() const { return A_; }
  /// A^-1 (N = 6) or the minimum-norm right inverse A^T (A A^T)^-1 (N > 6): [N, 6].
  const AllocationInverse& allocation_inverse() const { return A_inv_; }
  /// The 2-norm condition number of A.
  double condition_number() const { return condition_; }
  /// Diagonal inertia J in B [kg m^2].
  Eigen::Matrix3d inertia() const { return params_.inertia_diag.asDiagonal(); }
  /// omega_max^2 [(rad/s)^2].
  double u_max() const { return u_max_; }

  /// The body wrench of rotor commands u = omega^2: A u.
  Wrench wrench(const RotorVector& u) const { return A_ * u; }
  /// u = A^-1 w; when some u_i leaves [0, omega_max^2], shrinks (F_Bx, F_By) by the largest
  /// factor in [0, 1] that keeps every u_i feasible (vertical force and torques kept), then
  /// clamps (kClamp: clamps only). Writes u, omega, side_scale, saturated and the counters of `ws`.
  void allocate(const Wrench& wrench_B, AllocationWorkspace& ws,
                SaturationMode mode = SaturationMode::kShrinkSideways) const;

  /// Largest sideways body force [N] along the unit body-xy direction `direction_B` that the
  /// rotors give together with vertical body force `force_z` [N] and zero torque (0 when even
  /// the vertical force alone is out of reach).
  double side_force_capacity(const Eigen::Vector2d& direction_B, double force_z) const;
  /// The smallest side_force_capacity over `directions` evenly spaced body directions.
  double worst_side_force_capacity(double force_z, int directions = 720) const;

 private:
  void build();

  VehicleParams params_;
  std::vector<Rotor> rotors_;
  AllocationMatrix A_;
  AllocationInverse A_inv_;
  double condition_ = 0.0;
  double u_max_ = 0.0;
};

}  // namespace sacher::control
