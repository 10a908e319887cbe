// Multirotor geometry, allocation matrix and saturating allocation (hexarotor.md, "Vehicle" and
// "Allocation with saturation").
#include "sacher/control/multirotor.h"

#include <Eigen/Geometry>
#include <Eigen/LU>
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <limits>

#include "sacher/core/check.h"

namespace sacher::control {

namespace {

constexpr double kPi = 3.14159265358979323846;

double deg_to_rad(double deg) { return deg * kPi / 180.0; }

// Commands this close to the bounds count as inside them (round-off of A^-1 w).
double bound_tolerance(double u_max) { return 1e-9 * u_max; }

}  // namespace

std::vector<Rotor> star_rotors(int count, double arm_length, double cant_rad, double dihedral_rad) {
  SACHER_CHECK(count >= 1 && count <= kMaxRotors,
               "rotor count must be in [1, " << kMaxRotors << "], got " << count);
  std::vector<Rotor> rotors;
  for (int i = 0; i < count; ++i) {
    const double gamma = 2.0 * kPi * i / count;
    const double spin = (i % 2 == 0) ? 1.0 : -1.0;
    Rotor rotor;
    rotor.p_BR = arm_length * Eigen::Vector3d(std::cos(gamma), std::sin(gamma), 0.0);
    rotor.axis_B = (Eigen::AngleAxisd(gamma, Eigen::Vector3d::UnitZ()) *
                    Eigen::AngleAxisd(spin * cant_rad, Eigen::Vector3d::UnitX()) *
                    Eigen::AngleAxisd(dihedral_rad, Eigen::Vector3d::UnitY()))
                       .toRotationMatrix() *
                   Eigen::Vector3d::UnitZ();
    rotor.spin = spin;
    rotors.push_back(rotor);
  }
  return rotors;
}

MultirotorModel::MultirotorModel(const VehicleParams& params)
    : MultirotorModel(params,
                      star_rotors(params.rotors, params.arm_length, deg_to_rad(params.cant_deg),
                                  deg_to_rad(params.dihedral_deg))) {}

MultirotorModel::MultirotorModel(const VehicleParams& params, std::vector<Rotor> rotors)
    : params_(params), rotors_(std::move(rotors)) {
  build();
}

void MultirotorModel::build() {
  const int n = rotor_count();
  SACHER_CHECK(n >= 6 && n <= kMaxRotors,
               "a fully actuated multirotor needs 6 to " << kMaxRotors << " rotors, got " << n);
  SACHER_CHECK(params_.mass > 0.0, "mass must be > 0, got " << params_.mass);
  SACHER_CHECK((params_.inertia_diag.array() > 0.0).all(),
               "inertia diagonal must be > 0, got " << params_.inertia_diag.transpose());
  SACHER_CHECK(params_.k_f > 0.0, "k_f must be > 0, got " << params_.k_f);
  SACHER_CHECK(params_.k_m_ratio >= 0.0, "k_m_ratio must be >= 0, got " << params_.k_m_ratio);
  SACHER_CHECK(params_.omega_max > 0.0, "omega_max must be > 0, got " << params_.omega_max);
  u_max_ = params_.omega_max * params_.omega_max;

  const double k_f = params_.k_f;
  const double k_m = params_.k_m_ratio * k_f;
  A_.resize(6, n);
  for (int i = 0; i < n; ++i) {
    const Rotor& rotor = rotors_[static_cast<size_t>(i)];
    SACHER_CHECK(std::abs(rotor.axis_B.norm() - 1.0) < 1e-9,
                 "rotor " << i + 1 << " thrust axis must be a unit vector, got norm "
                          << rotor.axis_B.norm());
    A_.col(i).head<3>() = k_f * rotor.axis_B;
    A_.col(i).tail<3>() = k_f * rotor.p_BR.cross(rotor.axis_B) - rotor.spin * k_m * rotor.axis_B;
  }

  const Eigen::MatrixXd A_dense = A_;
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(A_dense);
  const Eigen::VectorXd sigma = svd.singularValues();
  SACHER_CHECK(sigma(5) > 1e-12 * sigma(0),
               "the rotor geometry cannot produce every wrench (allocation matrix rank < 6, "
               "singular values "
                   << sigma.transpose() << ")");
  condition_ = sigma(0) / sigma(5);
  if (n == 6) {
    A_inv_ = Eigen::Matrix<double, 6, 6>(A_).inverse();
  } else {
    const Eigen::Matrix<double, 6, 6> gram = A_ * A_.transpose();
    A_inv_ = A_.transpose() * gram.inverse();
  }
}

void MultirotorModel::allocate(const Wrench& wrench_B, AllocationWorkspace& ws,
                               SaturationMode mode) const {
  const double tol = bound_tolerance(u_max_);
  ++ws.calls;
  ws.u.noalias() = A_inv_ * wrench_B;
  ws.side_scale = 1.0;
  ws.saturated = (ws.u.array() < -tol).any() || (ws.u.array() > u_max_ + tol).any();
  if (ws.saturated) ++ws.saturated_calls;
  if (ws.saturated && mode == SaturationMode::kShrinkSideways) {
    // u(s) = u_keep + s u_side is affine in the sideways factor s, so the feasible factors form
    // one interval; its upper end is what bisecting s on [0, 1] converges to, found exactly.
    const RotorVector u_side = A_inv_.col(0) * wrench_B(0) + A_inv_.col(1) * wrench_B(1);
    const RotorVector u_keep = ws.u - u_side;
    double lo = 0.0;
    double hi = 1.0;
    for (int i = 0; i < u_keep.size(); ++i) {
      const double a = u_keep(i);
      const double b = u_side(i);
      if (b > 0.0) {
        lo = std::max(lo, -a / b);
        hi = std::min(hi, (u_max_ - a) / b);
      } else if (b < 0.0) {
        lo = std::max(lo, (u_max_ - a) / b);
        hi = std::min(hi, -a / b);
      } else if (a < -tol || a > u_max_ + tol) {
        hi = -1.0;  // no factor helps this rotor
      }
    }
    // No feasible factor: drop the sideways force entirely and let the clamp below decide.
    ws.side_scale = (lo <= hi) ? hi : 0.0;
    ws.u = u_keep + ws.side_scale * u_side;
  }
  ws.u = ws.u.cwiseMax(0.0).cwiseMin(u_max_);
  ws.omega = ws.u.cwiseSqrt();
}

double MultirotorModel::side_force_capacity(const Eigen::Vector2d& direction_B,
                                            double force_z) const {
  const double tol = bound_tolerance(u_max_);
  const RotorVector u_keep = A_inv_.col(2) * force_z;
  if ((u_keep.array() < -tol).any() || (u_keep.array() > u_max_ + tol).any()) return 0.0;
  const RotorVector u_side = A_inv_.col(0) * direction_B(0) + A_inv_.col(1) * direction_B(1);
  double capacity = std::numeric_limits<double>::infinity();
  for (int i = 0; i < u_keep.size(); ++i) {
    if (u_side(i) > 0.0) capacity = std::min(capacity, (u_max_ - u_keep(i)) / u_side(i));
    if (u_side(i) < 0.0) capacity = std::min(capacity, u_keep(i) / -u_side(i));
  }
  return std::max(capacity, 0.0);
}

double MultirotorModel::worst_side_force_capacity(double force_z, int directions) const {
  SACHER_CHECK(directions >= 1, "directions must be >= 1, got " << directions);
  double worst = std::numeric_limits<double>::infinity();
  for (int k = 0; k < directions; ++k) {
    const double angle = 2.0 * kPi * k / directions;
    worst = std::min(
        worst, side_force_capacity(Eigen::Vector2d(std::cos(angle), std::sin(angle)), force_z));
  }
  return worst;
}

}  // namespace sacher::control
