# A reduced Fig. 2 that shows learning on a 2-core machine in under an hour: the recipe of
# docs/learning.md section 3 for SACHER, SAC and DDPG with the same levers (HER the only
# difference between SACHER and SAC), four seeds, 60 epochs x 20 episodes = 240k env steps per
# trial (2.4 % of the paper's 10M), 50 updates after each episode, Table 1 networks. Levers that
# depart from the paper's preset: goal-relative input features with the nearest obstacle,
# initial_alpha 0.1, `future` HER goals. tuned.yaml's recipe (the two nearest obstacles, 100
# updates per episode) learns cleaner, but the updates dominate a trial's time and twice as
# many would take the 32 minutes measured here to about an hour.
# The paper's preset at its own budget is paper_fig2.yaml; at 1M steps it is measured in
# docs/learning.md.
name: reduced
env:
  name: uav
algorithms:
  - name: sacher
    agent: {input_features: goal_obstacle, initial_alpha: 0.1}
    replay: {her_strategy: future}
  - name: sac
    agent: {input_features: goal_obstacle, initial_alpha: 0.1}
  - name: ddpg
    agent: {input_features: goal_obstacle}
seeds: [0, 1, 2, 3]
train:
  epochs: 60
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
