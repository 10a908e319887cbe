# A screen of DDPG+HER's own levers (docs/results.md, "Baseline tuning"): the comparison's
# DDPG+HER took plain DDPG's exploration noise and no tuning of its own, leads plain DDPG in
# epochs 61-80 and then stalls as its 1M-row replay starts overwriting (HER's k = 4 stored
# copies leave it the memory of its last ~200k env steps, where DDPG keeps 1M). Five settings,
# 2 seeds x 150 epochs each (1,500 trial-epochs, more than DDPG's or SAC's tuning):
#   comparison     the comparison's entry as it is (exploration noise 0.2, 1M rows)
#   capacity_5M    replay equal in env steps to plain DDPG's: 5M rows, room for every row of a
#                  trial (replay_capacity.yaml asked the same of SACHER)
#   action_penalty the HER paper's penalty on the actor's squared actions (weight 1, OpenAI
#                  baselines' action_l2)
#   noise_0.1, noise_0.3   the exploration noise of the baselines' tuning grid
# Decided on the validation set (heldout.csv, evaluation.validation_seed): the best setting
# goes to 4 seeds x 400 epochs (ddpg_her_400.yaml) when it beats the comparison's entry there.
name: ddpg_her_screen
env:
  name: uav
  success_mode: arrival
algorithms:
  - name: ddpg_her
    agent: {input_features: goal_obstacles2, exploration_noise: 0.2}
    replay: {her_strategy: future}
variants:
  - {label: comparison, set: {agent.exploration_noise: 0.2}}
  - {label: capacity_5M, set: {replay.capacity: 5000000}}
  - {label: action_penalty, set: {agent.action_penalty: 1.0}}
  - {label: noise_0.1, set: {agent.exploration_noise: 0.1}}
  - {label: noise_0.3, set: {agent.exploration_noise: 0.3}}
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
  best_algorithm: ddpg_her+comparison
  paths: 4
tracking:
  enabled: false
