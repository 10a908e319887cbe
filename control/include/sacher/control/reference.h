#pragma once
// Smooth references from the planner's 10 Hz path (hexarotor.md, "References from the 10 Hz
// path"): one clamped C2 cubic spline per channel (x, y, z, unwrapped psi) through every
// sample, end slopes equal to the first and last chords, the reference held after the end.
#include <vector>

#include "sacher/control/backstepping.h"

namespace sacher::control {

/// One planner sample: time [s], position in W (z up) [m], heading psi [rad] (may be wrapped).
struct PathSample {
  double t, x, y, z, psi;
};

/// Value and first two derivatives of a spline at one time.
struct SplineValue {
  double value, rate, acceleration;
};

/// A clamped cubic spline y(t) with given end slopes, C2 inside; held constant outside the knots.
class CubicSpline {
 public:
  /// Knots `t` (strictly increasing, >= 2) and values `y`; `slope_start`, `slope_end` are y' at
  /// the ends. Throws Error on mismatched sizes or non-increasing times.
  CubicSpline(std::vector<double> t, const std::vector<double>& y, double slope_start,
              double slope_end);
  /// y, y', y'' at `t`; before the first knot and after the last: (end value, 0, 0).
  SplineValue evaluate(double t) const;
  /// The interval i with t_i <= t < t_i+1 (the last knot belongs to the last interval), for
  /// evaluating several splines on the same knots with one search.
  size_t interval(double t) const;
  /// y, y', y'' at `t` inside interval `i` (as evaluate(), with the search done).
  SplineValue evaluate_in(size_t i, double t) const;
  double start_time() const { return t_.front(); }
  double end_time() const { return t_.back(); }

 private:
  std::vector<double> t_;
  // Per interval i: y = c0 + c1 s + c2 s^2 + c3 s^3 with s = t - t_i.
  std::vector<double> c0_, c1_, c2_, c3_;
  double y_end_;
};

/// Unwraps a heading sequence: each step is taken as the wrapped difference, so the result is
/// continuous and starts at psi[0] unchanged.
std::vector<double> unwrap_angles(const std::vector<double>& psi);

/// The tracking reference of a planner path: p_d, v_d, a_d from x, y, z splines, psi_d and its
/// two derivatives from the unwrapped psi spline, phi_d = theta_d = 0 (level body).
class PathReference {
 public:
  /// Throws Error when the path has < 2 samples, non-increasing times or non-finite values.
  explicit PathReference(const std::vector<PathSample>& path);
  /// The reference at time `t` [s] (held before the first and after the last sample).
  TrackingReference at(double t) const;
  double start_time() const { return x_.start_time(); }
  double end_time() const { return x_.end_time(); }

 private:
  static CubicSpline make_channel(const std::vector<double>& t, const std::vector<double>& y);
  CubicSpline x_, y_, z_, psi_;
};

}  // namespace sacher::control
