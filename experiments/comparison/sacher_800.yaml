# The comparison's SACHER (initial temperature 1; experiments/comparison.yaml) to 800 epochs
# (~1.7M env steps), on four seeds that took no part in any decision (4 to 7), to ask whether
# the clean success on the unforced tasks keeps rising past 600 epochs (94.7 % on seeds 0-3)
# to the 95 % target. Seeds 4 and 5 ran as continuations of their 600-epoch trials in
# sacher_600.yaml (sacher run RUN/config.yaml --out RUN --resume --set train.epochs=800),
# seeds 6 and 7 from scratch (--set 'seeds=[6,7]'); a trial repeats exactly given its seed,
# so the first 600 epochs of seeds 4 and 5 are sacher_600's rows.
name: sacher_800
env:
  name: uav
  success_mode: arrival
algorithms:
  - name: sacher
    agent: {input_features: goal_obstacles2, initial_alpha: 1}
    replay: {her_strategy: future}
seeds: [4, 5, 6, 7]
train:
  epochs: 800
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
