// Input feature sets of the UAV landing environment (core/input_features.h). Each is written
// twice, in C++ for the agent and as TorchScript for the exported policy; tests check that
// both agree. Raw input row: [x, y, z, psi, psi_dot, (the map's slots), gx, gy].
#include <algorithm>
#include <array>
#include <cmath>
#include <sstream>

#include "sacher/envs/uav_env.h"

namespace sacher::envs {

namespace {

constexpr int kGoalFeatures = 9;
constexpr int kMaxNearest = 2;     // the most obstacle centres a map-aware set describes
constexpr int kSensedPerSlot = 4;  // cos b, sin b, surface distance, radius
constexpr float kUnseen = 1e9f;    // the sort key of an obstacle out of sensor range

enum class Kind { kGoalRelative, kNearestCentres, kSensedNearest, kRangeSensor };

// What one feature set needs, fixed when it is made.
struct UavFeatureScales {
  Kind kind = Kind::kGoalRelative;
  float cx, cy, hx, hy;             // arena centre and half extents
  float length;                     // L = the larger half extent: distance scale
  float z_scale;                    // altitude scale (z0, or 1 when z0 = 0)
  int obs_dim = UavEnv::kStateDim;  // the goal follows the observation in the raw row
  int slots = 0;                    // random layout: obstacle slots in the observation
  std::vector<Obstacle> obstacles;  // fixed layout: the map
  int nearest = 0;                  // centres (kNearestCentres) or sensed slots (kSensedNearest)
  int rays = 0;
  float range = 1.0f;  // sensor range R
  bool walls = false;
  float x_min, x_max, y_min, y_max;

