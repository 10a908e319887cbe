// Spec: every number of hexarotor.md is a key of the `tracking` mapping, with that default;
// unknown keys and bad values are errors that name the key.
#include <gtest/gtest.h>

#include "sacher/control/tracking.h"
#include "sacher/core/check.h"

namespace sacher::control {
namespace {

TrackingConfig load(const std::string& yaml) {
  core::Config root = core::Config::from_string(yaml, "test.yaml");
  core::Config node = root.child("tracking");
  TrackingConfig cfg = load_tracking_config(node);
  root.finish();
  return cfg;
}

std::string error_of(const std::string& yaml) {
  try {
    load(yaml);
  } catch (const core::Error& e) {
    return e.what();
  }
  return "no error";
}

TEST(TrackingConfig, DefaultsAreThoseOfHexarotorMd) {
  const TrackingConfig cfg = load("");
  EXPECT_EQ(cfg.vehicle.mass, 1.5);
  EXPECT_EQ(cfg.vehicle.inertia_diag, Eigen::Vector3d(0.0347563, 0.0458929, 0.0977));
  EXPECT_EQ(cfg.vehicle.arm_length, 0.215);
  EXPECT_EQ(cfg.vehicle.k_f, 8.54858e-6);
  EXPECT_EQ(cfg.vehicle.k_m_ratio, 0.016);
  EXPECT_EQ(cfg.vehicle.omega_max, 838.0);
  EXPECT_EQ(cfg.vehicle.cant_deg, 30.0);
  EXPECT_EQ(cfg.vehicle.dihedral_deg, 0.0);
  EXPECT_EQ(cfg.vehicle.rotors, 6);
  EXPECT_EQ(cfg.vehicle.gravity, 9.81);
  EXPECT_EQ(cfg.gains.k1, 3.0);
  EXPECT_EQ(cfg.gains.k2, 3.0);
  EXPECT_EQ(cfg.gains.k3, 8.0);
  EXPECT_EQ(cfg.gains.k4, 8.0);
  EXPECT_EQ(cfg.gains.ki, 0.0);
  EXPECT_EQ(cfg.robust_gains.k1, 4.0);
  EXPECT_EQ(cfg.robust_gains.k2, 4.0);
  EXPECT_EQ(cfg.robust_gains.ki, 4.0);
  EXPECT_EQ(cfg.robust_gains.integral_limit, 1.0);
  EXPECT_FALSE(cfg.robust);
  EXPECT_EQ(cfg.saturation, SaturationMode::kShrinkSideways);
  EXPECT_EQ(cfg.dt, 0.001);
  EXPECT_EQ(cfg.log_interval, 0.01);
  EXPECT_EQ(cfg.start, StartMode::kOnReference);
  EXPECT_EQ(cfg.mismatch.mass_scale, 1.0);
  EXPECT_EQ(cfg.mismatch.rotor_lag, 0.0);
  EXPECT_EQ(cfg.mismatch.drag, 0.0);
  EXPECT_TRUE(cfg.tilt.enabled);
  EXPECT_EQ(cfg.settle_time, 5.0);
}

TEST(TrackingConfig, ReadsEveryKeyAndRecordsItInTheResolvedTree) {
  const std::string yaml = R"(
tracking:
  vehicle: {mass: 1.6, inertia: [0.04, 0.05, 0.1], arm_length: 0.25, k_f: 9.0e-6,
            k_m_ratio: 0.02, omega_max: 900, cant_deg: 20, dihedral_deg: 5, rotors: 8,
            gravity: 9.8}
  gains: {k1: 2, k2: 2.5, k3: 7, k4: 9, ki: 0.5, integral_limit: 0.5}
  robust_gains: {k1: 5, k2: 5, k3: 9, k4: 9, ki: 3, integral_limit: 2}
  robust: true
  saturation: clamp
  dt: 0.002
  log_interval: 0.02
  start: at_rest
  hold_time: 1.5
  settle_time: 4
  mismatch: {mass_scale: 1.1, inertia_scale: 1.2, rotor_lag: 0.025, drag: 0.1}
  tilt: {enabled: false, margin: 0.5, max_angle_deg: 25, bandwidth: 15}
  feasibility: {max_error: 0.3, divergence_error: 5}
)";
  core::Config root = core::Config::from_string(yaml, "test.yaml");
  core::Config node = root.child("tracking");
  const TrackingConfig cfg = load_tracking_config(node);
  EXPECT_NO_THROW(root.finish());
  EXPECT_EQ(cfg.vehicle.mass, 1.6);
  EXPECT_EQ(cfg.vehicle.inertia_diag(2), 0.1);
  EXPECT_EQ(cfg.vehicle.rotors, 8);
  EXPECT_EQ(cfg.vehicle.dihedral_deg, 5.0);
  EXPECT_EQ(cfg.gains.k4, 9.0);
  EXPECT_EQ(cfg.robust_gains.integral_limit, 2.0);
  EXPECT_EQ(cfg.active_gains().k1, 5.0);
  EXPECT_EQ(cfg.saturation, SaturationMode::kClamp);
  EXPECT_EQ(cfg.dt, 0.002);
  EXPECT_EQ(cfg.log_interval, 0.02);
  EXPECT_EQ(cfg.start, StartMode::kAtRest);
  EXPECT_EQ(cfg.hold_time, 1.5);
  EXPECT_EQ(cfg.settle_time, 4.0);
  EXPECT_EQ(cfg.mismatch.inertia_scale, 1.2);
  EXPECT_EQ(cfg.mismatch.rotor_lag, 0.025);
  EXPECT_FALSE(cfg.tilt.enabled);
  EXPECT_EQ(cfg.tilt.bandwidth, 15.0);
  EXPECT_EQ(cfg.max_error, 0.3);
  EXPECT_EQ(cfg.divergence_error, 5.0);
  const std::string resolved = root.resolved_yaml();
  for (const char* key : {"k_m_ratio", "integral_limit", "log_interval", "rotor_lag",
                          "max_angle_deg", "divergence_error", "saturation"})
    EXPECT_NE(resolved.find(key), std::string::npos) << key;
}

TEST(TrackingConfig, UnknownKeyIsAnErrorNamingIt) {
  const std::string e = error_of("tracking:\n  gains: {k1: 3, k5: 2}\n");
  EXPECT_NE(e.find("tracking.gains.k5: unknown key"), std::string::npos) << e;
  const std::string top = error_of("tracking:\n  step_size: 0.001\n");
  EXPECT_NE(top.find("tracking.step_size: unknown key"), std::string::npos) << top;
}

TEST(TrackingConfig, BadValuesAreErrorsNamingTheKey) {
  const std::pair<const char*, const char*> cases[] = {
      {"tracking:\n  vehicle: {mass: -1}\n", "tracking.vehicle.mass: expected a value > 0"},
      {"tracking:\n  vehicle: {inertia: [0.1, 0.2]}\n", "tracking.vehicle.inertia: expected 3"},
      {"tracking:\n  vehicle: {rotors: 4}\n",
       "tracking.vehicle.rotors: expected a value in [6, 12]"},
      {"tracking:\n  vehicle: {cant_deg: 0}\n", "tracking.vehicle: "},
      {"tracking:\n  vehicle: {omega_max: 300}\n", "cannot hover"},
      {"tracking:\n  gains: {k3: 0}\n", "tracking.gains.k3: expected a value > 0"},
      {"tracking:\n  start: sideways\n", "tracking.start: expected one of {on_reference, at_rest}"},
      {"tracking:\n  saturation: drop\n", "tracking.saturation: expected one of"},
      {"tracking:\n  dt: 0\n", "tracking.dt: expected a value in (0, 0.01]"},
      {"tracking:\n  log_interval: 0.0005\n", "tracking.log_interval: expected a value >= dt"},
      {"tracking:\n  robust: maybe\n", "tracking.robust: expected a boolean"},
      {"tracking:\n  mismatch: {rotor_lag: -0.1}\n", "tracking.mismatch.rotor_lag"},
      {"tracking:\n  tilt: {margin: 1.5}\n", "tracking.tilt.margin: expected a value in (0, 1]"},
      {"tracking:\n  tilt: {bandwidth: 500}\n", "tracking.tilt.bandwidth: expected bandwidth"},
      {"tracking:\n  feasibility: {max_error: 2, divergence_error: 1}\n",
       "tracking.feasibility.divergence_error: expected a value >= max_error"},
  };
  for (const auto& [yaml, words] : cases) {
    const std::string e = error_of(yaml);
    EXPECT_NE(e.find(words), std::string::npos) << "yaml:\n" << yaml << "error: " << e;
  }
}

}  // namespace
}  // namespace sacher::control
