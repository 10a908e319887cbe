# The comparison's SACHER (initial temperature 1; experiments/comparison.yaml) with its learning
# rates decayed over the second half of training: constant through epoch 201, then linear
# towards 0 (0.5 % of each rate in epoch 400; train.lr_decay_start, train.lr_final_scale). A
# change of Table 1's learning rate, to ask whether the seeds' scattered misses on the unforced
# tasks are noise of the last updates; compared with the comparison's trials of the same seeds.
# Seeds 0 and 1 ran first, seeds 2 and 3 later (--set 'seeds=[2,3]', collected beside them).
name: sacher_lr_decay
env:
  name: uav
  success_mode: arrival
algorithms:
  - name: sacher
    agent: {input_features: goal_obstacles2, initial_alpha: 1}
    replay: {her_strategy: future}
seeds: [0, 1, 2, 3]
train:
  epochs: 400
  episodes_per_epoch: 20
  schedule: per_episode
  updates_per_episode: 100
  random_steps: 5000
  learning_starts: 5000
  checkpoint_every: 5
  lr_decay_start: 0.5
  lr_final_scale: 0.0
evaluation:
  episodes: 100
  final_fraction: 0.1
report:
  best_algorithm: sacher
  paths: 4
tracking:
  enabled: false
