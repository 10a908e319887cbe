# One-critic SAC at the comparison's budget and seed count (docs/results.md, "Baseline tuning"):
# sac_critics.yaml found, on 2 seeds x 60 epochs, that one critic (agent.critics: 1) lifts SAC
# to DDPG's level, pointing at the twin-critic minimum as what holds plain SAC back on this
# task. Here the comparison's SAC entry (a fixed temperature 0.003, its tuned setting) with one
# critic and nothing else changed, seeds 0-3, 400 epochs: against the comparison's SAC, the
# same keys and seeds but the second critic.
name: sac_one_critic_400
env:
  name: uav
  success_mode: arrival
algorithms:
  - name: sac
    agent: {input_features: goal_obstacles2, learn_alpha: false, initial_alpha: 0.003, critics: 1}
seeds: [0, 1, 2, 3]
train:
  epochs: 400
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
  best_algorithm: sac
  paths: 4
tracking:
  enabled: false
