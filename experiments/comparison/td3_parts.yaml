# Why plain SAC trails DDPG without HER (docs/results.md, "Baseline tuning"): TD3 is DDPG plus
# three parts, and it falls to SAC's level there (tuning.yaml: DDPG 0.1 noise against TD3). These
# variants put TD3's parts back one by one on top of DDPG, with the tuning's budget and levers
# (2 seeds x 60 epochs x 20 episodes), so the part that costs DDPG is the one whose removal
# brings TD3 back up. SAC shares the first part, the minimum of twin critics in its target.
#   twin_critics: twin critics only (the actor and targets every update, no target smoothing)
#   twin_smoothing: twin critics and target policy smoothing, no delay
#   twin_delay: twin critics and the delayed actor and targets, no target smoothing
# TD3 with all three and DDPG with none are the tuning's td3 and ddpg+exploration_noise=0.1 rows
# (the same exploration noise, 0.1).
name: td3_parts
env:
  name: uav
  success_mode: arrival
algorithms:
  - name: td3
    agent: {input_features: goal_obstacles2}
variants:
  - label: twin_critics
    set: {agent.actor_update_interval: 1, agent.target_update_interval: 1, agent.policy_noise: 0}
  - label: twin_smoothing
    set: {agent.actor_update_interval: 1, agent.target_update_interval: 1}
  - label: twin_delay
    set: {agent.policy_noise: 0}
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
  best_algorithm: td3+twin_critics
  paths: 4
tracking:
  enabled: false
