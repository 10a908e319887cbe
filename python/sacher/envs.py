"""sacher's envs with Gymnasium's API: `make(name, **options)` builds any env of the C++
registry with its YAML keys as options. A goal env's observation is Gymnasium-Robotics' dict
(observation, achieved_goal, desired_goal); compute_reward / compute_terminated /
compute_truncated are vectorised over any leading batch shape, so SB3's HerReplayBuffer can
relabel. Where the reward reads more than the goals (the UAV's altitude term, eq. 9), each
step's info carries the reached observation as info["reached_observation"]; relabelling then
needs the stored infos (SB3: HerReplayBuffer(copy_info_dict=True))."""
import numpy as np

from . import _sacher
from .spaces import HAVE_GYMNASIUM, env_spaces, gymnasium

Error = _sacher.Error

_EnvBase = gymnasium.Env if HAVE_GYMNASIUM else object


def reset_arguments(where, seed, options):
    """(seed as int or None, options["task"] or None) of a reset; ValueError naming `where` for
    a seed that is not a non-negative integer or an option other than "task"."""
    options = dict(options or {})
    task = options.pop("task", None)
    if options:
        raise ValueError(f"{where}: unknown option(s) {sorted(options)}; the option on offer is "
                         "'task'")
    if seed is not None and (not isinstance(seed, (int, np.integer)) or seed < 0):
        raise ValueError(f"{where}: seed must be a non-negative integer, got {seed!r}")
    return (None if seed is None else int(seed)), task


class SacherEnv(_EnvBase):
    """One env of sacher's registry. Actions are agent units in [-1, 1]^action_dim (the env
    scales them by `action_scale` and clips); observations are float32 numpy arrays. An env
    without a goal (Pendulum, MountainCar) is this class: it has no compute_reward, so that
    SB3 does not take it for a goal env; goal envs are SacherGoalEnv."""

    metadata = {"render_modes": []}

    def __init__(self, name="uav", render_mode=None, **options):
        core = _sacher.Env(name, options)
        if type(self) is SacherEnv and core.goal_dim > 0:
            raise Error(f"{name} env ({core.id}) has a goal: build it with sacher.make or "
                        "SacherGoalEnv, whose compute_reward HER relabels with")
        self._setup(name, core, render_mode)

    def _setup(self, name, core, render_mode):
        if render_mode is not None:
            raise ValueError(f"sacher.make('{name}'): render_mode {render_mode!r}: sacher's envs "
                             "do not render (the report draws the paths)")
        self.render_mode = None
        self._core = core
        self.name = name
        self.observation_space, self.action_space = env_spaces(self._core)
        self.reward_range = (-float("inf"), float("inf"))
        self._goal = self._core.goal_dim > 0
        self._reads_obs = self._core.reward_reads_observation

    if not HAVE_GYMNASIUM:
        @property
        def unwrapped(self):
            """The env itself (as gymnasium.Env.unwrapped, for code written for wrappers)."""
            return self

    # Facts of the env.
    @property
    def env_id(self):
        """The C++ env's id, e.g. 'uav-landing-v0' (policy files name it)."""
        return self._core.id

    @property
    def max_steps(self):
        return self._core.max_steps

    @property
    def action_scale(self):
        """Env action = clip(action, -1, 1) * action_scale."""
        return np.asarray(self._core.action_scale, dtype=np.float32)

    @property
    def headline(self):
        """What sacher's reports rank this env's policies by: clean_success, success or return."""
        return self._core.headline

    @property
    def options(self):
        """Every option the env read, defaults included, as YAML text."""
        return self._core.resolved_yaml

    # Gymnasium's API.
    def reset(self, *, seed=None, options=None):
        """Starts an episode: from the env's task stream (seeded by `seed` when given), or from
        options={"task": [...]} (the C++ reset(task); e.g. the UAV's [x0, y0, psi0, gx, gy])."""
        if HAVE_GYMNASIUM:
            super().reset(seed=seed)
        seed, task = reset_arguments("reset", seed, options)
        if task is not None:
            task = [float(v) for v in np.asarray(task, dtype=np.float64).ravel()]
        return self._core.reset(seed, task), {}

    def step(self, action):
        """(obs, reward, terminated, truncated, info); info holds success (also as
        is_success), collision and distance, and reached_observation where the reward needs it."""
        return self._core.step(action)

    # Tasks, and the ones no controller can fly cleanly.
    def sample_task(self, seed):
        """The first task of the env's task stream seeded by `seed`, as reset(options={"task":
        ...}) takes it (the UAV: [x0, y0, psi0, gx, gy] and, on random maps, the map)."""
        return self._core.sample_task(seed)

    def collision_forced(self, task):
        """Whether every flight of `task` collides (the UAV: no torque sequence avoids the
        obstacles from the start, or no path reaches the goal); None where the env cannot tell.
        Such tasks bound the clean success any controller can reach."""
        task = [float(v) for v in np.asarray(task, dtype=np.float64).ravel()]
        return self._core.collision_forced(task)

    # Controllers that need no learning, as the report flies them beside the policies.
    def reference_controllers(self):
        """{name: what it does} of the env's reference controllers (random first; the UAV on
        random maps adds the map-aware planner and the model-aware searches)."""
        return dict(self._core.reference_controllers())

    def reference_controller(self, name, seed=0):
        """Reference controller `name` as a callable: controller(obs) -> action (agent units),
        for the observations reset() and step() return. It keeps its episode's plan and starts
        a new one where an observation does not follow from the last."""
        return self._core.reference_controller(name, seed)

    def render(self):
        return None

    def close(self):
        pass

    def __repr__(self):
        return f"<{type(self).__name__} {self.name} ({self.env_id})>"


