// The tracking stage: config, closed-loop flight, metrics, verdict and output files; see
// tracking.h and hexarotor.md.
#include "sacher/control/tracking.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "sacher/core/check.h"
#include "sacher/core/csv.h"
#include "sacher/core/files.h"

namespace sacher::control {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kRadToDeg = 180.0 / kPi;

BacksteppingGains load_gains(core::Config node, const BacksteppingGains& defaults) {
  BacksteppingGains g;
  g.k1 = node.get("k1", defaults.k1, core::greater_than(0.0));
  g.k2 = node.get("k2", defaults.k2, core::greater_than(0.0));
  g.k3 = node.get("k3", defaults.k3, core::greater_than(0.0));
  g.k4 = node.get("k4", defaults.k4, core::greater_than(0.0));
  g.ki = node.get("ki", defaults.ki, core::at_least(0.0));
  g.integral_limit = node.get("integral_limit", defaults.integral_limit, core::at_least(0.0));
  return g;
}

// printf-style formatting for the messages and the report.
std::string fmt(const char* format, double value) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, format, value);
  return buffer;
}

}  // namespace

TrackingConfig load_tracking_config(core::Config& node) {
  TrackingConfig cfg;
  const TrackingConfig defaults;

  core::Config vehicle = node.child("vehicle");
  VehicleParams& v = cfg.vehicle;
  v.mass = vehicle.get("mass", defaults.vehicle.mass, core::greater_than(0.0));
  const std::vector<double> inertia = vehicle.get(
      "inertia",
      std::vector<double>{defaults.vehicle.inertia_diag(0), defaults.vehicle.inertia_diag(1),
                          defaults.vehicle.inertia_diag(2)},
      core::greater_than(0.0));
  if (inertia.size() != 3)
    vehicle.fail("inertia",
                 "expected 3 values (the diagonal of J), got " + std::to_string(inertia.size()));
  v.inertia_diag = {inertia[0], inertia[1], inertia[2]};
  v.arm_length = vehicle.get("arm_length", defaults.vehicle.arm_length, core::greater_than(0.0));
  v.k_f = vehicle.get("k_f", defaults.vehicle.k_f, core::greater_than(0.0));
  v.k_m_ratio = vehicle.get("k_m_ratio", defaults.vehicle.k_m_ratio, core::at_least(0.0));
  v.omega_max = vehicle.get("omega_max", defaults.vehicle.omega_max, core::greater_than(0.0));
  v.cant_deg = vehicle.get("cant_deg", defaults.vehicle.cant_deg, core::in_range(-80.0, 80.0));
  v.dihedral_deg =
      vehicle.get("dihedral_deg", defaults.vehicle.dihedral_deg, core::in_range(-80.0, 80.0));
  v.rotors = vehicle.get("rotors", defaults.vehicle.rotors, core::in_range(6, kMaxRotors));
  v.gravity = vehicle.get("gravity", defaults.vehicle.gravity, core::greater_than(0.0));
  // The geometry must give every wrench, and hover must lie within the rotor range.
  try {
    const MultirotorModel model(v);
    const RotorVector hover = model.allocation_inverse().col(2) * v.mass * v.gravity;
    SACHER_CHECK(hover.minCoeff() >= 0.0 && hover.maxCoeff() <= model.u_max(),
                 "the vehicle cannot hover with rotor speeds in [0, omega_max]");
  } catch (const core::Error& e) {
    vehicle.fail("", e.what());
  }

  cfg.gains = load_gains(node.child("gains"), defaults.gains);
  cfg.robust_gains = load_gains(node.child("robust_gains"), defaults.robust_gains);
  cfg.robust = node.get("robust", defaults.robust);
  const std::string saturation = node.get("saturation", std::string("shrink_sideways"),
                                          core::one_of({"shrink_sideways", "clamp"}));
  cfg.saturation =
      (saturation == "clamp") ? SaturationMode::kClamp : SaturationMode::kShrinkSideways;
  // The gains and the 1 kHz default assume a control rate of 100 Hz or more.
  cfg.dt = node.get("dt", defaults.dt, core::in_open_closed(0.0, 0.01));
  cfg.log_interval = node.get("log_interval", defaults.log_interval, core::greater_than(0.0));
  if (cfg.log_interval < cfg.dt)
    node.fail("log_interval", "expected a value >= dt = " + fmt("%g", cfg.dt) + ", got " +
                                  fmt("%g", cfg.log_interval));
  const std::string start =
      node.get("start", std::string("on_reference"), core::one_of({"on_reference", "at_rest"}));
  cfg.start = (start == "at_rest") ? StartMode::kAtRest : StartMode::kOnReference;
  cfg.hold_time = node.get("hold_time", defaults.hold_time, core::at_least(0.0));
  cfg.settle_time = node.get("settle_time", defaults.settle_time, core::at_least(0.0));

  core::Config mismatch = node.child("mismatch");
  cfg.mismatch.mass_scale =
      mismatch.get("mass_scale", defaults.mismatch.mass_scale, core::greater_than(0.0));
  cfg.mismatch.inertia_scale =
      mismatch.get("inertia_scale", defaults.mismatch.inertia_scale, core::greater_than(0.0));
  cfg.mismatch.rotor_lag =
      mismatch.get("rotor_lag", defaults.mismatch.rotor_lag, core::at_least(0.0));
  cfg.mismatch.drag = mismatch.get("drag", defaults.mismatch.drag, core::at_least(0.0));

  core::Config tilt = node.child("tilt");
  cfg.tilt.enabled = tilt.get("enabled", defaults.tilt.enabled);
  cfg.tilt.margin = tilt.get("margin", defaults.tilt.margin, core::in_open_closed(0.0, 1.0));
  cfg.tilt.max_angle_deg =
      tilt.get("max_angle_deg", defaults.tilt.max_angle_deg, core::in_open_closed(0.0, 60.0));
  cfg.tilt.bandwidth = tilt.get("bandwidth", defaults.tilt.bandwidth, core::greater_than(0.0));
  // The filter is stepped by explicit (semi-implicit) Euler: keep w dt well inside stability.
  if (cfg.tilt.bandwidth * cfg.dt > 0.2)
    tilt.fail("bandwidth", "expected bandwidth * dt <= 0.2 (stable command filter), got " +
                               fmt("%g", cfg.tilt.bandwidth) + " * " + fmt("%g", cfg.dt));

  core::Config feasibility = node.child("feasibility");
  cfg.max_error = feasibility.get("max_error", defaults.max_error, core::greater_than(0.0));
  cfg.divergence_error =
      feasibility.get("divergence_error", defaults.divergence_error, core::greater_than(0.0));
  if (cfg.divergence_error < cfg.max_error)
    feasibility.fail("divergence_error",
                     "expected a value >= max_error = " + fmt("%g", cfg.max_error) + ", got " +
                         fmt("%g", cfg.divergence_error));
  return cfg;
}

