# The toy point-goal environment with sparse rewards (-1 until the point is within 0.1 of the
# goal): the paper's comparison in a minute. With HER (SACHER, DDPG+HER) the task is solved in
# a few thousand updates; plain SAC and DDPG without HER rarely see a success in the same budget.
name: point_learning
env:
  name: point
  reward: sparse
  half_width: 1.0
  step_size: 0.1
  goal_radius: 0.1
  max_steps: 30
algorithms:
  - name: sacher
    agent: {hidden: [64, 64], batch_size: 128}
  - name: sac
    agent: {hidden: [64, 64], batch_size: 128}
  - name: ddpg
    agent: {hidden: [64, 64], batch_size: 128}
  - name: ddpg_her
    agent: {hidden: [64, 64], batch_size: 128}
seeds: [0, 1, 2, 3]
train:
  epochs: 12
  episodes_per_epoch: 20
  schedule: per_episode
  updates_per_episode: 30
  random_steps: 300
  learning_starts: 300
  checkpoint_every: 4
evaluation:
  episodes: 100
  final_fraction: 0.25
report:
  paths: 4
