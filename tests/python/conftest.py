"""Shared fixtures: the package under test (PYTHONPATH=<build>/python) and the C++ trace tool."""
import os
import subprocess

import numpy as np
import pytest

import sacher

SOURCE_DIR = os.environ.get("SACHER_SOURCE_DIR",
                            os.path.dirname(os.path.dirname(os.path.dirname(__file__))))

# Every registry env, with options that keep the runs short where the defaults are long; a
# case "env+label" is the env with other options (the UAV's random layouts with walls).
ENVS = {
    "uav": {},
    "uav+random_walls": {"layout": "random", "walls": True},
    "point": {},
    "pendulum": {},
    "mountain_car": {},
    "bit_flipping": {"n_bits": 6},
    "parking": {},
}


def cpp_trace(name, seed, episodes, action_seed, options=None):
    """The C++ env's episodes (sacher_env_trace): a list of episodes, each a list of step
    dicts (step 0 is the reset) with exact float32 values."""
    exe = os.environ.get("SACHER_ENV_TRACE")
    if not exe:
        pytest.skip("SACHER_ENV_TRACE is not set (ctest sets it)")
    args = [exe, env_of(name), str(seed), str(episodes), str(action_seed)]
    args += [f"{k}={v}" for k, v in (options or {}).items()]
    out = subprocess.run(args, capture_output=True, text=True, check=True).stdout
    episodes_out = {}
    for line in out.splitlines()[1:]:
        e, t, kind, *values = line.split(",")
        step = episodes_out.setdefault(int(e), {}).setdefault(int(t), {})
        if kind in ("flags", "relabelled"):
            step[kind] = [float.fromhex(values[0])] + [int(v) for v in values[1:]]
        else:
            step[kind] = np.array([float.fromhex(v) for v in values], dtype=np.float32)
    return [[steps[t] for t in sorted(steps)] for _, steps in sorted(episodes_out.items())]


@pytest.fixture(params=sorted(ENVS))
def env_name(request):
    return request.param


def env_of(case):
    """The registry name of a case of ENVS."""
    return case.split("+")[0]


def make(case, **extra):
    return sacher.make(env_of(case), **{**ENVS[case], **extra})
