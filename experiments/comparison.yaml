# The comparison (docs/results.md): each algorithm with the recipe's shared levers (the two
# nearest obstacles as input features - map knowledge the paper's raw-state agent must learn -,
# 100 gradient steps after each episode, a 5000-step warm-up) and its own tuned setting, four
# seeds, 400 epochs x 20 episodes (~1M env steps). Reported on the held-out test set.
#   SACHER: SAC + HER with `future` goals (the study's round 4, docs/learning.md) and initial
#     temperature 1: four seeds of it (comparison/sacher_alpha_1.yaml) ended above the study's
#     0.1 (comparison/sacher_alpha_0_1.yaml, the earlier entry) on the fixed tasks' curve.
# The baselines take the setting experiments/comparison/tuning.yaml picked for them on the fixed
# tasks (docs/results.md, "Baseline tuning"):
#   SAC: temperature fixed at 0.003 (7.9 % curve clean success, against 4.9 % learned).
#   DDPG and DDPG+HER (the original HER pairing): exploration noise 0.2 (19.3 %, against 17.9 %
#     for 0.1 and 17.7 % for 0.3, inside the seed spread).
# Replay: capacity counts rows, and SACHER stores k = 4 relabelled copies of every step, so its
# 1M rows hold the last ~200k env steps while the baselines keep their whole history.
# Run in parts on two cores, by seeds and by algorithms (--only), each part its own folder:
#   sacher run experiments/comparison.yaml --set 'seeds=[0,1]' --only sacher --out runs/comparison_sacher_01
#   sacher run experiments/comparison.yaml --set 'seeds=[0,1]' --only sac,ddpg,ddpg_her --out runs/comparison_baselines_01
name: comparison
env:
  name: uav
  success_mode: arrival
algorithms:
  - name: sacher
    agent: {input_features: goal_obstacles2, initial_alpha: 1}
    replay: {her_strategy: future}
  - name: sac
    agent: {input_features: goal_obstacles2, learn_alpha: false, initial_alpha: 0.003}
  - name: ddpg
    agent: {input_features: goal_obstacles2, exploration_noise: 0.2}
  - name: ddpg_her
    agent: {input_features: goal_obstacles2, exploration_noise: 0.2}
    replay: {her_strategy: future}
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
  best_algorithm: sacher
  paths: 4
tracking:
  enabled: true
