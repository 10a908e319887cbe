# Learning study (docs/learning.md), round 5: tuned.yaml's SAC and DDPG, the round-4 levers
# without HER (two nearest obstacles as features, 100 gradient steps after each episode,
# initial alpha 0.1 for SAC), two seeds each to 150 epochs x 20 episodes (~400k-600k env
# steps), the budget at which round 4's SACHER stood at 92.8 % success. Extend a finished run
# with `sacher run ... --resume --set train.epochs=400` (tuned.yaml's full budget).
name: study_tuned_without_her
env:
  name: uav
  success_mode: arrival
algorithms:
  - name: sac
    agent: {input_features: goal_obstacles2, initial_alpha: 0.1}
  - name: ddpg
    agent: {input_features: goal_obstacles2}
seeds: [0, 1]
train:
  epochs: 150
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
