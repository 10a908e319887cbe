# The toy point-goal environment with sparse rewards: SACHER (SAC + HER) learns it in a few
# thousand updates; plain SAC and DDPG without HER rarely see a success. The learning tests
# use these settings.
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
  - name: ddpg_her
    agent: {hidden: [64, 64], batch_size: 128}
seeds: [0]
train:
  epochs: 10
  episodes_per_epoch: 20
  schedule: per_episode
  updates_per_episode: 30
  random_steps: 300
  learning_starts: 300
  checkpoint_every: 10
evaluation:
  episodes: 100
report:
  paths: 4
