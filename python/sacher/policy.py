"""sacher.load_policy: an exported TorchScript policy as a callable on numpy batches."""
import numpy as np


class Policy:
    """A policy file of `sacher run` (policy.pt, best_policy.pt). Called on observations, it
    returns actions in the agent units sacher's Python envs take ([-1, 1]^action_dim): the
    file's environment actions divided by its action scale, in float32, as `sacher eval`
    feeds them to the env."""

    def __init__(self, path):
        import torch  # Debian's python3-torch; the set-up installs it

        self.path = str(path)
        try:
            self._module = torch.jit.load(self.path, map_location="cpu")
        except (RuntimeError, ValueError, OSError) as e:
            raise ValueError(f"{self.path}: not a TorchScript policy file ({e})") from None
        self._module.eval()
        self._torch = torch
        try:
            self.obs_dim = int(self._module.obs_dim)
            self.goal_dim = int(self._module.goal_dim)
            self.action_dim = int(self._module.action_dim)
            self.env_id = str(self._module.env_id)
            self.algorithm = str(self._module.algorithm)
            self.action_scale = np.asarray(list(self._module.action_scale), dtype=np.float32)
        except AttributeError as e:
            raise ValueError(f"{self.path}: not a sacher policy file ({e})") from None

    def inputs(self, obs):
        """The network's raw inputs [n, obs_dim + goal_dim] (float32) of a goal env's dict
        observation, of an array of raw inputs, or of a batch of either."""
        if isinstance(obs, dict):
            parts = [np.asarray(obs["observation"], dtype=np.float32)]
            if self.goal_dim > 0:
                parts.append(np.asarray(obs["desired_goal"], dtype=np.float32))
            x = np.concatenate(parts, axis=-1)
        else:
            x = np.asarray(obs, dtype=np.float32)
        width = self.obs_dim + self.goal_dim
        if x.ndim not in (1, 2) or x.shape[-1] != width:
            raise ValueError(f"{self.path}: expected inputs of width {width} (obs_dim "
                             f"{self.obs_dim} + goal_dim {self.goal_dim}), got shape {x.shape}")
        return np.ascontiguousarray(x)

    def env_actions(self, obs):
        """The file's own output: environment actions (scaled), [n, action_dim] or
        [action_dim] for one observation."""
        x = self.inputs(obs)
        single = x.ndim == 1
        with self._torch.no_grad():
            out = self._module(self._torch.from_numpy(x.reshape(-1, x.shape[-1]))).numpy()
        return out[0] if single else out

    def __call__(self, obs):
        return (self.env_actions(obs) / self.action_scale).astype(np.float32)

    def __repr__(self):
        return f"<sacher.Policy {self.algorithm} for {self.env_id} from {self.path}>"


def load_policy(path):
    """The policy file at `path` (a sacher TorchScript export)."""
    return Policy(path)
