# Second calibration of SACHER on bit flipping at n = 40, seed 100 (none of the study's seeds),
# read on its curve and its losses. The n = 20 setting (bit_flipping_budget.yaml: two gradient
# steps per env step at learning rate 3e-4) diverged at n = 40 with either target entropy, -1 and
# -40 (docs/results/standard/bit_flipping_n40_calibrations/): no arrival in 20 epochs, the critic
# loss rising from about 1 at epoch 13 to 8e4-8e8 at epoch 20, the temperature rising after it.
# The two variants halve the critics' step per env step, each in its own way:
#   updates_1: one gradient step per env step (the n = 20 base setting)
#   lr_1e-4: two steps per env step at a third of the learning rate
name: bit_flipping_n40_calibration2
env:
  name: bit_flipping
  n_bits: 40
algorithms:
  - name: sacher
    agent: {gamma: 0.98, initial_alpha: 0.05, target_entropy: -40}
    replay: {her_strategy: future, her_k: 4, her_variant: sampled}
variants:
  - {label: updates_1, set: {train.updates_per_step: 1}}
  - {label: lr_1e-4, set: {agent.lr_actor: 1.0e-4, agent.lr_critic: 1.0e-4}}
seeds: [100]
train:
  epochs: 30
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
  best_algorithm: sacher+updates_1
  paths: 0
