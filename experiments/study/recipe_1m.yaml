# Learning study (docs/learning.md): the chosen recipe for SACHER, four seeds, to about 1M env
# steps (400 epochs x 20 episodes: once the policy arrives, episodes end after ~120 steps),
# evaluation on the 100 fixed tasks after every epoch. Its first 60 epochs are bit for bit
# those of reduced.yaml's SACHER trials (same keys and seeds). Levers that
# depart from the paper's preset: goal-relative input features with the nearest obstacle
# (the same information as the raw input), `future` HER goals (Sec. 2.2 uses `episode`),
# initial temperature 0.1 (the paper gives none). Everything else is Table 1 and Algorithm 1:
# k = 4 stored HER copies, 50 updates after each 200-step episode, 256x256 networks.
name: study_recipe_1m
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
  epochs: 400
  episodes_per_epoch: 20
  schedule: per_episode
  updates_per_episode: 50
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
