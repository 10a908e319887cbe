// Input feature sets of the UAV landing environment (core/input_features.h). Each is written
// twice, in C++ for the agent and as TorchScript for the exported policy; tests check that
// both agree. Raw input row: [x, y, z, psi, psi_dot, gx, gy].
#include <algorithm>
#include <array>
#include <cmath>
#include <sstream>

#include "sacher/envs/uav_env.h"

namespace sacher::envs {

namespace {

constexpr int kRawDim = 7;
constexpr int kGoalFeatures = 9;
constexpr int kMaxNearest = 2;  // the most obstacles a feature set describes

// The scales and the obstacle list one feature set needs, fixed when it is made.
struct UavFeatureScales {
  float cx, cy, hx, hy;  // arena centre and half extents
  float length;          // L = the larger half extent: distance scale
  float z_scale;         // altitude scale (z0, or 1 when z0 = 0)
  std::vector<Obstacle> obstacles;
  int nearest;  // obstacles described per row
};

UavFeatureScales scales_of(const UavConfig& c, int nearest) {
  UavFeatureScales s;
  s.cx = static_cast<float>(0.5 * (c.x_min + c.x_max));
  s.cy = static_cast<float>(0.5 * (c.y_min + c.y_max));
  s.hx = static_cast<float>(0.5 * (c.x_max - c.x_min));
  s.hy = static_cast<float>(0.5 * (c.y_max - c.y_min));
  s.length = std::max(s.hx, s.hy);
  s.z_scale = c.z0 > 0 ? static_cast<float>(c.z0) : 1.0f;
  s.obstacles = c.obstacles;
  s.nearest = nearest;
  return s;
}

void compute_features(const UavFeatureScales& s, const float* raw, int n, float* out) {
  const int width = kGoalFeatures + 2 * s.nearest;
  const float obstacle_scale = 0.5f * s.length;
  for (int i = 0; i < n; ++i) {
    const float* r = raw + static_cast<size_t>(i) * kRawDim;
    float* f = out + static_cast<size_t>(i) * width;
    const float x = r[0], y = r[1], z = r[2], psi = r[3], psi_dot = r[4];
    const float c = std::cos(psi), sn = std::sin(psi);
    const float dx = r[5] - x, dy = r[6] - y;
    const float d = std::sqrt(dx * dx + dy * dy);
    const float dc = std::max(d, 1e-6f);
    f[0] = (dx * c + dy * sn) / dc;  // cos e: goal direction in the body frame
    f[1] = (dy * c - dx * sn) / dc;  // sin e
    f[2] = d / s.length;
    f[3] = z / s.z_scale;
    f[4] = psi_dot;
    f[5] = (x - s.cx) / s.hx;
    f[6] = (y - s.cy) / s.hy;
    f[7] = c;
    f[8] = sn;
    if (s.nearest == 0) continue;
    // The nearest obstacles by distance to their surface, nearest first (insertion into a
    // list of s.nearest entries; ties keep the lower index first).
    std::array<float, kMaxNearest> best_distance;
    std::array<int, kMaxNearest> best;
    int found = 0;
    for (int k = 0; k < static_cast<int>(s.obstacles.size()); ++k) {
      const float ox = static_cast<float>(s.obstacles[k].x) - x;
      const float oy = static_cast<float>(s.obstacles[k].y) - y;
      const float distance = std::sqrt(ox * ox + oy * oy) - static_cast<float>(s.obstacles[k].r);
      int at = found;
      while (at > 0 && distance < best_distance[at - 1]) --at;
      if (at >= s.nearest) continue;
      for (int j = std::min(found, s.nearest - 1); j > at; --j) {
        best_distance[j] = best_distance[j - 1];
        best[j] = best[j - 1];
      }
      best_distance[at] = distance;
      best[at] = k;
      found = std::min(found + 1, s.nearest);
    }
    for (int j = 0; j < s.nearest; ++j) {
      const Obstacle& o = s.obstacles[best[j]];
      const float ox = static_cast<float>(o.x) - x, oy = static_cast<float>(o.y) - y;
      f[kGoalFeatures + 2 * j] = (ox * c + oy * sn) / obstacle_scale;      // forward
      f[kGoalFeatures + 2 * j + 1] = (oy * c - ox * sn) / obstacle_scale;  // left
    }
  }
}

// Shortest round-trip text of a float, as a TorchScript literal.
std::string literal(float v) {
  std::ostringstream o;
  o.precision(9);
  o << v;
  std::string t = o.str();
  if (t.find_first_of(".eEn") == std::string::npos) t += ".0";
  return t;
}

std::string torchscript_of(const UavFeatureScales& s) {
  std::ostringstream src;
  src << "def features(self, x):\n"
      << "    px = x[:, 0:1]\n    py = x[:, 1:2]\n    z = x[:, 2:3]\n"
      << "    psi = x[:, 3:4]\n    psi_dot = x[:, 4:5]\n"
      << "    c = torch.cos(psi)\n    sn = torch.sin(psi)\n"
      << "    dx = x[:, 5:6] - px\n    dy = x[:, 6:7] - py\n"
      << "    d = torch.sqrt(dx * dx + dy * dy)\n"
      << "    dc = torch.clamp_min(d, 1e-6)\n"
      << "    parts = [(dx * c + dy * sn) / dc, (dy * c - dx * sn) / dc, d / " << literal(s.length)
      << ", z / " << literal(s.z_scale) << ", psi_dot, (px - " << literal(s.cx) << ") / "
      << literal(s.hx) << ", (py - " << literal(s.cy) << ") / " << literal(s.hy) << ", c, sn]\n";
  if (s.nearest > 0) {
    std::ostringstream ox, oy, orad;
    for (size_t k = 0; k < s.obstacles.size(); ++k) {
      const char* sep = k ? ", " : "";
      ox << sep << literal(static_cast<float>(s.obstacles[k].x));
      oy << sep << literal(static_cast<float>(s.obstacles[k].y));
      orad << sep << literal(static_cast<float>(s.obstacles[k].r));
    }
    src << "    rx = torch.tensor([[" << ox.str() << "]]) - px\n"
        << "    ry = torch.tensor([[" << oy.str() << "]]) - py\n"
        << "    surface = torch.sqrt(rx * rx + ry * ry) - torch.tensor([[" << orad.str() << "]])\n"
        << "    nearest = torch.topk(surface, " << s.nearest
        << ", dim=1, largest=False, sorted=True)[1]\n"
        << "    nx = torch.gather(rx, 1, nearest)\n    ny = torch.gather(ry, 1, nearest)\n"
        << "    ahead = (nx * c + ny * sn) / " << literal(0.5f * s.length) << "\n"
        << "    left = (ny * c - nx * sn) / " << literal(0.5f * s.length) << "\n"
        << "    parts.append(torch.stack([ahead, left], 2).reshape(x.size(0), " << 2 * s.nearest
        << "))\n";
  }
  src << "    return torch.cat(parts, 1)\n";
  return src.str();
}

int nearest_obstacles_of(const std::string& name) {
  if (name == "goal_relative") return 0;
  if (name == "goal_obstacle") return 1;
  if (name == "goal_obstacles2") return 2;
  return -1;
}

}  // namespace

std::vector<std::string> UavEnv::input_feature_sets() const {
  std::vector<std::string> names = {"raw", "goal_relative"};
  if (config_.obstacles.size() >= 1) names.push_back("goal_obstacle");
  if (config_.obstacles.size() >= 2) names.push_back("goal_obstacles2");
  return names;
}

core::InputFeatures UavEnv::input_features(const std::string& name) const {
  const auto offered = input_feature_sets();
  const int nearest = nearest_obstacles_of(name);
  if (nearest < 0 || std::find(offered.begin(), offered.end(), name) == offered.end())
    return GoalEnv::input_features(name);  // "raw", or the error naming what is offered
  const UavFeatureScales scales = scales_of(config_, nearest);
  core::InputFeatures f;
  f.name = name;
  f.obs_dim = spec_.obs_dim;
  f.goal_dim = spec_.goal_dim;
  f.output_dim = kGoalFeatures + 2 * nearest;
  f.compute = [scales](const float* raw, int n, float* out) {
    compute_features(scales, raw, n, out);
  };
  f.torchscript = torchscript_of(scales);
  return f;
}

}  // namespace sacher::envs
