#pragma once
// Angles, in one convention for the whole project: wrapped angles lie in [-pi, pi).

namespace sacher::core {

/// `psi` wrapped to [-pi, pi) [rad]: fmod(psi + pi, 2 pi) - pi, made non-negative first. The
/// UAV env's observed yaw, the pursuit controller's bearing error and the tracking stage's
/// yaw errors all use it.
double wrap_angle(double psi);

}  // namespace sacher::core
