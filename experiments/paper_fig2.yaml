# The paper's Fig. 2 experiment at full scale (Lee & Moon 2023, Sec. 4): SACHER vs SAC vs DDPG,
# four seeds each, 1000 epochs x 50 episodes x 200 steps = 10 million env steps per trial,
# Table 1 hyperparameters (the presets' defaults), evaluation after every epoch on 100 fixed
# start/goal pairs. Gradient steps follow Algorithm 1: a batch of updates after each episode.
# Cost on this 2-core machine: see the README's performance section.
name: paper_fig2
env:
  name: uav
  success_mode: arrival
algorithms:
  - name: sacher
  - name: sac
  - name: ddpg
seeds: [0, 1, 2, 3]
train:
  epochs: 1000
  episodes_per_epoch: 50
  schedule: per_episode
  updates_per_episode: 50
  random_steps: 10000
  learning_starts: 10000
  checkpoint_every: 10
evaluation:
  episodes: 100
  final_fraction: 0.1
report:
  best_algorithm: sacher
  paths: 4
tracking:
  enabled: true
