#!/usr/bin/env python3
"""scripts/collisions.py on hand-made episodes: which collisions count, where they are, what the
rays saw."""

import os
import sys
import unittest

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "scripts"))
import collisions  # noqa: E402

ENV = {"arena": [0, 10, 0, 10], "obstacles": [[5, 5, 1]], "rays": 4, "sensor_range": 3}


def episode(index, collision, forced, task=()):
    row = {"episode": str(index), "collision": collision, "collision_forced": forced}
    row.update({f"task_{i}": str(v) for i, v in enumerate(task)})
    return row


class Collisions(unittest.TestCase):
    def test_walls_obstacles_and_forced_ones(self):
        episodes = [episode(0, "1", "0"), episode(1, "1", "0"), episode(2, "1", "1"), episode(3, "0", "0")]
        paths = {0: [(2, 5, 0), (3, 5, 0), (4, 5, 0), (4.5, 5, 0), (5, 5, 0)],  # into the circle at step 3
                 1: [(1, 2, 3.14), (0.2, 2, 3.14), (-0.1, 2, 3.14)],              # out of the arena at step 2
                 2: [(4.5, 5, 0)], 3: [(1, 1, 0)]}
        b = collisions.breakdown(episodes, paths, ENV, window=25)
        self.assertEqual((b["collisions"], b["walls"], b["obstacles"]), (2, 1, 1))
        self.assertEqual(b["contact_steps"], [3, 2])
        self.assertAlmostEqual(b["start_surface_distance"][0], 2.0)
        # The ray straight ahead meets the circle at 2, 1 and 0 m from the three steps before.
        self.assertEqual(b["seen_share"], [1.0])

    def test_rays_can_miss_and_reach_is_a_limit(self):
        circle = (5, 5, 0.5)
        self.assertTrue(collisions.ray_meets(2, 5, 0, circle, 4, 3))
        self.assertFalse(collisions.ray_meets(1, 5, 0, circle, 4, 3))        # 3.5 m away: beyond reach
        self.assertFalse(collisions.ray_meets(2, 5, 0.7, circle, 4, 3))      # between two rays
        self.assertTrue(collisions.ray_meets(2, 5, 1.5707963, circle, 4, 3))  # the fourth ray looks ahead
        self.assertTrue(collisions.ray_meets(5.2, 5, 0.7, circle, 4, 3))     # inside it

    def test_a_random_map_comes_from_the_task(self):
        env = dict(ENV, layout="random", obstacles=[])
        task = [2, 2, 0, 9, 9, 7, 2, 1, 0, 0, 0]  # start, goal, one circle at (7, 2), an unused slot
        self.assertEqual(collisions.obstacles_of(episode(0, "1", "0", task), env), [(7.0, 2.0, 1.0)])
        b = collisions.breakdown([episode(0, "1", "0", task)],
                                 {0: [(2, 2, 0), (4, 2, 0), (6.5, 2, 0)]}, env)
        self.assertEqual((b["obstacles"], b["contact_steps"]), (1, [2]))
        self.assertEqual(b["seen_share"], [0.5])  # from (4, 2) the ray ahead meets it at 2 m; from (2, 2), 4 m: beyond


if __name__ == "__main__":
    unittest.main()
