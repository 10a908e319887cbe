# Third calibration of SACHER on bit flipping at n = 40, seed 100 (none of the study's seeds),
# read on its curve and its losses. At n = 40 the n = 20 setting (bit_flipping_budget.yaml: two
# gradient steps per env step at learning rate 3e-4) diverged with either target entropy, -1 and
# -40: the critic loss rose from about 1 at epoch 13 to 8e4-8e8 at epoch 20
# (docs/results/standard/bit_flipping_n40_calibrations/). With one step per env step, or a third
# of the learning rate, it stayed near 1.5 but arrived on no curve task in 20 (10) epochs
# (bit_flipping_n40_calibration2.yaml, stopped). This one keeps the n = 20 setting and clips the
# TD target to [-1 / (1 - gamma), 0] = [-50, 0], as the HER paper does for its -1 / 0 rewards
# (agent.target_min, agent.target_max), with either target entropy:
#   clip_entropy_-1: the n = 20 setting's target entropy
#   clip_entropy_-40: SB3's -dim(A)
# Both ran 40 epochs (60 and 23 % on the curve tasks at epoch 40); clip_entropy_-1, the better,
# was then extended to 80 epochs (--resume --only sacher+clip_entropy_-1), so epochs: 80 here.
name: bit_flipping_n40_calibration3
env:
  name: bit_flipping
  n_bits: 40
algorithms:
  - name: sacher
    agent: {gamma: 0.98, initial_alpha: 0.05, target_min: -50, target_max: 0}
    replay: {her_strategy: future, her_k: 4, her_variant: sampled}
variants:
  - {label: clip_entropy_-1, set: {agent.target_entropy: -1}}
  - {label: clip_entropy_-40, set: {agent.target_entropy: -40}}
seeds: [100]
train:
  epochs: 80
  episodes_per_epoch: 50
  schedule: per_step
  updates_per_step: 2
  random_steps: 1000
  learning_starts: 1000
  checkpoint_every: 5
  tensorboard: false
evaluation:
  episodes: 100
  final_fraction: 0.1
  validation_episodes: 1000
report:
  best_algorithm: sacher+clip_entropy_-1
  paths: 0
