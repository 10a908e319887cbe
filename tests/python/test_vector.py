"""sacher.VectorEnv against n single envs, in both of Gymnasium's autoreset modes."""
import numpy as np
import pytest

import sacher
from conftest import ENVS, env_of, make

N = 5


def flat(obs):
    return np.concatenate([obs[k] for k in sorted(obs)], axis=-1) if isinstance(obs, dict) else obs


@pytest.mark.parametrize("mode", ["same_step", "next_step"])
def test_vector_env_equals_n_single_envs(env_name, mode):
    options = dict(ENVS[env_name])
    if env_name == "mountain_car":
        options["max_steps"] = 60  # episodes end within the test
    vec = sacher.VectorEnv(env_of(env_name), N, autoreset_mode=mode, **options)
    singles = [make(env_name, **options) for _ in range(N)]
    obs, infos = vec.reset(seed=10)
    expected = [s.reset(seed=10 + i)[0] for i, s in enumerate(singles)]
    assert np.array_equal(flat(obs), np.stack([flat(o) for o in expected]))
    assert vec.observation_space.contains(obs)
    rng = np.random.default_rng(3)
    ended = [False] * N
    episodes_ended = 0
    for _ in range(250):
        actions = rng.uniform(-1.2, 1.2, size=(N, vec.single_action_space.shape[0]))
        actions = actions.astype(np.float32)
        obs, rewards, terminated, truncated, infos = vec.step(actions)
        for i, env in enumerate(singles):
            if mode == "next_step" and ended[i]:
                o, _ = env.reset()
                assert rewards[i] == 0 and not terminated[i] and not truncated[i]
                assert np.array_equal(flat(obs)[i], flat(o))
                ended[i] = False
                continue
            o, r, term, trunc, info = env.step(actions[i])
            assert rewards[i] == r and terminated[i] == term and truncated[i] == trunc
            assert infos["success"][i] == info["success"]
            assert infos["collision"][i] == info["collision"]
            if term or trunc:
                episodes_ended += 1
                if mode == "same_step":
                    assert infos["_final_observation"][i]
                    assert np.array_equal(flat(infos["final_observation"])[i], flat(o))
                    o, _ = env.reset()
                else:
                    ended[i] = True
            elif mode == "same_step":
                assert not infos["_final_observation"][i]
            assert np.array_equal(flat(obs)[i], flat(o)), (i, env_name)
    assert episodes_ended > 0


def test_vector_env_arrays_are_its_own_buffers():
    vec = sacher.VectorEnv("uav", 3)
    obs, _ = vec.reset(seed=0)
    first = obs["observation"]
    kept = first.copy()
    obs2, rewards, *_ = vec.step(np.zeros((3, 1), np.float32))
    assert obs2["observation"] is first  # the same array, written in place
    assert not np.array_equal(first, kept)
    obs3, rewards3, *_ = vec.step(np.zeros((3, 1), np.float32))
    assert rewards3 is rewards


def test_vector_env_bad_input():
    vec = sacher.VectorEnv("uav", 3)
    with pytest.raises(sacher.Error, match="before reset"):
        vec.step(np.zeros((3, 1), np.float32))
    vec.reset(seed=0)
    with pytest.raises(ValueError, match=r"expected shape \(3, 1\), got \(3,\)"):
        vec.step(np.zeros(3, np.float32))
    with pytest.raises(ValueError, match="not finite"):
        vec.step(np.full((3, 1), np.nan, np.float32))
    with pytest.raises(TypeError, match="dtype"):
        vec.step(np.zeros((3, 1), np.complex64))
    with pytest.raises(ValueError, match="autoreset_mode"):
        sacher.VectorEnv("uav", 2, autoreset_mode="never")
    with pytest.raises(ValueError, match="n must be >= 1"):
        sacher.VectorEnv("uav", 0)
    with pytest.raises(sacher.Error, match="unknown key"):
        sacher.VectorEnv("uav", 2, goal_radiu=1)
    tasks = [[3.0, 4.0, 0.5, 17.0, 16.0]] * 3
    obs, _ = vec.reset(options={"task": tasks})
    assert obs["desired_goal"].tolist() == [[17.0, 16.0]] * 3
    with pytest.raises(ValueError, match="3 envs"):
        vec.reset(options={"task": tasks[:2]})
