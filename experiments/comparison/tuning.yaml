# Baseline tuning for the comparison (docs/results.md): each baseline's own key hyperparameters
# with the recipe's shared levers (experiments/comparison.yaml), 2 seeds x 60 epochs x 20
# episodes, decided on the 100 fixed tasks (the curve's final clean success), never on the
# held-out test set. SACHER's setting was tuned the same way (docs/learning.md).
#   DDPG: exploration noise 0.1 / 0.2 / 0.3.     TD3 (no HER): its defaults.
#   SAC: learned temperature (initial 0.1) with target entropy -1 (the recipe's) or -3; a fixed
#   temperature 0.001 / 0.003 / 0.01 (for SAC a fixed alpha and a reward scale are one lever:
#   scaling the reward by c is alpha / c).
# Trials run DDPG and TD3 first (the shorter ones).
name: tuning
env:
  name: uav
  success_mode: arrival
algorithms:
  - name: ddpg
    agent: {input_features: goal_obstacles2}
  - name: td3
    agent: {input_features: goal_obstacles2}
  - name: sac
    agent: {input_features: goal_obstacles2, initial_alpha: 0.1}
variants:
  - grid: {agent.exploration_noise: [0.1, 0.2, 0.3]}
    algorithms: [ddpg]
  - {label: learned_entropy_-1, algorithms: [sac], set: {agent.target_entropy: -1}}
  - {label: learned_entropy_-3, algorithms: [sac], set: {agent.target_entropy: -3}}
  - {label: fixed_alpha_0.001, algorithms: [sac], set: {agent.learn_alpha: false, agent.initial_alpha: 0.001}}
  - {label: fixed_alpha_0.003, algorithms: [sac], set: {agent.learn_alpha: false, agent.initial_alpha: 0.003}}
  - {label: fixed_alpha_0.01, algorithms: [sac], set: {agent.learn_alpha: false, agent.initial_alpha: 0.01}}
seeds: [0, 1]
train:
  epochs: 60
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
  best_algorithm: ddpg+exploration_noise=0.1
  paths: 4
tracking:
  enabled: false
