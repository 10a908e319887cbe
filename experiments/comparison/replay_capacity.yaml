# SACHER with its replay equalised in env steps (docs/results.md, "Replay equalised in env
# steps"): SACHER stores k = 4 relabelled copies of every step, so the comparison's 1M rows
# hold only its last ~200k env steps while SAC and DDPG keep their last 1M. Here the capacity
# is 5M rows, room for every row of a ~1M-step trial (5 rows per env step), the rest the
# comparison's SACHER entry, seeds 0 and 1 to 400 epochs: against the comparison's SACHER
# seeds 0 and 1 (same keys and seeds but the capacity). A 5M-row ring takes 440 MB of memory
# and of every checkpoint.
name: replay_capacity
env:
  name: uav
  success_mode: arrival
algorithms:
  - name: sacher
    agent: {input_features: goal_obstacles2, initial_alpha: 0.1}
    replay: {her_strategy: future, capacity: 5000000}
seeds: [0, 1]
train:
  epochs: 400
  episodes_per_epoch: 20
  schedule: per_episode
  updates_per_episode: 100
  random_steps: 5000
  learning_starts: 5000
  checkpoint_every: 5
evaluation:
  episodes: 100
  final_fraction: 0.1
report:
  best_algorithm: sacher
  paths: 4
tracking:
  enabled: false
