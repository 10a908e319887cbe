"""sacher from Python: its goal environments with Gymnasium's API (one, or many stepped in C++
at once), its exported policies, and its experiments.

    import sacher
    env = sacher.make("uav")                   # any name of sacher.env_names(), options = YAML keys
    obs, info = env.reset(seed=0)
    obs, reward, terminated, truncated, info = env.step(env.action_space.sample())
    envs = sacher.VectorEnv("uav", 64)          # 64 envs per call, GIL released
    policy = sacher.load_policy("runs/reduced/best_policy.pt")
    report = sacher.run("experiments/smoke.yaml", set=["train.epochs=2"], out="runs/py")

With Gymnasium importable, the envs are gymnasium.Env subclasses registered as
"sacher/<name>" (gymnasium.make("sacher/uav")); without it they stand alone with small space
stand-ins."""
from ._sacher import Error
from .envs import SacherEnv, SacherGoalEnv, env_names, env_options, make
from .experiments import Report, evaluate, read_table, report, run
from .policy import Policy, load_policy
from .spaces import HAVE_GYMNASIUM
from .vector import VectorEnv

eval = evaluate  # sacher.eval(...), as the command is named (shadows the builtin only here)

__version__ = "0.1.0"

__all__ = ["Error", "HAVE_GYMNASIUM", "Policy", "Report", "SacherEnv", "SacherGoalEnv", "VectorEnv", "env_names",
           "env_options", "eval", "evaluate", "load_policy", "make", "read_table", "report",
           "run"]


def _register_with_gymnasium():
    """Registers every env as "sacher/<name>" (gymnasium.make passes options as kwargs)."""
    if not HAVE_GYMNASIUM:
        return
    import functools

    import gymnasium

    for name in env_names():
        env_id = f"sacher/{name}"
        if env_id not in gymnasium.registry:
            gymnasium.register(id=env_id, entry_point=functools.partial(make, name))


_register_with_gymnasium()
