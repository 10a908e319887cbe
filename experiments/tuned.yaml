# The tuned recipe of docs/learning.md for the paper's comparison: SACHER, SAC and DDPG with
# the same levers, so that HER stays the only difference between SACHER and SAC. Four seeds,
# 400 epochs x 20 episodes (about 1M env steps per trial: once a policy arrives, episodes end
# after ~120 steps), evaluation after every epoch on the 100 fixed tasks. Levers that depart
# from the paper's preset (paper_fig2.yaml):
#   - input_features: goal_obstacles2 - the bearing to the goal as cos / sin, distance,
#     altitude, yaw rate, scaled position, heading as cos / sin and the two nearest obstacles'
#     centres in the body frame, computed from the same raw [x, y, z, psi, psi_dot, gx, gy]
#     (policy.pt still takes the raw input);
#   - initial_alpha: 0.1 (SAC and SACHER; the paper gives no initial temperature);
#   - her_strategy: future (SACHER; Sec. 2.2 uses `episode`);
#   - updates_per_episode: 100 gradient steps after each episode (Algorithm 1 leaves N open;
#     the paper's preset here uses 50).
# Everything else is Table 1 and Algorithm 1 (k = 4 stored HER copies, 256x256 networks).
# SACHER's part is the study's round 4 (experiments/study/obstacles2_updates100_1m.yaml).
name: tuned
env:
  name: uav
  success_mode: arrival
algorithms:
  - name: sacher
    agent: {input_features: goal_obstacles2, initial_alpha: 0.1}
    replay: {her_strategy: future}
  - name: sac
    agent: {input_features: goal_obstacles2, initial_alpha: 0.1}
  - name: ddpg
    agent: {input_features: goal_obstacles2}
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
