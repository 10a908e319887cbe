#pragma once
// Planner paths for the tracking tests, made with the UAV kinematics of the paper's eq. (7)
// (envs::uav_kinematics_step, the env's own step).
#include <cmath>
#include <functional>
#include <vector>

#include "sacher/control/reference.h"
#include "sacher/core/rng.h"
#include "sacher/envs/uav_env.h"

namespace sacher::control::testing {

constexpr double kPi = 3.14159265358979323846;

/// `steps` steps of eq. (7) from (x0, y0, z0, psi0), psi_dot = 0, with yaw torque tau(k, t_k);
/// returns steps + 1 samples (psi unwrapped, as eq. 7 produces it).
inline std::vector<PathSample> uav_path(const std::function<double(int, double)>& tau,
                                        int steps = 200, double psi0 = 0.0, double x0 = 0.0,
                                        double y0 = 0.0, double z0 = 10.0) {
  const envs::UavConfig config;  // v1 = 2, v2 = 0.5, dt = 0.1
  std::vector<PathSample> path;
  envs::UavState s{x0, y0, z0, psi0, 0.0};
  for (int k = 0; k <= steps; ++k) {
    const double t = k * config.dt;
    path.push_back({t, s.x, s.y, s.z, s.psi});
    if (k == steps) break;
    s = envs::uav_kinematics_step(config, s, tau(k, t));
  }
  return path;
}

/// The S-turn of hexarotor.md: tau = 0.3 cos(2 pi t / 8).
inline std::vector<PathSample> s_turn_path() {
  return uav_path([](int, double t) { return 0.3 * std::cos(2.0 * kPi * t / 8.0); });
}

/// tau ~ U[-0.5, 0.5] per step, from a seeded stream.
inline std::vector<PathSample> random_tau_path(uint64_t seed) {
  core::Rng rng = core::make_rng(seed, "tau");
  std::vector<double> tau(200);
  for (double& value : tau) value = core::uniform(rng, -0.5, 0.5);
  return uav_path([&tau](int k, double) { return tau[static_cast<size_t>(k)]; });
}

/// A constant turn: tau = `torque` for the first `ramp_steps` steps, then 0, so psi_dot settles
/// at torque * ramp_steps * 0.1 and the path becomes a circle (sideways need 2 psi_dot m/s^2).
inline std::vector<PathSample> circle_path(double torque, int ramp_steps, double psi0 = 0.0) {
  return uav_path([=](int k, double) { return k < ramp_steps ? torque : 0.0; }, 200, psi0);
}

}  // namespace sacher::control::testing
