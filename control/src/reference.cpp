// Clamped cubic spline references (hexarotor.md, "References from the 10 Hz path").
#include "sacher/control/reference.h"

#include <algorithm>
#include <cmath>

#include "sacher/core/check.h"

namespace sacher::control {

CubicSpline::CubicSpline(std::vector<double> t, const std::vector<double>& y, double slope_start,
                         double slope_end)
    : t_(std::move(t)) {
  const size_t count = t_.size();
  SACHER_CHECK(count >= 2, "a spline needs at least 2 knots, got " << count);
  SACHER_CHECK(y.size() == count,
               "spline has " << count << " knot times but " << y.size() << " values");
  for (size_t i = 0; i + 1 < count; ++i)
    SACHER_CHECK(t_[i + 1] > t_[i], "spline knot times must increase strictly, got t["
                                        << i << "] = " << t_[i] << ", t[" << i + 1
                                        << "] = " << t_[i + 1]);

  // Second derivatives M_i from the clamped tridiagonal system (Thomas algorithm):
  //   h_{i-1} M_{i-1} + 2 (h_{i-1} + h_i) M_i + h_i M_{i+1} = 6 (d_i - d_{i-1}),  d_i = chord
  //   slope, 2 h_0 M_0 + h_0 M_1 = 6 (d_0 - y'_0),  h_{n-1} M_{n-1} + 2 h_{n-1} M_n = 6 (y'_n -
  //   d_{n-1}).
  const size_t n = count - 1;
  std::vector<double> h(n), d(n);
  for (size_t i = 0; i < n; ++i) {
    h[i] = t_[i + 1] - t_[i];
    d[i] = (y[i + 1] - y[i]) / h[i];
  }
  std::vector<double> lower(count, 0.0), diag(count), upper(count, 0.0), rhs(count);
  diag[0] = 2.0 * h[0];
  upper[0] = h[0];
  rhs[0] = 6.0 * (d[0] - slope_start);
  for (size_t i = 1; i < n; ++i) {
    lower[i] = h[i - 1];
    diag[i] = 2.0 * (h[i - 1] + h[i]);
    upper[i] = h[i];
    rhs[i] = 6.0 * (d[i] - d[i - 1]);
  }
  lower[n] = h[n - 1];
  diag[n] = 2.0 * h[n - 1];
  rhs[n] = 6.0 * (slope_end - d[n - 1]);
  for (size_t i = 1; i < count; ++i) {
    const double factor = lower[i] / diag[i - 1];
    diag[i] -= factor * upper[i - 1];
    rhs[i] -= factor * rhs[i - 1];
  }
  std::vector<double> M(count);
  M[n] = rhs[n] / diag[n];
  for (size_t i = n; i-- > 0;) M[i] = (rhs[i] - upper[i] * M[i + 1]) / diag[i];

  c0_.resize(n);
  c1_.resize(n);
  c2_.resize(n);
  c3_.resize(n);
  for (size_t i = 0; i < n; ++i) {
    c0_[i] = y[i];
    c1_[i] = d[i] - h[i] * (2.0 * M[i] + M[i + 1]) / 6.0;
    c2_[i] = 0.5 * M[i];
    c3_[i] = (M[i + 1] - M[i]) / (6.0 * h[i]);
  }
  y_end_ = y[n];
}

size_t CubicSpline::interval(double t) const {
  const size_t last = c0_.size() - 1;
  const auto upper = std::upper_bound(t_.begin(), t_.end(), t);
  if (upper == t_.begin()) return 0;
  return std::min(last, static_cast<size_t>(upper - t_.begin()) - 1);
}

SplineValue CubicSpline::evaluate_in(size_t i, double t) const {
  if (t < t_.front()) return {c0_.front(), 0.0, 0.0};
  if (t > t_.back()) return {y_end_, 0.0, 0.0};
  const double s = t - t_[i];
  return {c0_[i] + s * (c1_[i] + s * (c2_[i] + s * c3_[i])),
          c1_[i] + s * (2.0 * c2_[i] + s * 3.0 * c3_[i]), 2.0 * c2_[i] + 6.0 * c3_[i] * s};
}

SplineValue CubicSpline::evaluate(double t) const { return evaluate_in(interval(t), t); }

std::vector<double> unwrap_angles(const std::vector<double>& psi) {
  std::vector<double> out(psi.size());
  for (size_t k = 0; k < psi.size(); ++k)
    out[k] = (k == 0) ? psi[0] : out[k - 1] + wrap_angle(psi[k] - psi[k - 1]);
  return out;
}

namespace {

std::vector<double> validated_times(const std::vector<PathSample>& path) {
  SACHER_CHECK(path.size() >= 2, "a path needs at least 2 samples, got " << path.size());
  std::vector<double> t;
  for (size_t k = 0; k < path.size(); ++k) {
    const PathSample& s = path[k];
    SACHER_CHECK(std::isfinite(s.t) && std::isfinite(s.x) && std::isfinite(s.y) &&
                     std::isfinite(s.z) && std::isfinite(s.psi),
                 "path sample " << k << " is not finite: t = " << s.t << ", x = " << s.x
                                << ", y = " << s.y << ", z = " << s.z << ", psi = " << s.psi);
    SACHER_CHECK(k == 0 || s.t > path[k - 1].t, "path times must increase strictly, got t["
                                                    << k - 1 << "] = " << path[k - 1].t << ", t["
                                                    << k << "] = " << s.t);
    t.push_back(s.t);
  }
  return t;
}

std::vector<double> channel(const std::vector<PathSample>& path, double PathSample::*field) {
  std::vector<double> out;
  out.reserve(path.size());
  for (const PathSample& s : path) out.push_back(s.*field);
  return out;
}

}  // namespace

CubicSpline PathReference::make_channel(const std::vector<double>& t,
                                        const std::vector<double>& y) {
  const size_t n = t.size() - 1;
  const double first_chord = (y[1] - y[0]) / (t[1] - t[0]);
  const double last_chord = (y[n] - y[n - 1]) / (t[n] - t[n - 1]);
  return CubicSpline(t, y, first_chord, last_chord);
}

PathReference::PathReference(const std::vector<PathSample>& path)
    : x_(make_channel(validated_times(path), channel(path, &PathSample::x))),
      y_(make_channel(validated_times(path), channel(path, &PathSample::y))),
      z_(make_channel(validated_times(path), channel(path, &PathSample::z))),
      psi_(make_channel(validated_times(path), unwrap_angles(channel(path, &PathSample::psi)))) {}

TrackingReference PathReference::at(double t) const {
  const size_t i = x_.interval(t);  // all four channels share the knots
  const SplineValue x = x_.evaluate_in(i, t), y = y_.evaluate_in(i, t), z = z_.evaluate_in(i, t),
                    psi = psi_.evaluate_in(i, t);
  TrackingReference ref;
  ref.p_d = {x.value, y.value, z.value};
  ref.v_d = {x.rate, y.rate, z.rate};
  ref.a_d = {x.acceleration, y.acceleration, z.acceleration};
  ref.eta_d = {0.0, 0.0, psi.value};
  ref.eta_d_dot = {0.0, 0.0, psi.rate};
  ref.eta_d_ddot = {0.0, 0.0, psi.acceleration};
  return ref;
}

}  // namespace sacher::control
