# Learning study (docs/learning.md): candidate recipes on the paper's task (obstacles on,
# success = arrival), one seed each, 300k env steps (75 epochs x 20 episodes), evaluation on
# the 100 fixed tasks after every epoch. All keep Table 1's networks, learning rates, batch,
# gamma and 50 updates per episode; the levers each one changes are in its agent / replay keys.
name: study_candidates
env:
  name: uav
  success_mode: arrival
algorithms:
  # round 1: goal-relative features + nearest obstacle, `future` goals, alpha0 0.1, relabel
  # when sampled (capacity = 1M env steps), 5-step returns
  - name: obstacle_nstep5
    preset: sacher
    agent: {input_features: goal_obstacle, initial_alpha: 0.1}
    replay: {her_strategy: future, her_variant: sampled, n_step: 5}
  # round 2: the same features with the paper's stored HER copies (Algorithm 1, capacity 1M
  # rows = the last 200k env steps) and one-step returns
  - name: obstacle_stored
    preset: sacher
    agent: {input_features: goal_obstacle, initial_alpha: 0.1}
    replay: {her_strategy: future}
  # round 2: the two nearest obstacles
  - name: obstacles2_stored
    preset: sacher
    agent: {input_features: goal_obstacles2, initial_alpha: 0.1}
    replay: {her_strategy: future}
seeds: [0]
train:
  epochs: 75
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
  best_algorithm: obstacle_nstep5
  paths: 4
tracking:
  enabled: false