TrackingResult track_path(const std::vector<PathSample>& path, const TrackingConfig& cfg) {
  SACHER_CHECK(cfg.dt > 0.0 && cfg.log_interval >= cfg.dt,
               "tracking needs dt > 0 and log_interval >= dt, got dt = "
                   << cfg.dt << ", log_interval = " << cfg.log_interval);
  const auto wall_start = std::chrono::steady_clock::now();
  const PathReference reference(path);
  const MultirotorModel model(cfg.vehicle);
  const BacksteppingGains& gains = cfg.active_gains();
  const BacksteppingController controller(cfg.vehicle.mass, model.inertia(), cfg.vehicle.gravity,
                                          gains);
  const Plant plant(model, cfg.mismatch);
  const double mass = cfg.vehicle.mass;
  const double g = cfg.vehicle.gravity;

  TrackingResult result;
  result.config = cfg;
  result.rotor_count = model.rotor_count();
  TrackingMetrics& metrics = result.metrics;
  FeasibilityVerdict& verdict = result.feasibility;

  const double t0 = reference.start_time();
  const long long steps = std::llround((reference.end_time() - t0 + cfg.hold_time) / cfg.dt);
  const long long log_stride = std::max(1LL, std::llround(cfg.log_interval / cfg.dt));
  result.rows.reserve(static_cast<size_t>(steps / log_stride + 2));

  // Initial state.
  const TrackingReference ref0 = reference.at(t0);
  PlantState state;
  state.body.p_WB = ref0.p_d;
  state.body.q_WB = Eigen::Quaterniond(Eigen::AngleAxisd(ref0.eta_d(2), Eigen::Vector3d::UnitZ()));
  if (cfg.start == StartMode::kOnReference) {
    state.body.v_WB = ref0.v_d;
    state.body.w_WB_B = Eigen::Vector3d(0.0, 0.0, ref0.eta_d_dot(2));
  }
  state.omega = (model.allocation_inverse().col(2) * mass * g).cwiseMax(0.0).cwiseSqrt();

  Eigen::Vector3d chi = Eigen::Vector3d::Zero();
  TiltFilter tilt_filter(cfg.tilt.bandwidth);
  AllocationWorkspace allocation;
  // The flown heading is logged unwrapped, on the reference's branch, so both plot as one line.
  const double psi_start = euler_zyx_from_rotation(state.body.q_WB.toRotationMatrix())(2);
  double psi_measured_prev = psi_start;
  double psi_flown = ref0.eta_d(2) + wrap_angle(psi_start - ref0.eta_d(2));
  double sum_sq_error = 0.0;
  long long error_samples = 0;
  bool saturated_since_row = false;
  double worst_ratio = -1.0;
  long long steps_after_settle = 0;
  long long saturated_after_settle = 0;
  TiltParams needed_tilt_params;  // the tilt that exactly fits the level capacity
  needed_tilt_params.margin = 1.0;
  needed_tilt_params.max_angle_deg = 89.0;

  for (long long k = 0; k <= steps; ++k) {
    const double t = t0 + static_cast<double>(k) * cfg.dt;
    TrackingReference ref = reference.at(t);
    const RigidBodyState& body = state.body;
    const Eigen::Matrix3d R = body.q_WB.toRotationMatrix();
    const double psi_measured = std::atan2(R(1, 0), R(0, 0));  // psi of eta (ZYX)
    psi_flown += wrap_angle(psi_measured - psi_measured_prev);
    psi_measured_prev = psi_measured;

    // Errors, divergence guard.
    const Eigen::Vector3d e_p = body.p_WB - ref.p_d;
    const double error = e_p.norm();
    const bool finite = body.p_WB.allFinite() && body.v_WB.allFinite() &&
                        body.q_WB.coeffs().allFinite() && body.w_WB_B.allFinite();
    if (!finite || !(error <= cfg.divergence_error)) {
      verdict.diverged = true;
      verdict.feasible = false;
      verdict.message =
          "tracking diverged at t = " + fmt("%.3f", t) + " s (position error " +
          (finite ? fmt("%.3g", error) + " m" : std::string("not finite")) +
          " > tracking.feasibility.divergence_error = " + fmt("%g", cfg.divergence_error) +
          " m); the flight was stopped";
      break;
    }
    const double yaw_error = wrap_angle(psi_measured - ref.eta_d(2));
    sum_sq_error += error * error;
    ++error_samples;
    metrics.max_position_error = std::max(metrics.max_position_error, error);
    const bool settled = t - t0 >= cfg.settle_time - 1e-9;
    if (settled)
      metrics.max_position_error_after_settle =
          std::max(metrics.max_position_error_after_settle, error);
    metrics.max_yaw_error_deg =
        std::max(metrics.max_yaw_error_deg, std::abs(yaw_error) * kRadToDeg);
    metrics.max_tilt_deg =
        std::max(metrics.max_tilt_deg, std::acos(std::clamp(R(2, 2), -1.0, 1.0)) * kRadToDeg);
    metrics.flown_time = t - t0;

    // What the reference asks of a level body at psi_d (vehicle model, zero torque).
    {
      const Eigen::Vector3d force = mass * (ref.a_d + g * Eigen::Vector3d::UnitZ());
      const double c = std::cos(ref.eta_d(2)), s = std::sin(ref.eta_d(2));
      const Eigen::Vector2d side(c * force(0) + s * force(1), -s * force(0) + c * force(1));
      const double need = side.norm();
      const double available = need > 0.0
                                   ? model.side_force_capacity(side / need, force(2))
                                   : model.side_force_capacity(Eigen::Vector2d::UnitX(), force(2));
      const double ratio = available > 0.0 ? need / available : (need > 0.0 ? HUGE_VAL : 0.0);
      if (ratio > worst_ratio) {
        worst_ratio = ratio;
        verdict.worst_time = t;
        verdict.needed_side_accel = need / mass;
        verdict.available_side_accel = available / mass;
      }
      if (ratio > 1.0) {
        const Eigen::Vector2d tilt = tilt_command(model, force, ref.eta_d(2), needed_tilt_params);
        const double angle = std::acos(std::cos(tilt(0)) * std::cos(tilt(1))) * kRadToDeg;
        if (angle > verdict.needed_tilt_deg) {
          verdict.needed_tilt_deg = angle;
          verdict.needed_tilt_time = t;
        }
      }
    }

    // Control: tilt command from the position law, then the full backstepping law.
    const Eigen::Vector3d force_W = controller.force_W(body, ref, chi);
    const Eigen::Vector2d raw_tilt = tilt_command(model, force_W, psi_measured, cfg.tilt);
    const Eigen::Vector2d tilt_acceleration = tilt_filter.acceleration(raw_tilt);
    ref.eta_d.head<2>() = tilt_filter.angle();
    ref.eta_d_dot.head<2>() = tilt_filter.rate();
    ref.eta_d_ddot.head<2>() = tilt_acceleration;
    const ControlOutput control = controller.update(body, ref, chi);
    model.allocate(control.wrench_B, allocation, cfg.saturation);
    if (k < steps) {
      ++metrics.steps;
      if (allocation.saturated) {
        ++metrics.saturated_steps;
        saturated_since_row = true;
      }
      if (settled) {
        ++steps_after_settle;
        if (allocation.saturated) ++saturated_after_settle;
      }
    }

    if (k % log_stride == 0) {
      TrackingRow row;
      row.t = t;
      row.x_ref = ref.p_d(0);
      row.y_ref = ref.p_d(1);
      row.z_ref = ref.p_d(2);
      row.psi_ref = ref.eta_d(2);
      row.x = body.p_WB(0);
      row.y = body.p_WB(1);
      row.z = body.p_WB(2);
      row.psi = psi_flown;
      row.ex = e_p(0);
      row.ey = e_p(1);
      row.ez = e_p(2);
      row.epsi = yaw_error;
      row.omega.assign(allocation.omega.data(), allocation.omega.data() + allocation.omega.size());
      row.saturated = saturated_since_row || allocation.saturated;
      saturated_since_row = false;
      result.rows.push_back(std::move(row));
    }
    if (k == steps) break;

    plant.step(state, allocation.omega, cfg.dt);
    if (gains.ki > 0.0) chi = controller.integrate(chi, control.e_p, cfg.dt);
    tilt_filter.step(raw_tilt, cfg.dt);
  }

  metrics.rms_position_error =
      error_samples > 0 ? std::sqrt(sum_sq_error / static_cast<double>(error_samples)) : 0.0;
  metrics.saturated_fraction = metrics.steps > 0 ? static_cast<double>(metrics.saturated_steps) /
                                                       static_cast<double>(metrics.steps)
                                                 : 0.0;
  metrics.saturated_fraction_after_settle =
      steps_after_settle > 0
          ? static_cast<double>(saturated_after_settle) / static_cast<double>(steps_after_settle)
          : 0.0;

  // Verdict.
  verdict.needs_tilt = worst_ratio > 1.0;
  const std::string need_text = fmt("%.2f", verdict.needed_side_accel) +
                                " m/s^2 sideways at t = " + fmt("%.2f", verdict.worst_time) +
                                " s, the level body gives " +
                                fmt("%.2f", verdict.available_side_accel) + " m/s^2";
  const std::string tilt_text = fmt("%.1f", verdict.needed_tilt_deg) +
                                " deg of tilt at t = " + fmt("%.2f", verdict.needed_tilt_time) +
                                " s";
  if (verdict.diverged) {
    if (verdict.needs_tilt) verdict.message += "; the path needs up to " + need_text;
  } else if (verdict.needs_tilt && !cfg.tilt.enabled) {
    verdict.feasible = false;
    verdict.message = "infeasible for this vehicle with a level body: the path needs " + need_text +
                      " (tracking.tilt.enabled is false); max position error " +
                      fmt("%.3g", metrics.max_position_error) + " m";
  } else if (verdict.needs_tilt && verdict.needed_tilt_deg > cfg.tilt.max_angle_deg) {
    verdict.feasible = false;
    verdict.message =
        "infeasible for this vehicle: the path needs " + need_text + " and " + tilt_text +
        ", beyond tracking.tilt.max_angle_deg = " + fmt("%g", cfg.tilt.max_angle_deg) +
        " deg; max position error " + fmt("%.3g", metrics.max_position_error) + " m";
  } else if (metrics.max_position_error_after_settle > cfg.max_error) {
    verdict.feasible = false;
    verdict.message = "infeasible for this vehicle: position error " +
                      fmt("%.3g", metrics.max_position_error_after_settle) +
                      " m after t = " + fmt("%g", cfg.settle_time) +
                      " s exceeds tracking.feasibility.max_error = " + fmt("%g", cfg.max_error) +
                      " m (sideways need peaks at " + need_text + ")";
  } else if (verdict.needs_tilt) {
    verdict.feasible = true;
    verdict.message = "feasible by tilting the body (up to " + fmt("%.1f", metrics.max_tilt_deg) +
                      " deg flown): the path needs " + need_text + " and " + tilt_text;
  } else {
    verdict.feasible = true;
    verdict.message = "feasible with a level body: sideways need peaks at " +
                      fmt("%.2f", verdict.needed_side_accel) + " of " +
                      fmt("%.2f", verdict.available_side_accel) +
                      " m/s^2 (t = " + fmt("%.2f", verdict.worst_time) + " s)";
  }
  if (verdict.feasible && metrics.saturated_steps > 0) {
    verdict.message += "; " + fmt("%.2f", 100.0 * metrics.saturated_fraction) +
                       " % of the steps saturated the rotors (" +
                       fmt("%.2f", 100.0 * metrics.saturated_fraction_after_settle) +
                       " % after t = " + fmt("%g", cfg.settle_time) + " s)";
  }
  metrics.wall_time_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  return result;
}

