# Learning study (docs/learning.md), round 3: the recipe with twice the gradient steps (100
# after each episode instead of 50), four seeds, 150 epochs x 20 episodes (~400k env steps),
# evaluation on the 100 fixed tasks after every epoch. Levers that depart from the paper's
# preset: goal-relative input features with the nearest obstacle (the same information as the
# raw input), `future` HER goals (Sec. 2.2 uses `episode`), initial temperature 0.1 (the paper
# gives none), 100 updates per episode (Algorithm 1 leaves N open). Everything else is Table 1
# and Algorithm 1: k = 4 stored HER copies, 256x256 networks, batch 256, gamma 0.99.
name: study_recipe_updates100
env:
  name: uav
  success_mode: arrival
algorithms:
  - name: sacher
    preset: sacher
    agent: {input_features: goal_obstacle, initial_alpha: 0.1}
    replay: {her_strategy: future}
seeds: [0, 1, 2, 3]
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
  best_algorithm: sacher
  paths: 4
tracking:
  enabled: true
