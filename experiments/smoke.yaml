# Smoke experiment: every algorithm preset of the paper's comparison on the UAV task, tiny
# networks and a few epochs. It checks the whole pipeline (training, checkpoints, report,
# figures, tracking) in about a minute; CI runs it locally, resumed and through Slurm.
name: smoke
env:
  name: uav
algorithms:
  - name: sacher
    agent: {hidden: [64, 64], batch_size: 64}
  - name: sac
    agent: {hidden: [64, 64], batch_size: 64}
  - name: ddpg
    agent: {hidden: [64, 64], batch_size: 64}
seeds: [0]
train:
  epochs: 4
  episodes_per_epoch: 4
  schedule: per_episode
  updates_per_episode: 25
  random_steps: 400
  learning_starts: 400
  checkpoint_every: 2
evaluation:
  episodes: 10
  validation_episodes: 200     # the validation set (1000 by default)
report:
  best_algorithm: sacher
  paths: 4
tracking:
  enabled: true
