"""The spaces of sacher's envs: Gymnasium's own when Gymnasium is importable, otherwise small
stand-ins with the same attributes (shape, dtype, low, high, sample(), contains(), seed())."""
import numpy as np

try:
    import gymnasium
    from gymnasium import spaces as _gym_spaces
except ImportError:  # Gymnasium is not a Debian package: the package works without it
    gymnasium = None
    _gym_spaces = None

HAVE_GYMNASIUM = gymnasium is not None


class StandInBox:
    """A box of float32 values, as gymnasium.spaces.Box for the calls sacher's envs need."""

    def __init__(self, low, high, shape, dtype=np.float32, seed=None):
        self.shape = tuple(int(s) for s in shape)
        self.dtype = np.dtype(dtype)
        self.low = np.broadcast_to(np.asarray(low, dtype=self.dtype), self.shape).copy()
        self.high = np.broadcast_to(np.asarray(high, dtype=self.dtype), self.shape).copy()
        self.np_random = np.random.default_rng(seed)

    def seed(self, seed=None):
        self.np_random = np.random.default_rng(seed)
        return [seed]

    def sample(self):
        """Uniform where both bounds are finite, normal where both are infinite, and
        exponential from the finite bound where one is."""
        low, high = self.low.astype(np.float64), self.high.astype(np.float64)
        out = np.empty(self.shape)
        bounded = np.isfinite(low) & np.isfinite(high)
        out[bounded] = self.np_random.uniform(low[bounded], high[bounded])
        free = ~np.isfinite(low) & ~np.isfinite(high)
        out[free] = self.np_random.normal(size=free.sum())
        lower = np.isfinite(low) & ~np.isfinite(high)
        out[lower] = low[lower] + self.np_random.exponential(size=lower.sum())
        upper = ~np.isfinite(low) & np.isfinite(high)
        out[upper] = high[upper] - self.np_random.exponential(size=upper.sum())
        return out.astype(self.dtype)

    def contains(self, x):
        x = np.asarray(x)
        if x.shape != self.shape or not np.can_cast(x.dtype, self.dtype):
            return False
        return bool(np.all(x >= self.low) and np.all(x <= self.high))

    __contains__ = contains

    def __repr__(self):
        return f"Box({self.low.min()}, {self.high.max()}, {self.shape}, {self.dtype})"


class StandInDict:
    """A mapping of named spaces, as gymnasium.spaces.Dict."""

    def __init__(self, spaces, seed=None):
        self.spaces = dict(spaces)
        self.shape = None
        self.dtype = None
        if seed is not None:
            self.seed(seed)

    def seed(self, seed=None):
        for i, space in enumerate(self.spaces.values()):
            space.seed(None if seed is None else seed + i)
        return [seed]

    def sample(self):
        return {k: s.sample() for k, s in self.spaces.items()}

    def contains(self, x):
        return (isinstance(x, dict) and set(x) == set(self.spaces)
                and all(s.contains(x[k]) for k, s in self.spaces.items()))

    __contains__ = contains

    def __getitem__(self, key):
        return self.spaces[key]

    def keys(self):
        return self.spaces.keys()

    def __repr__(self):
        return "Dict(" + ", ".join(f"{k!r}: {s}" for k, s in self.spaces.items()) + ")"


def box(low, high, shape):
    """A float32 box: gymnasium.spaces.Box when Gymnasium is importable."""
    if HAVE_GYMNASIUM:
        return _gym_spaces.Box(low=low, high=high, shape=tuple(shape), dtype=np.float32)
    return StandInBox(low, high, shape)


def dict_space(spaces):
    """A Dict space: gymnasium.spaces.Dict when Gymnasium is importable."""
    if HAVE_GYMNASIUM:
        return _gym_spaces.Dict(spaces)
    return StandInDict(spaces)


def env_spaces(core, batch=None):
    """(observation_space, action_space) of a compiled env (or of `batch` of them at once):
    observations unbounded, actions in [-1, 1]^action_dim (agent units; the env scales and
    clips)."""
    lead = () if batch is None else (batch,)
    obs = box(-np.inf, np.inf, lead + (core.obs_dim,))
    if core.goal_dim > 0:
        goal = lead + (core.goal_dim,)
        obs = dict_space({"observation": obs,
                          "achieved_goal": box(-np.inf, np.inf, goal),
                          "desired_goal": box(-np.inf, np.inf, goal)})
    return obs, box(-1.0, 1.0, lead + (core.action_dim,))
