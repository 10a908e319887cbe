// Tilt command and its filter; see tilt.h.
#include "sacher/control/tilt.h"

#include <algorithm>
#include <cmath>

#include "sacher/core/check.h"

namespace sacher::control {

Eigen::Vector2d tilt_command(const MultirotorModel& model, const Eigen::Vector3d& force_W,
                             double psi, const TiltParams& params) {
  if (!params.enabled) return Eigen::Vector2d::Zero();
  // The force seen by a level body with heading psi.
  const double c = std::cos(psi), s = std::sin(psi);
  const Eigen::Vector2d side(c * force_W(0) + s * force_W(1), -s * force_W(0) + c * force_W(1));
  const double vertical = force_W(2);
  const double side_norm = side.norm();
  // A body cannot turn upside down to pull downward, and a vanishing sideways force has no
  // direction to tilt to.
  if (vertical <= 0.0 || side_norm <= 1e-12 * std::max(1.0, vertical))
    return Eigen::Vector2d::Zero();
  const Eigen::Vector2d direction = side / side_norm;
  const double level_allowed = params.margin * model.side_force_capacity(direction, vertical);
  if (side_norm <= level_allowed) return Eigen::Vector2d::Zero();  // the level body supplies it
  // Tilting by t keeps |F| and turns its angle to the body z-axis from lean to lean - t. The
  // capacity belongs to the tilted body's larger vertical force: refresh it twice (it changes
  // little with the vertical force, the margin covers the rest).
  const double magnitude = std::hypot(side_norm, vertical);
  const double lean = std::atan2(side_norm, vertical);
  double tilt = lean - std::atan2(level_allowed, vertical);
  for (int pass = 0; pass < 2; ++pass) {
    const double body_vertical = magnitude * std::cos(lean - tilt);
    const double allowed = params.margin * model.side_force_capacity(direction, body_vertical);
    tilt = std::max(0.0, lean - std::atan2(allowed, body_vertical));
  }
  const double max_tilt = params.max_angle_deg * 3.14159265358979323846 / 180.0;
  tilt = std::min(tilt, max_tilt);
  if (tilt <= 0.0) return Eigen::Vector2d::Zero();
  // Desired body z-axis in the level frame: b = cos(t) e3 + sin(t) [direction; 0], and
  // Ry(theta) Rx(phi) e3 = [cos(phi) sin(theta), -sin(phi), cos(phi) cos(theta)].
  const double st = std::sin(tilt), ct = std::cos(tilt);
  const double phi = std::asin(std::clamp(-st * direction(1), -1.0, 1.0));
  const double theta = std::atan2(st * direction(0), ct);
  return {phi, theta};
}

TiltFilter::TiltFilter(double bandwidth) : bandwidth_(bandwidth) {
  SACHER_CHECK(bandwidth > 0.0, "tilt filter bandwidth must be > 0, got " << bandwidth);
}

Eigen::Vector2d TiltFilter::acceleration(const Eigen::Vector2d& raw) const {
  return bandwidth_ * bandwidth_ * (raw - angle_) - 2.0 * bandwidth_ * rate_;
}

void TiltFilter::step(const Eigen::Vector2d& raw, double dt) {
  rate_ += dt * acceleration(raw);
  angle_ += dt * rate_;
}

}  // namespace sacher::control