void write_tracking_csv(const std::string& path, const TrackingResult& result) {
  std::string text = "t,x_ref,y_ref,z_ref,psi_ref,x,y,z,psi,ex,ey,ez,epsi";
  for (int i = 1; i <= result.rotor_count; ++i) text += ",omega_" + std::to_string(i);
  text += ",saturated\n";
  for (const TrackingRow& r : result.rows) {
    SACHER_DEMAND(static_cast<int>(r.omega.size()) == result.rotor_count,
                  "row has " << r.omega.size() << " rotor speeds, expected " << result.rotor_count);
    for (double value : {r.t, r.x_ref, r.y_ref, r.z_ref, r.psi_ref, r.x, r.y, r.z, r.psi, r.ex,
                         r.ey, r.ez, r.epsi}) {
      text += core::format_number(value);
      text += ',';
    }
    for (double w : r.omega) {
      text += core::format_number(w);
      text += ',';
    }
    text += r.saturated ? "1\n" : "0\n";
  }
  core::write_file_atomic(path, text);
}

void write_tracking_md(const std::string& path, const TrackingResult& result) {
  const TrackingMetrics& m = result.metrics;
  const TrackingConfig& c = result.config;
  const BacksteppingGains& g = c.active_gains();
  std::ostringstream md;
  md << "# Tracking (Fig. 4)\n\n";
  md << "**Verdict:** " << (result.feasibility.feasible ? "feasible" : "INFEASIBLE") << " - "
     << result.feasibility.message << "\n\n";
  md << "| metric | value |\n|---|---|\n";
  md << "| RMS position error | " << fmt("%.4g", m.rms_position_error * 1e3) << " mm |\n";
  md << "| max position error | " << fmt("%.4g", m.max_position_error * 1e3) << " mm |\n";
  md << "| max position error after " << fmt("%g", c.settle_time) << " s | "
     << fmt("%.4g", m.max_position_error_after_settle * 1e3) << " mm |\n";
  md << "| max yaw error | " << fmt("%.4g", m.max_yaw_error_deg) << " deg |\n";
  md << "| saturated steps | " << m.saturated_steps << " of " << m.steps << " ("
     << fmt("%.2f", 100.0 * m.saturated_fraction) << " %; "
     << fmt("%.2f", 100.0 * m.saturated_fraction_after_settle) << " % after "
     << fmt("%g", c.settle_time) << " s) |\n";
  md << "| max body tilt | " << fmt("%.3g", m.max_tilt_deg) << " deg |\n";
  // The simulation's wall time is a measurement of the machine, not of the flight: the caller
  // prints it, and the file stays what the path and the config make it.
  md << "| flown time | " << fmt("%.3f", m.flown_time) << " s |\n\n";
  md << "Vehicle: " << result.rotor_count << " rotors, m = " << c.vehicle.mass
     << " kg, cant = " << c.vehicle.cant_deg << " deg, omega_max = " << c.vehicle.omega_max
     << " rad/s, saturation "
     << (c.saturation == SaturationMode::kClamp ? "clamp" : "shrink_sideways") << ". Gains ("
     << (c.robust ? "robust" : "plain") << "): k1 = " << g.k1 << ", k2 = " << g.k2
     << ", k3 = " << g.k3 << ", k4 = " << g.k4 << ", ki = " << g.ki << ". RK4 at dt = " << c.dt
     << " s, start " << (c.start == StartMode::kAtRest ? "at rest" : "on the reference")
     << ". Plant mismatch: mass x" << c.mismatch.mass_scale << ", inertia x"
     << c.mismatch.inertia_scale << ", rotor lag " << c.mismatch.rotor_lag << " s, drag "
     << c.mismatch.drag << " N s/m. Tilting " << (c.tilt.enabled ? "on" : "off") << ".\n";
  core::write_file_atomic(path, md.str());
}

}  // namespace sacher::control
