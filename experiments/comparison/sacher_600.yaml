# The comparison's SACHER (initial temperature 1; experiments/comparison.yaml) continued past
# its 400 epochs to 600 (~1.3M env steps), to ask whether more env steps close the gap to the
# targets (86 % held-out clean success, 95 % on the unforced tasks). Seeds 2 and 3 ran as
# continuations of their 400-epoch trials (sacher run RUN/config.yaml --resume --set
# train.epochs=600), seeds 0 and 1, then 4 and 5, from scratch (--set 'seeds=[0,1]'); a trial
# repeats exactly given its seed, so the first 400 epochs of seeds 0-3 are the comparison's rows.
name: sacher_600
env:
  name: uav
  success_mode: arrival
algorithms:
  - name: sacher
    agent: {input_features: goal_obstacles2, initial_alpha: 1}
    replay: {her_strategy: future}
seeds: [0, 1, 2, 3, 4, 5]
train:
  epochs: 600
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
