# SAC on Pendulum-v1 at RLtools' benchmark configuration (rl-tools/rl-tools,
# src/rl/environments/pendulum/sac/cpu/training.h with the library's SAC and loop defaults):
# 10k env steps, the first 100 uniformly random, then one update per step (RLtools: 9,900
# updates; sacher 9,800: it stores an episode when the episode ends, so its first update comes
# after the first 200-step episode),
# actor and critics 64 x 64 (ReLU), batch 100, Adam 1e-3, gamma 0.99, tau 0.005, temperature
# learned from 0.5 towards -dim(A), replay of 10k transitions. For the speed figure: the
# whole command is timed (scripts/bench_standard.py); one seed, no plots, no tensorboard, 10
# held-out episodes.
name: pendulum_rltools
env:
  name: pendulum
algorithms:
  - name: sac
    agent: {hidden: [64, 64], lr_actor: 1.0e-3, lr_critic: 1.0e-3, lr_alpha: 1.0e-3,
            batch_size: 100, gamma: 0.99, tau: 0.005, initial_alpha: 0.5}
    replay: {capacity: 10000}
seeds: [0]
train:
  epochs: 1
  episodes_per_epoch: 50
  schedule: per_step
  updates_per_step: 1
  random_steps: 100
  learning_starts: 100
  checkpoint_every: 1
  tensorboard: false
evaluation:
  episodes: 10
  validation_episodes: 10
report:
  plots: false
  paths: 0
