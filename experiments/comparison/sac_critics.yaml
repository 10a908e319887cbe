# Why plain SAC trails DDPG without HER (docs/results.md, "Baseline tuning"), asked of SAC
# itself: td3_parts.yaml finds that twin critics alone take DDPG down to SAC's level. These
# variants give SAC a single critic (agent.critics: 1, the minimum over critics becomes the
# critic itself) and nothing else, at the tuning's budget and levers (2 seeds x 60 epochs x 20
# episodes), for the tuning's best SAC setting (a fixed temperature 0.003) and for the recipe's
# learned one (target entropy -1). Their twin-critic counterparts are the tuning's
# sac+fixed_alpha_0.003 and sac+learned_entropy_-1 rows.
name: sac_critics
env:
  name: uav
  success_mode: arrival
algorithms:
  - name: sac
    agent: {input_features: goal_obstacles2, initial_alpha: 0.1, critics: 1}
variants:
  - {label: one_critic_fixed_alpha_0.003, set: {agent.learn_alpha: false, agent.initial_alpha: 0.003}}
  - {label: one_critic_learned_entropy_-1, set: {agent.target_entropy: -1}}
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
  best_algorithm: sac+one_critic_fixed_alpha_0.003
  paths: 4
tracking:
  enabled: false
