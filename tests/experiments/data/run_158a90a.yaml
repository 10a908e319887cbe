name: tiny
env: {name: point, max_steps: 10}
algorithms:
  - name: sac
    agent: {hidden: [16, 16], batch_size: 16}
  - name: ddpg
    agent: {hidden: [16, 16], batch_size: 16}
seeds: [0]
train: {epochs: 2, episodes_per_epoch: 2, updates_per_episode: 2, random_steps: 20, learning_starts: 20, checkpoint_every: 1}
evaluation: {episodes: 3}
report: {plots: false}
