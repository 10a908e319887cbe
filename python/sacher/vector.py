"""sacher.VectorEnv: n envs of one name stepped in C++ in one call, with the GIL released.
Observations, rewards and flags are numpy arrays over the vector env's own buffers: no copy per
step, and the next step overwrites them (copy what you keep). Autoreset as Gymnasium's vector
envs: "same_step" (Gymnasium 0.29, the default: a finished env resets within the step, its last
observation in info["final_observation"], rows marked by info["_final_observation"]) or
"next_step" (Gymnasium 1.x: the step after an episode's last resets that env and ignores its
action)."""
import numpy as np

from . import _sacher
from .envs import reset_arguments
from .spaces import env_spaces


class VectorEnv:
    """n copies of env `name` with `options` (the env's YAML keys)."""

    metadata = {"render_modes": [], "autoreset_mode": "same_step"}

    def __init__(self, name, n, autoreset_mode="same_step", **options):
        if autoreset_mode not in ("same_step", "next_step"):
            raise ValueError(f"VectorEnv: autoreset_mode {autoreset_mode!r}: expected "
                             "'same_step' or 'next_step'")
        self._core = _sacher.VectorEnv(name, int(n), options, autoreset_mode == "next_step")
        self.name = name
        self.num_envs = self._core.num_envs
        self.autoreset_mode = autoreset_mode
        self.metadata = dict(VectorEnv.metadata, autoreset_mode=autoreset_mode)
        self.single_observation_space, self.single_action_space = env_spaces(self._core)
        self.observation_space, self.action_space = env_spaces(self._core, batch=self.num_envs)
        self.render_mode = None

    def reset(self, *, seed=None, options=None):
        """Resets every env; env i is seeded with seed + i (Gymnasium's rule);
        options={"task": [[...], ...]} gives one task per env."""
        seed, tasks = reset_arguments("VectorEnv.reset", seed, options)
        if tasks is not None:
            tasks = np.asarray(tasks, dtype=np.float64)
            if tasks.ndim != 2:
                raise ValueError(f"VectorEnv.reset: options['task'] must hold one task per env "
                                 f"(shape ({self.num_envs}, task size)), got {tasks.shape}")
            tasks = tasks.tolist()
        return self._core.reset(seed, tasks)

    def step(self, actions):
        """(obs, rewards, terminated, truncated, infos) for actions [num_envs, action_dim]."""
        return self._core.step(actions)

    def close(self):
        pass

    def __repr__(self):
        return f"<sacher.VectorEnv {self.name} x {self.num_envs} ({self.autoreset_mode})>"
