#include "sacher/core/angles.h"

#include <cmath>

namespace sacher::core {

double wrap_angle(double psi) {
  double w = std::fmod(psi + M_PI, 2.0 * M_PI);
  if (w < 0) w += 2.0 * M_PI;
  return w - M_PI;
}

}  // namespace sacher::core
