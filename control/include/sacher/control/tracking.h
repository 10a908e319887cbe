#pragma once
// The tracking stage (paper Sec. 3.1, Fig. 4): the planner's 10 Hz path (x, y, z, psi) is turned
// into spline references and flown by the tilted hexarotor under backstepping control, simulated
// by RK4 at 1 kHz. The result is a time series (tracking.csv), metrics and a feasibility verdict
// (tracking.md). Every number is a key of the `tracking` config mapping (hexarotor.md defaults).
#include <string>
#include <vector>

#include "sacher/control/backstepping.h"
#include "sacher/control/multirotor.h"
#include "sacher/control/plant.h"
#include "sacher/control/reference.h"
#include "sacher/control/tilt.h"
#include "sacher/core/config.h"

namespace sacher::control {

/// How the flight starts.
enum class StartMode {
  kOnReference,  ///< p = p_d(0), v = v_d(0), level with psi_d(0), w = [0, 0, psi_d'(0)]
  kAtRest,       ///< p = p_d(0), v = 0, level with psi_d(0), w = 0
};

/// Every setting of the tracking stage (YAML mapping `tracking`, keys in load_tracking_config).
struct TrackingConfig {
  VehicleParams vehicle;                                     ///< tracking.vehicle
  BacksteppingGains gains;                                   ///< tracking.gains (plain law)
  BacksteppingGains robust_gains = control::robust_gains();  ///< tracking.robust_gains
  bool robust = false;  ///< tracking.robust: fly with robust_gains instead of gains
  /// tracking.saturation: shrink_sideways (hexarotor.md) | clamp
  SaturationMode saturation = SaturationMode::kShrinkSideways;
  double dt = 0.001;           ///< tracking.dt: RK4 and control period [s]
  double log_interval = 0.01;  ///< tracking.log_interval: time between logged rows [s]
  StartMode start = StartMode::kOnReference;  ///< tracking.start: on_reference | at_rest
  double hold_time = 0.0;    ///< tracking.hold_time: flight past the last sample [s]
  double settle_time = 5.0;  ///< tracking.settle_time: start of the "after settling" max [s]
  PlantMismatch mismatch;    ///< tracking.mismatch
  TiltParams tilt;           ///< tracking.tilt
  double max_error = 0.2;    ///< tracking.feasibility.max_error: allowed error after settling [m]
  double divergence_error = 10.0;  ///< tracking.feasibility.divergence_error: flight stops [m]

  /// The gains flown: robust_gains when `robust`, else gains.
  const BacksteppingGains& active_gains() const { return robust ? robust_gains : gains; }
};

/// Reads `node`, the `tracking` mapping (e.g. root.child("tracking")), with hexarotor.md
/// defaults; throws core::Error naming the key for a bad value. Call finish() on the root after.
///
/// Keys: vehicle.{mass, inertia [3], arm_length, k_f, k_m_ratio, omega_max, cant_deg,
/// dihedral_deg, rotors, gravity}, gains.{k1, k2, k3, k4, ki, integral_limit}, robust_gains.{same},
/// robust, saturation, dt, log_interval, start, hold_time, settle_time,
/// mismatch.{mass_scale, inertia_scale, rotor_lag, drag},
/// tilt.{enabled, margin, max_angle_deg, bandwidth},
/// feasibility.{max_error, divergence_error}.
TrackingConfig load_tracking_config(core::Config& node);

/// One logged instant of the flight.
struct TrackingRow {
  double t;                             ///< time [s]
  double x_ref, y_ref, z_ref, psi_ref;  ///< reference [m, rad] (psi unwrapped)
  double x, y, z, psi;                  ///< flown [m, rad] (psi unwrapped, continuous)
  double ex, ey, ez, epsi;              ///< flown - reference [m, rad] (epsi wrapped)
  std::vector<double> omega;            ///< rotor speed commands [rad/s]: [N]
  bool saturated;  ///< some allocation since the previous row had to shrink or clamp
};

/// Error and saturation figures of one flight (errors measured at every integration step).
struct TrackingMetrics {
  double rms_position_error = 0.0;               ///< RMS of |p - p_d| [m]
  double max_position_error = 0.0;               ///< max |p - p_d| [m]
  double max_position_error_after_settle = 0.0;  ///< max |p - p_d| from settle_time on [m]
  double max_yaw_error_deg = 0.0;                ///< max |wrap(psi - psi_d)| [deg]
  double saturated_fraction = 0.0;               ///< saturated_steps / steps
  double saturated_fraction_after_settle = 0.0;  ///< the same from settle_time on
  long long steps = 0;                           ///< control steps flown
  long long saturated_steps = 0;                 ///< steps whose allocation saturated
  double max_tilt_deg = 0.0;  ///< largest angle of the body z-axis to vertical [deg]
  double flown_time = 0.0;    ///< simulated time [s]
  double wall_time_s = 0.0;   ///< wall-clock time of the simulation [s]
};

/// Whether this vehicle can fly the path, and if not, where and why.
struct FeasibilityVerdict {
  /// Tracked within max_error after settling, the needed tilt within the limit (none where
  /// tilting is off), and no divergence.
  bool feasible = true;
  bool needs_tilt = false;  ///< the path asks for more sideways force than the level body gives
  bool diverged = false;    ///< the flight was stopped (non-finite or error > divergence_error)
  double worst_time = 0.0;  ///< time of the largest need/capacity ratio of the reference [s]
  double needed_side_accel = 0.0;     ///< sideways acceleration needed there [m/s^2]
  double available_side_accel = 0.0;  ///< what the level body gives there [m/s^2]
  double needed_tilt_deg = 0.0;       ///< largest body tilt the reference needs (no margin) [deg]
  double needed_tilt_time = 0.0;      ///< when it needs it [s]
  std::string message;                ///< one plain sentence for the report
};

/// The flight: logged rows, metrics, verdict and the settings used.
struct TrackingResult {
  std::vector<TrackingRow> rows;
  TrackingMetrics metrics;
  FeasibilityVerdict feasibility;
  TrackingConfig config;
  int rotor_count = 0;
};

/// Flies `path` (planner samples, world z up, psi possibly wrapped) with `cfg`. Throws
/// core::Error for a path with < 2 samples, non-increasing times or non-finite values.
TrackingResult track_path(const std::vector<PathSample>& path, const TrackingConfig& cfg);

/// Writes tracking.csv: t, x_ref, y_ref, z_ref, psi_ref, x, y, z, psi, ex, ey, ez, epsi,
/// omega_1..omega_N, saturated (atomically).
void write_tracking_csv(const std::string& path, const TrackingResult& result);
/// Writes tracking.md: metrics, verdict and the main settings (atomically).
void write_tracking_md(const std::string& path, const TrackingResult& result);

}  // namespace sacher::control