class SacherGoalEnv(SacherEnv):
    """A goal env of sacher's registry: dict observations and Gymnasium-Robotics' goal
    functions, vectorised for relabelling."""

    def __init__(self, name="uav", render_mode=None, **options):
        super().__init__(name, render_mode, **options)
        if not self._goal:
            raise Error(f"{name} env ({self.env_id}) has no goal (goal_dim 0): use SacherEnv "
                        "or sacher.make")

    def compute_reward(self, achieved_goal, desired_goal, info):
        """The reward of reaching `achieved_goal` when the goal is `desired_goal` (any leading
        batch shape; info a dict, or a sequence / array of dicts, one per row)."""
        achieved, desired, lead = self._goal_rows(achieved_goal, desired_goal)
        out = self._core.compute_reward(self._reached(info, len(achieved)), achieved, desired)
        return out.reshape(lead) if lead else out[0]

    def compute_terminated(self, achieved_goal, desired_goal, info):
        achieved, desired, lead = self._goal_rows(achieved_goal, desired_goal)
        out = self._core.compute_terminated(self._reached(info, len(achieved)), achieved, desired)
        return out.reshape(lead) if lead else bool(out[0])

    def compute_truncated(self, achieved_goal, desired_goal, info):
        """Always false: truncation is the time limit, which the goals cannot tell."""
        _, _, lead = self._goal_rows(achieved_goal, desired_goal)
        return np.zeros(lead, dtype=bool) if lead else False

    # Relabelling's inputs as [n, dim] rows.
    def _goal_rows(self, achieved_goal, desired_goal):
        achieved = np.asarray(achieved_goal, dtype=np.float32)
        desired = np.asarray(desired_goal, dtype=np.float32)
        g = self._core.goal_dim
        for what, a in (("achieved_goal", achieved), ("desired_goal", desired)):
            if a.ndim < 1 or a.shape[-1] != g:
                raise ValueError(f"compute_reward: {what} has shape {a.shape}, expected "
                                 f"(..., {g})")
        if achieved.shape != desired.shape:
            raise ValueError(f"compute_reward: achieved_goal {achieved.shape} and desired_goal "
                             f"{desired.shape} differ in shape")
        lead = achieved.shape[:-1]
        return achieved.reshape(-1, g), desired.reshape(-1, g), lead

    def _reached(self, info, rows):
        """The reached observations [rows, obs_dim] from the infos, where the reward reads them."""
        if not self._reads_obs:
            return None
        key = "reached_observation"
        if rows == 0:  # SB3 may relabel no rows at all
            return np.zeros((0, self._core.obs_dim), dtype=np.float32)
        try:
            if isinstance(info, dict):
                reached = np.asarray(info[key], dtype=np.float32)
            else:
                reached = np.stack([np.asarray(i[key], dtype=np.float32)
                                    for i in np.asarray(info, dtype=object).ravel()])
        except (KeyError, TypeError, IndexError):
            raise ValueError(
                f"compute_reward: the {self.name} env's reward reads the reached observation "
                f"beyond the goals (its altitude, eq. 9): pass each step's info, which carries "
                f"it as info['{key}'] (SB3: HerReplayBuffer(copy_info_dict=True)); got a "
                f"{type(info).__name__} without it") from None
        return reached.reshape(rows, self._core.obs_dim)


def make(name="uav", **options):
    """The registry's env `name` with its YAML keys as options, e.g.
    make("uav", goal_radius=0.5) or make("bit_flipping", n_bits=20). An unknown option is an
    error naming the options on offer. A goal env is a SacherGoalEnv, the others SacherEnv."""
    render_mode = options.pop("render_mode", None)
    core = _sacher.Env(name, options)
    cls = SacherGoalEnv if core.goal_dim > 0 else SacherEnv
    env = cls.__new__(cls)
    env._setup(name, core, render_mode)
    return env


def env_names():
    """The names `make` takes, in the registry's order."""
    return list(_sacher.env_names())


def env_options(name):
    """The options (YAML keys) env `name` reads."""
    return list(_sacher.env_keys(name))
