name: tiny
env:
  name: point
  half_width: 1
  step_size: 0.10000000000000001
  goal_radius: 0.10000000000000001
  max_steps: 10
  reward: sparse
algorithms: [{name: sac, preset: sac, agent: {algorithm: sac, input_features: raw, hidden: [16, 16], activation: relu, lr_actor: 0.00029999999999999997, lr_critic: 0.00029999999999999997, lr_alpha: 0.00029999999999999997, gamma: 0.98999999999999999, tau: 0.0050000000000000001, batch_size: 16, target_entropy: -1, initial_alpha: 1, learn_alpha: true, log_std_min: -20, log_std_max: 2, actor_update_interval: 1, target_update_interval: 1, exploration_noise: 0.10000000000000001, policy_noise: 0.20000000000000001, noise_clip: 0.5, policy_delay: 2, normalize_observations: false, normalizer_clip: 5, normalizer_eps: 0.01, device: cpu}, replay: {sampler: uniform, her_strategy: episode, her_k: 4, her_variant: stored, capacity: 1000000, n_step: 1}}, {name: ddpg, preset: ddpg, agent: {algorithm: ddpg, input_features: raw, hidden: [16, 16], activation: relu, lr_actor: 0.00029999999999999997, lr_critic: 0.00029999999999999997, lr_alpha: 0.00029999999999999997, gamma: 0.98999999999999999, tau: 0.0050000000000000001, batch_size: 16, target_entropy: -1, initial_alpha: 1, learn_alpha: true, log_std_min: -20, log_std_max: 2, actor_update_interval: 1, target_update_interval: 1, exploration_noise: 0.10000000000000001, policy_noise: 0.20000000000000001, noise_clip: 0.5, policy_delay: 2, normalize_observations: false, normalizer_clip: 5, normalizer_eps: 0.01, device: cpu}, replay: {sampler: uniform, her_strategy: episode, her_k: 4, her_variant: stored, capacity: 1000000, n_step: 1}}]
seeds: [0]
train:
  epochs: 2
  episodes_per_epoch: 2
  schedule: per_episode
  updates_per_episode: 2
  updates_per_step: 1
  random_steps: 20
  learning_starts: 20
  checkpoint_every: 1
  threads: 1
  tensorboard: true
evaluation:
  episodes: 3
  seed: 20220614
  final_fraction: 0.10000000000000001
runner:
  workers: 0
  launcher: local
  slurm:
    cpus_per_task: 1
    mem: 2G
    time: 24:00:00
    partition: ""
    account: ""
    extra_lines: []
    sbatch: sbatch
    job_name: ""
report:
  best_algorithm: sac
  paths: 4
  plots: false
tracking:
  enabled: false
  path: 0
  vehicle:
    mass: 1.5
    inertia: [0.034756299999999997, 0.0458929, 0.097699999999999995]
    arm_length: 0.215
    k_f: 8.5485800000000001e-06
    k_m_ratio: 0.016
    omega_max: 838
    cant_deg: 30
    dihedral_deg: 0
    rotors: 6
    gravity: 9.8100000000000005
  gains:
    k1: 3
    k2: 3
    k3: 8
    k4: 8
    ki: 0
    integral_limit: 1
  robust_gains:
    k1: 4
    k2: 4
    k3: 8
    k4: 8
    ki: 4
    integral_limit: 1
  robust: false
  saturation: shrink_sideways
  dt: 0.001
  log_interval: 0.01
  start: on_reference
  hold_time: 0
  settle_time: 5
  mismatch:
    mass_scale: 1
    inertia_scale: 1
    rotor_lag: 0
    drag: 0
  tilt:
    enabled: true
    margin: 0.59999999999999998
    max_angle_deg: 35
    bandwidth: 20
  feasibility:
    max_error: 0.20000000000000001
    divergence_error: 10
