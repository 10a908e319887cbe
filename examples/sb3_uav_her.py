#!/usr/bin/env python3
"""Stable-Baselines3's SAC with HerReplayBuffer on sacher's UAV env (the paper's task), for
users who have SB3 and Gymnasium installed (neither is a Debian package; the project's tests do
not run this file).

  PYTHONPATH=build/python python3 examples/sb3_uav_her.py --steps 20000

The UAV reward (eq. 9) reads the altitude of the reached state beyond the goals, so HER's
relabelling needs each step's info (info["reached_observation"]): copy_info_dict=True. The
other goal envs (bit_flipping, parking, point) relabel from the goals alone.

The policy is then flown on held-out tasks drawn from a seed training did not use, with the
same env code sacher's own trainer flies."""
import argparse

import numpy as np

import sacher


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--env", default="uav", help="a goal env of sacher.env_names()")
    parser.add_argument("--steps", type=int, default=20_000)
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--eval-episodes", type=int, default=200)
    parser.add_argument("--save", default="sb3_sac_her_uav")
    args = parser.parse_args()

    from stable_baselines3 import SAC, HerReplayBuffer

    env = sacher.make(args.env)
    model = SAC(
        "MultiInputPolicy", env,
        replay_buffer_class=HerReplayBuffer,
        replay_buffer_kwargs=dict(n_sampled_goal=4, goal_selection_strategy="future",
                                  copy_info_dict=env.unwrapped._core.reward_reads_observation),
        learning_starts=2 * env.unwrapped.max_steps,  # HER samples only finished episodes
        gamma=0.98, batch_size=256, seed=args.seed, verbose=1)
    model.learn(args.steps)
    model.save(args.save)

    test = sacher.make(args.env)
    success = clean = 0
    test.reset(seed=10_000 + args.seed)  # a task stream training did not read
    for _ in range(args.eval_episodes):
        obs, _ = test.reset()
        collided = False
        while True:
            action, _ = model.predict(obs, deterministic=True)
            obs, _, terminated, truncated, info = test.step(action)
            collided = collided or info["collision"]
            if terminated or truncated:
                break
        success += info["success"]
        clean += info["success"] and not collided
    n = args.eval_episodes
    print(f"{args.env}: SB3 SAC + HER after {args.steps} steps: success {100 * success / n:.1f} %, "
          f"clean success {100 * clean / n:.1f} % on {n} held-out episodes")


if __name__ == "__main__":
    main()