  int output_dim() const {
    if (kind == Kind::kNearestCentres) return kGoalFeatures + 2 * nearest;
    if (kind == Kind::kSensedNearest) return kGoalFeatures + kSensedPerSlot * nearest;
    if (kind == Kind::kRangeSensor) return kGoalFeatures + rays;
    return kGoalFeatures;
  }
};

UavFeatureScales scales_of(const UavConfig& c, int obs_dim, Kind kind) {
  UavFeatureScales s;
  s.kind = kind;
  s.cx = static_cast<float>(0.5 * (c.x_min + c.x_max));
  s.cy = static_cast<float>(0.5 * (c.y_min + c.y_max));
  s.hx = static_cast<float>(0.5 * (c.x_max - c.x_min));
  s.hy = static_cast<float>(0.5 * (c.y_max - c.y_min));
  s.length = std::max(s.hx, s.hy);
  s.z_scale = c.z0 > 0 ? static_cast<float>(c.z0) : 1.0f;
  s.obs_dim = obs_dim;
  s.slots = c.layout_slots();
  if (!c.random_layout()) s.obstacles = c.obstacles;
  s.rays = c.rays;
  s.range = static_cast<float>(c.sensor_range);
  s.walls = c.walls;
  s.x_min = static_cast<float>(c.x_min), s.x_max = static_cast<float>(c.x_max);
  s.y_min = static_cast<float>(c.y_min), s.y_max = static_cast<float>(c.y_max);
  return s;
}

// The obstacles of one raw row as float (x, y, r): the fixed map, or the row's used slots.
void row_obstacles(const UavFeatureScales& s, const float* r,
                   std::vector<std::array<float, 3>>& out) {
  out.clear();
  for (const auto& o : s.obstacles)
    out.push_back({static_cast<float>(o.x), static_cast<float>(o.y), static_cast<float>(o.r)});
  for (int k = 0; k < s.slots; ++k) {
    const float* slot = r + UavEnv::kStateDim + 3 * k;
    if (slot[2] > 0.0f) out.push_back({slot[0], slot[1], slot[2]});
  }
}

// The map-aware centres of the s.nearest obstacles nearest by surface distance, nearest first,
// in the body frame (forward, left) / (L / 2). Insertion into a list of s.nearest entries;
// ties keep the lower index first.
void nearest_centres(const UavFeatureScales& s, const std::vector<std::array<float, 3>>& obs,
                     float x, float y, float c, float sn, float* f) {
  const float obstacle_scale = 0.5f * s.length;
  std::array<float, kMaxNearest> best_distance;
  std::array<int, kMaxNearest> best;
  int found = 0;
  for (int k = 0; k < static_cast<int>(obs.size()); ++k) {
    const float ox = obs[k][0] - x;
    const float oy = obs[k][1] - y;
    const float distance = std::sqrt(ox * ox + oy * oy) - obs[k][2];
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
    const auto& o = obs[best[j]];
    const float ox = o[0] - x, oy = o[1] - y;
    f[2 * j] = (ox * c + oy * sn) / obstacle_scale;      // forward
    f[2 * j + 1] = (oy * c - ox * sn) / obstacle_scale;  // left
  }
}

// The k = s.nearest obstacles nearest by surface distance within the sensor range: cos b,
// sin b, surface / R, radius / (L / 2) each, nearest first; [0, 0, 1, 0] for an empty slot.
void sensed_nearest(const UavFeatureScales& s, const std::vector<std::array<float, 3>>& obs,
                    float x, float y, float c, float sn, float* f) {
  constexpr int kMaxSensed = 64;
  std::array<float, kMaxSensed> key, centre_distance, ox_of, oy_of, radius;
  int found = 0;
  for (const auto& o : obs) {
    const float ox = o[0] - x, oy = o[1] - y;
    const float distance = std::sqrt(ox * ox + oy * oy);
    const float surface = distance - o[2];
    if (!(surface <= s.range)) continue;
    int at = found;
    while (at > 0 && surface < key[at - 1]) --at;
    if (at >= s.nearest) continue;
    for (int j = std::min(found, s.nearest - 1); j > at; --j) {
      key[j] = key[j - 1], centre_distance[j] = centre_distance[j - 1];
      ox_of[j] = ox_of[j - 1], oy_of[j] = oy_of[j - 1], radius[j] = radius[j - 1];
    }
    key[at] = surface, centre_distance[at] = distance;
    ox_of[at] = ox, oy_of[at] = oy, radius[at] = o[2];
    found = std::min(found + 1, s.nearest);
  }
  const float obstacle_scale = 0.5f * s.length;
  for (int j = 0; j < s.nearest; ++j) {
    float* slot = f + kSensedPerSlot * j;
    if (j >= found) {
      slot[0] = 0.0f, slot[1] = 0.0f, slot[2] = 1.0f, slot[3] = 0.0f;
      continue;
    }
    const float dc = std::max(centre_distance[j], 1e-6f);
    slot[0] = (ox_of[j] * c + oy_of[j] * sn) / dc;
    slot[1] = (oy_of[j] * c - ox_of[j] * sn) / dc;
    slot[2] = key[j] / s.range;
    slot[3] = radius[j] / obstacle_scale;
  }
}

// Ray j at heading psi + 2 pi j / rays: the distance to the first obstacle (0 from inside
// one) or, with walls, to the arena's edge, at most R; divided by R.
float ray_offset(const UavFeatureScales& s, int j) {
  return static_cast<float>(2.0 * M_PI * j / s.rays);
}

void range_sensor(const UavFeatureScales& s, const std::vector<std::array<float, 3>>& obs, float x,
                  float y, float psi, float* f) {
  for (int j = 0; j < s.rays; ++j) {
    const float angle = psi + ray_offset(s, j);
    const float ux = std::cos(angle), uy = std::sin(angle);
    float best = s.range;
    for (const auto& o : obs) {
      const float ox = o[0] - x, oy = o[1] - y;
      const float t = ox * ux + oy * uy;
      const float d2 = ox * ox + oy * oy;
      const float r2 = o[2] * o[2];
      if (d2 <= r2) {
        best = 0.0f;
        continue;
      }
      const float disc = r2 - (d2 - t * t);
      if (disc < 0.0f) continue;
      const float hit = t - std::sqrt(disc);
      if (hit >= 0.0f) best = std::min(best, hit);
    }
    if (s.walls) {
      if (ux > 0.0f) best = std::min(best, std::max((s.x_max - x) / ux, 0.0f));
      if (ux < 0.0f) best = std::min(best, std::max((s.x_min - x) / ux, 0.0f));
      if (uy > 0.0f) best = std::min(best, std::max((s.y_max - y) / uy, 0.0f));
      if (uy < 0.0f) best = std::min(best, std::max((s.y_min - y) / uy, 0.0f));
    }
    f[j] = best / s.range;
  }
}

void compute_features(const UavFeatureScales& s, const float* raw, int n, float* out) {
  const int raw_width = s.obs_dim + 2;
  const int width = s.output_dim();
  std::vector<std::array<float, 3>> obstacles;
  for (int i = 0; i < n; ++i) {
    const float* r = raw + static_cast<size_t>(i) * raw_width;
    float* f = out + static_cast<size_t>(i) * width;
    const float x = r[0], y = r[1], z = r[2], psi = r[3], psi_dot = r[4];
    const float gx = r[s.obs_dim], gy = r[s.obs_dim + 1];
    const float c = std::cos(psi), sn = std::sin(psi);
    const float dx = gx - x, dy = gy - y;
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
    if (s.kind == Kind::kGoalRelative) continue;
    row_obstacles(s, r, obstacles);
    if (s.kind == Kind::kNearestCentres) nearest_centres(s, obstacles, x, y, c, sn, f + 9);
    if (s.kind == Kind::kSensedNearest) sensed_nearest(s, obstacles, x, y, c, sn, f + 9);
    if (s.kind == Kind::kRangeSensor) range_sensor(s, obstacles, x, y, psi, f + 9);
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

// TorchScript lines that set `ox`, `oy`, `rad` ([B, M]: obstacle centre minus position, radius)
// for the row's map: the fixed map as constants, or the observation's slots.
std::string torchscript_obstacles(const UavFeatureScales& s) {
  std::ostringstream src;
  if (s.slots > 0) {
    src << "    slots = x[:, " << UavEnv::kStateDim << ":" << UavEnv::kStateDim + 3 * s.slots
        << "].reshape(x.size(0), " << s.slots << ", 3)\n"
        << "    ox = slots[:, :, 0] - px\n    oy = slots[:, :, 1] - py\n"
        << "    rad = slots[:, :, 2]\n";
    return src.str();
  }
  std::ostringstream ox, oy, orad;
  for (size_t k = 0; k < s.obstacles.size(); ++k) {
    const char* sep = k ? ", " : "";
    ox << sep << literal(static_cast<float>(s.obstacles[k].x));
    oy << sep << literal(static_cast<float>(s.obstacles[k].y));
    orad << sep << literal(static_cast<float>(s.obstacles[k].r));
  }
  src << "    ox = torch.tensor([[" << ox.str() << "]]) - px\n"
      << "    oy = torch.tensor([[" << oy.str() << "]]) - py\n"
      << "    rad = torch.tensor([[" << orad.str() << "]]).expand([x.size(0), "
      << s.obstacles.size() << "])\n";
  return src.str();
}

std::string torchscript_of(const UavFeatureScales& s) {
  std::ostringstream src;
  src << "def features(self, x):\n"
      << "    px = x[:, 0:1]\n    py = x[:, 1:2]\n    z = x[:, 2:3]\n"
      << "    psi = x[:, 3:4]\n    psi_dot = x[:, 4:5]\n"
      << "    c = torch.cos(psi)\n    sn = torch.sin(psi)\n"
      << "    dx = x[:, " << s.obs_dim << ":" << s.obs_dim + 1 << "] - px\n"
      << "    dy = x[:, " << s.obs_dim + 1 << ":" << s.obs_dim + 2 << "] - py\n"
      << "    d = torch.sqrt(dx * dx + dy * dy)\n"
      << "    dc = torch.clamp_min(d, 1e-6)\n"
      << "    parts = [(dx * c + dy * sn) / dc, (dy * c - dx * sn) / dc, d / " << literal(s.length)
      << ", z / " << literal(s.z_scale) << ", psi_dot, (px - " << literal(s.cx) << ") / "
      << literal(s.hx) << ", (py - " << literal(s.cy) << ") / " << literal(s.hy) << ", c, sn]\n";
  if (s.kind != Kind::kGoalRelative) src << torchscript_obstacles(s);
  const std::string half_length = literal(0.5f * s.length), range = literal(s.range);
  if (s.kind == Kind::kNearestCentres) {
    src << "    surface = torch.sqrt(ox * ox + oy * oy) - rad\n"
        << "    nearest = torch.topk(surface, " << s.nearest
        << ", dim=1, largest=False, sorted=True)[1]\n"
        << "    nx = torch.gather(ox, 1, nearest)\n    ny = torch.gather(oy, 1, nearest)\n"
        << "    ahead = (nx * c + ny * sn) / " << half_length << "\n"
        << "    left = (ny * c - nx * sn) / " << half_length << "\n"
        << "    parts.append(torch.stack([ahead, left], 2).reshape(x.size(0), " << 2 * s.nearest
        << "))\n";
  }
  if (s.kind == Kind::kSensedNearest) {
    src << "    distance = torch.sqrt(ox * ox + oy * oy)\n"
        << "    surface = distance - rad\n"
        << "    seen = (rad > 0.0) & (surface <= " << range << ")\n"
        << "    key = torch.where(seen, surface, torch.full_like(surface, " << literal(kUnseen)
        << "))\n"
        << "    nearest = torch.topk(key, " << s.nearest
        << ", dim=1, largest=False, sorted=True)[1]\n"
        << "    nx = torch.gather(ox, 1, nearest)\n    ny = torch.gather(oy, 1, nearest)\n"
        << "    nd = torch.clamp_min(torch.gather(distance, 1, nearest), 1e-6)\n"
        << "    ns = torch.gather(surface, 1, nearest)\n    nr = torch.gather(rad, 1, nearest)\n"
        << "    nseen = torch.gather(seen, 1, nearest)\n"
        << "    zero = torch.zeros_like(nd)\n"
        << "    cb = torch.where(nseen, (nx * c + ny * sn) / nd, zero)\n"
        << "    sb = torch.where(nseen, (ny * c - nx * sn) / nd, zero)\n"
        << "    sd = torch.where(nseen, ns / " << range << ", torch.ones_like(nd))\n"
        << "    sr = torch.where(nseen, nr / " << half_length << ", zero)\n"
        << "    parts.append(torch.stack([cb, sb, sd, sr], 2).reshape(x.size(0), "
        << kSensedPerSlot * s.nearest << "))\n";
  }
  if (s.kind == Kind::kRangeSensor) {
    std::ostringstream offsets;
    for (int j = 0; j < s.rays; ++j) offsets << (j ? ", " : "") << literal(ray_offset(s, j));
    src << "    angle = psi + torch.tensor([[" << offsets.str() << "]])\n"
        << "    ux = torch.cos(angle)\n    uy = torch.sin(angle)\n"
        << "    t = ox.unsqueeze(1) * ux.unsqueeze(2) + oy.unsqueeze(1) * uy.unsqueeze(2)\n"
        << "    d2 = (ox * ox + oy * oy).unsqueeze(1)\n"
        << "    r2 = (rad * rad).unsqueeze(1)\n"
        << "    used = (rad > 0.0).unsqueeze(1)\n"
        << "    disc = r2 - (d2 - t * t)\n"
        << "    hit = t - torch.sqrt(torch.clamp_min(disc, 0.0))\n"
        << "    far = torch.full_like(hit, " << range << ")\n"
        << "    ranges = torch.where(used & (disc >= 0.0) & (hit >= 0.0), hit, far)\n"
        << "    ranges = torch.where(used & (d2 <= r2), torch.zeros_like(hit), ranges)\n"
        << "    best = torch.clamp_max(torch.min(ranges, 2)[0], " << range << ")\n";
    if (s.walls) {
      const auto wall = [&](const char* u, const char* p, float hi, float lo) {
        std::ostringstream w;
        w << "torch.where(" << u << " > 0.0, torch.clamp_min((" << literal(hi) << " - " << p
          << ") / " << u << ", 0.0), torch.where(" << u << " < 0.0, torch.clamp_min(("
          << literal(lo) << " - " << p << ") / " << u << ", 0.0), torch.full_like(" << u << ", "
          << range << ")))";
        return w.str();
      };
      src << "    best = torch.min(best, " << wall("ux", "px", s.x_max, s.x_min) << ")\n"
          << "    best = torch.min(best, " << wall("uy", "py", s.y_max, s.y_min) << ")\n";
    }
    src << "    parts.append(best / " << range << ")\n";
  }
  src << "    return torch.cat(parts, 1)\n";
  return src.str();
}

// The obstacles a feature set can describe: the fixed map's, or a random map's slots.
int obstacle_capacity(const UavConfig& c) {
  return c.random_layout() ? c.obstacle_count_max : static_cast<int>(c.obstacles.size());
}

}  // namespace

std::vector<std::string> UavEnv::input_feature_sets() const {
  std::vector<std::string> names = {"raw", "goal_relative"};
  const int capacity = obstacle_capacity(config_);
  // The centres of the nearest obstacles read the map: offered on the fixed map only (a random
  // map has "raw" for that, and its sensed sets).
  if (!config_.random_layout() && capacity >= 1) names.push_back("goal_obstacle");
  if (!config_.random_layout() && capacity >= 2) names.push_back("goal_obstacles2");
  if (capacity >= config_.sensed_obstacles) names.push_back("sensed_nearest");
  names.push_back("range_sensor");
  return names;
}

core::InputFeatures UavEnv::input_features(const std::string& name) const {
  const auto offered = input_feature_sets();
  if (name == "raw" || std::find(offered.begin(), offered.end(), name) == offered.end())
    return GoalEnv::input_features(name);  // "raw", or the error naming what is offered
  Kind kind = Kind::kGoalRelative;
  int nearest = 0;
  if (name == "goal_obstacle") kind = Kind::kNearestCentres, nearest = 1;
  if (name == "goal_obstacles2") kind = Kind::kNearestCentres, nearest = 2;
  if (name == "sensed_nearest") kind = Kind::kSensedNearest, nearest = config_.sensed_obstacles;
  if (name == "range_sensor") kind = Kind::kRangeSensor;
  UavFeatureScales scales = scales_of(config_, spec_.obs_dim, kind);
  scales.nearest = nearest;
  core::InputFeatures f;
  f.name = name;
  f.obs_dim = spec_.obs_dim;
  f.goal_dim = spec_.goal_dim;
  f.output_dim = scales.output_dim();
  f.compute = [scales](const float* raw, int n, float* out) {
    compute_features(scales, raw, n, out);
  };
  f.torchscript = torchscript_of(scales);
  return f;
}

}  // namespace sacher::envs
