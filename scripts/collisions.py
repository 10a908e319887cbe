#!/usr/bin/env python3
"""Where a UAV policy collides: walls or obstacles, how early, and whether its range sensor saw
the obstacle it hit.

    sacher eval POLICY --test-set --episodes-csv EPISODES --paths-csv PATHS
    scripts/collisions.py EPISODES PATHS --config CONFIG [--window 25]

Reads the episodes and paths that `sacher eval` writes and the env keys of CONFIG (a run's
config.yaml: arena, obstacles, rays, sensor_range). Looks at the episodes that collide though no
collision is forced from their start, and finds each one's first step in collision: outside
the arena (a wall) or inside a circle (an obstacle; a random map's circles come from the task
columns). For an obstacle it says how far its surface was at the start, and in how many of the
WINDOW steps before the contact at least one of the range sensor's rays (heading + 2 pi j /
rays, reaching sensor_range) met it: the sensor's view of the obstacle, not the policy's.
"""

import argparse
import collections
import csv
import math
import statistics
import sys

try:
    import yaml
except ImportError:  # pragma: no cover - Debian's python3-yaml is in scripts/setup.sh
    sys.exit("collisions: error: needs python3-yaml (scripts/setup.sh installs it)")


def obstacles_of(episode, env):
    """The circles (x, y, r) of an episode: a random map's from its task columns (after
    x0, y0, psi0, gx, gy: (x, y, r) per slot, r = 0 unused), else the config's list."""
    if env.get("layout", "fixed") != "random":
        return [tuple(map(float, o)) for o in env["obstacles"]]
    values = [float(episode[k]) for k in sorted((k for k in episode if k.startswith("task_")),
                                                key=lambda k: int(k[5:]))]
    slots = [tuple(values[i:i + 3]) for i in range(5, len(values) - 2, 3)]
    return [s for s in slots if s[2] > 0]


def ray_meets(x, y, psi, circle, rays, reach):
    """Whether one of the rays from (x, y) at psi + 2 pi j / rays meets the circle within reach."""
    ox, oy, r = circle
    fx, fy = ox - x, oy - y
    inside = fx * fx + fy * fy < r * r
    for j in range(rays):
        dx, dy = math.cos(psi + 2 * math.pi * j / rays), math.sin(psi + 2 * math.pi * j / rays)
        along = fx * dx + fy * dy
        disc = along * along - (fx * fx + fy * fy - r * r)
        if inside or (disc >= 0 and 0 <= along - math.sqrt(disc) <= reach):
            return True
    return False


def breakdown(episodes, paths, env, window=25):
    """The unforced collisions of EPISODES (rows of --episodes-csv) along PATHS (episode ->
    [(x, y, psi)]): a dict of counts and lists, one entry per obstacle collision."""
    x0, x1, y0, y1 = map(float, env["arena"])
    rays, reach = int(env.get("rays", 16)), float(env.get("sensor_range", 5.0))
    out = {"collisions": 0, "walls": 0, "obstacles": 0, "contact_steps": [],
           "start_surface_distance": [], "seen_share": []}
    for e in episodes:
        if e["collision"] != "1" or e["collision_forced"] == "1":
            continue
        circles, path = obstacles_of(e, env), paths[int(e["episode"])]
        for step, (x, y, psi) in enumerate(path):
            wall = not (x0 <= x <= x1 and y0 <= y <= y1)
            hit = [] if wall else [c for c in circles if math.hypot(x - c[0], y - c[1]) < c[2]]
            if not (wall or hit):
                continue
            out["collisions"] += 1
            out["contact_steps"].append(step)
            if wall:
                out["walls"] += 1
            else:
                out["obstacles"] += 1
                c = hit[0]
                out["start_surface_distance"].append(math.hypot(path[0][0] - c[0], path[0][1] - c[1]) - c[2])
                before = path[max(0, step - window):step]
                seen = sum(ray_meets(px, py, ppsi, c, rays, reach) for px, py, ppsi in before)
                out["seen_share"].append(seen / len(before) if before else 1.0)
            break
    return out


def read(episodes_csv, paths_csv):
    with open(episodes_csv, newline="") as stream:
        episodes = list(csv.DictReader(stream))
    paths = collections.defaultdict(list)
    with open(paths_csv, newline="") as stream:
        for row in csv.DictReader(stream):
            paths[int(row["path"])].append((float(row["x"]), float(row["y"]), float(row["psi"])))
    return episodes, paths


def quartiles(values):
    if len(values) < 2:
        return " / ".join(f"{v:.1f}" for v in values) or "-"
    return " / ".join(f"{v:.1f}" for v in statistics.quantiles(values, n=4))


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("episodes_csv")
    parser.add_argument("paths_csv")
    parser.add_argument("--config", required=True, help="the run's config.yaml (its env keys)")
    parser.add_argument("--window", type=int, default=25, help="steps before the contact (default 25)")
    args = parser.parse_args(argv)
    with open(args.config) as stream:
        env = (yaml.safe_load(stream) or {}).get("env") or {}
    episodes, paths = read(args.episodes_csv, args.paths_csv)
    b = breakdown(episodes, paths, env, args.window)
    reach, rays = env.get("sensor_range", 5.0), env.get("rays", 16)
    print(f"{len(episodes)} episodes; {b['collisions']} collide though no collision is forced: "
          f"{b['walls']} with a wall, {b['obstacles']} with an obstacle")
    print(f"first step in collision, quartiles: {quartiles(b['contact_steps'])}")
    d = b["start_surface_distance"]
    print(f"obstacle hit: its surface within {reach} m of the start in {sum(v <= reach for v in d)} of "
          f"{len(d)}, within {2 * reach} m in {sum(v <= 2 * reach for v in d)}")
    if b["seen_share"]:
        share = statistics.mean(b["seen_share"])
        unseen = sum(s == 0 for s in b["seen_share"])
        print(f"{rays} rays of {reach} m met it in {100 * share:.1f} % of the {args.window} steps "
              f"before the contact (mean over collisions); never in {unseen}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
