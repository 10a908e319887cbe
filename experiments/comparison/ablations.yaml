# Leave-one-out ablations of SACHER's recipe (docs/results.md): the recipe, and the recipe with
# one lever back to its plain value, 2 seeds x 150 epochs x 20 episodes (~400k env steps):
#   no_map: input features goal_relative (the goal in the body frame, no obstacle centres)
#   updates_50: 50 gradient steps after each episode instead of 100
#   alpha_1: initial temperature 1 (SB3's default) instead of 0.1
#   episode_goals: the paper's `episode` HER goals instead of `future`
name: ablations
env:
  name: uav
  success_mode: arrival
algorithms:
  - name: sacher
    agent: {input_features: goal_obstacles2, initial_alpha: 0.1}
    replay: {her_strategy: future}
variants:
  - {label: recipe, set: {agent.input_features: goal_obstacles2}}
  - {label: no_map, set: {agent.input_features: goal_relative}}
  - {label: updates_50, set: {train.updates_per_episode: 50}}
  - {label: alpha_1, set: {agent.initial_alpha: 1}}
  - {label: episode_goals, set: {replay.her_strategy: episode}}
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
  best_algorithm: sacher+recipe
  paths: 4
tracking:
  enabled: false
