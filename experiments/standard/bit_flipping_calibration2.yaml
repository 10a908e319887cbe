# Second calibration of SACHER on bit flipping, n = 20, seed 100 (none of the study's), read on
# its curve over the 100 fixed tasks: what lifts success within the 40k env-step budget. The
# first calibration (bit_flipping_calibration.yaml) kept the target entropy at -1 (SB3's -20
# did worse: 58 against 76 % after 40 epochs). 60 epochs instead of 40, so that a trial flies
# about the whole 40k env-step budget (a solved episode ends early: 40 epochs flew 27-29k). From
# the first round's setting:
#   base: as it is
#   updates_2: two gradient steps per env step
#   her_k_8: 8 relabelled goals per stored transition instead of 4
name: bit_flipping_calibration2
env:
  name: bit_flipping
  n_bits: 20
algorithms:
  - name: sacher
    agent: {gamma: 0.98, initial_alpha: 0.05}
    replay: {her_strategy: future, her_k: 4, her_variant: sampled}
variants:
  - {label: base, set: {replay.her_k: 4}}
  - {label: updates_2, set: {train.updates_per_step: 2}}
  - {label: her_k_8, set: {replay.her_k: 8}}
seeds: [100]
train:
  epochs: 60
  episodes_per_epoch: 50
  schedule: per_step
  updates_per_step: 1
  random_steps: 1000
  learning_starts: 1000
  checkpoint_every: 5
  tensorboard: false
evaluation:
  episodes: 100
  final_fraction: 0.1
  validation_episodes: 1000
report:
  best_algorithm: sacher+base
  paths: 0
