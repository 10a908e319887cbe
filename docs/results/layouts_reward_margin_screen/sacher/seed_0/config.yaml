experiment: layouts_reward_margin_screen
trial: 0
algorithm: {name: sacher, preset: sacher, agent: {algorithm: sac, input_features: range_sensor, hidden: [256, 256], activation: relu, lr_actor: 0.0003, lr_critic: 0.0003, lr_alpha: 0.0003, critics: 2, gamma: 0.99, tau: 0.005, batch_size: 256, target_entropy: -1, initial_alpha: 1, learn_alpha: true, log_std_min: -20, log_std_max: 2, cql_weight: 0, cql_actions: 10, use_sde: false, log_std_init: -3, sde_sample_freq: -1, actor_update_interval: 1, target_update_interval: 1, action_penalty: 0, target_min: 0, target_max: 0, normalize_observations: false, normalizer_clip: 5, normalizer_eps: 0.01, device: cpu}, replay: {sampler: her, her_strategy: future, her_k: 4, her_variant: stored, capacity: 1000000, n_step: 1}}
seed: 0
env:
  name: uav
  v1: 2
  v2: 0.5
  dt: 0.1
  tau_max: 0.5
  max_steps: 200
  z0: 10
  psi_dot0: 0
  obstacles: [[5, 5, 1], [5, 10, 1], [5, 15, 1], [10, 5, 1], [10, 10, 1], [10, 15, 1], [15, 5, 1], [15, 10, 1], [15, 15, 1]]
  k1: 0.001
  k2: 0.0001
  c1: 10
  c2: 1.5
  arena: [0, 20, 0, 20]
  obstacle_clearance: 0.5
  min_start_goal_distance: 2
  goal_radius: 1
  success_mode: arrival
  walls: true
  wall_margin: 4
  layout: random
  planner_reference: true
  obstacle_count: [6, 12]
  obstacle_radius: [0.5, 1.5]
  obstacle_gap: 1
  layout_seed: 0
  sensed_obstacles: 3
  rays: 16
  sensor_range: 5
train:
  epochs: 100
  steps_per_epoch: 0
  episodes_per_epoch: 20
  schedule: per_episode
  updates_per_episode: 100
  updates_per_step: 1
  train_freq: 1
  random_steps: 5000
  learning_starts: 5000
  checkpoint_every: 5
  lr_decay_start: 1
  lr_final_scale: 0
  threads: 1
  tensorboard: true
evaluation:
  episodes: 100
  seed: 20220614
  final_fraction: 0.1
  validation_episodes: 1000
  validation_seed: 1
  test_split_episodes: 5000
  test_split_seed: 20261224
