# Calibration of SACHER on bit flipping, n = 20, on a seed that is none of the study's (100),
# read on its curve over the 100 fixed tasks: the temperature's target entropy. The study
# (bit_flipping.yaml, first round) ran with the agent's default target entropy -1 (the paper's
# Table 1 value, -action_dim for the UAV), where SB3 takes -action_dim = -20 here; these rows
# say whether SB3's target is the better one, and with which initial temperature:
#   table1_alpha_0_05: target -1, initial temperature 0.05 (the first round's setting)
#   sb3_alpha_0_05: target -20, initial temperature 0.05
#   sb3_alpha_1: target -20, initial temperature 1 (SB3's defaults, both)
name: bit_flipping_calibration
env:
  name: bit_flipping
  n_bits: 20
algorithms:
  - name: sacher
    agent: {gamma: 0.98, initial_alpha: 0.05}
    replay: {her_strategy: future, her_k: 4, her_variant: sampled}
variants:
  - {label: table1_alpha_0_05, set: {agent.target_entropy: -1, agent.initial_alpha: 0.05}}
  - {label: sb3_alpha_0_05, set: {agent.target_entropy: -20, agent.initial_alpha: 0.05}}
  - {label: sb3_alpha_1, set: {agent.target_entropy: -20, agent.initial_alpha: 1}}
seeds: [100]
train:
  epochs: 40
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
  best_algorithm: sacher+sb3_alpha_0_05
  paths: 0
