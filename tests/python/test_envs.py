"""The bindings against the C++ envs: same steps bit for bit, Gymnasium's conventions, goal
functions for relabelling, and clear errors for bad input."""
import numpy as np
import pytest

import sacher
from conftest import ENVS, cpp_trace, env_of, make

SEED, ACTION_SEED = 7, 11


def episodes_of(name):
    return 1 if name == "mountain_car" else 3  # MountainCar episodes are 999 steps


def replay(env, episodes):
    """Steps `env` through the C++ episodes' actions; yields (cpp_step, python step tuple)."""
    for e, steps in enumerate(episodes):
        obs, info = env.reset(seed=SEED) if e == 0 else env.reset()
        assert info == {}
        yield steps[0], (obs, None, None, None, None)
        for step in steps[1:]:
            yield step, env.step(step["action"])


def same_obs(env, obs, step):
    """The Python observation equals the C++ one bit for bit (float32)."""
    if env.unwrapped._core.goal_dim == 0:
        assert isinstance(obs, np.ndarray) and obs.dtype == np.float32
        return np.array_equal(obs, step["observation"])
    assert set(obs) == {"observation", "achieved_goal", "desired_goal"}
    return all(obs[k].dtype == np.float32 and np.array_equal(obs[k], step[k]) for k in obs)


def test_python_steps_are_the_cpp_steps(env_name):
    env = make(env_name)
    episodes = cpp_trace(env_name, SEED, episodes_of(env_name), ACTION_SEED, ENVS[env_name])
    steps = 0
    for step, (obs, reward, terminated, truncated, info) in replay(env, episodes):
        assert same_obs(env, obs, step), (env_name, step)
        if reward is None:
            continue
        steps += 1
        cpp_reward, cpp_terminated, cpp_truncated, success, collision = step["flags"]
        assert type(reward) is float and reward == cpp_reward
        assert terminated is bool(cpp_terminated) and truncated is bool(cpp_truncated)
        assert info["success"] is bool(success) and info["is_success"] is bool(success)
        assert info["collision"] is bool(collision)
    assert steps >= sum(len(e) - 1 for e in episodes) > 0


def test_compute_reward_reproduces_every_step_reward(env_name):
    env = make(env_name)
    if env._core.goal_dim == 0:
        # No goal functions at all: SB3 takes any env with compute_reward for a goal env.
        assert type(env) is sacher.SacherEnv and not hasattr(env, "compute_reward")
        with pytest.raises(sacher.Error, match="no goal"):
            sacher.SacherGoalEnv(env_of(env_name))
        return
    assert isinstance(env, sacher.SacherGoalEnv)
    with pytest.raises(sacher.Error, match="has a goal"):
        sacher.SacherEnv(env_of(env_name))
    episodes = cpp_trace(env_name, SEED, episodes_of(env_name), ACTION_SEED, ENVS[env_name])
    achieved, desired, infos, rewards = [], [], [], []
    for step, (obs, reward, terminated, _, info) in replay(env, episodes):
        if reward is None:
            continue
        # The step's own goals give the step's reward and termination, exactly.
        assert env.compute_reward(obs["achieved_goal"], obs["desired_goal"], info) == reward
        assert env.compute_terminated(obs["achieved_goal"], obs["desired_goal"],
                                      info) == terminated
        assert env.compute_truncated(obs["achieved_goal"], obs["desired_goal"], info) is False
        achieved.append(obs["achieved_goal"])
        desired.append(obs["desired_goal"])
        infos.append(info)
        rewards.append(reward)
    # Batched over every step, the infos as SB3 stores them (an object array of dicts).
    batch = env.compute_reward(np.stack(achieved), np.stack(desired),
                               np.array(infos, dtype=object))
    assert batch.dtype == np.float32 and batch.shape == (len(rewards),)
    assert batch.tolist() == rewards


def test_relabelled_rewards_are_the_cpp_goal_functions(env_name):
    env = make(env_name)
    if env._core.goal_dim == 0:
        pytest.skip("no goal to relabel")
    episodes = cpp_trace(env_name, SEED, episodes_of(env_name), ACTION_SEED, ENVS[env_name])
    for e, steps in enumerate(episodes):
        env.reset(seed=SEED) if e == 0 else env.reset()
        achieved, infos = [], []
        for step in steps[1:]:
            obs, _, _, _, info = env.step(step["action"])
            achieved.append(obs["achieved_goal"])
            infos.append(info)
        achieved = np.stack(achieved)
        goal = np.repeat(achieved[-1:], len(achieved), axis=0)  # HER's "final"
        rewards = env.compute_reward(achieved, goal, infos)
        terminated = env.compute_terminated(achieved, goal, infos)
        assert rewards.tolist() == [s["relabelled"][0] for s in steps[1:]]
        assert terminated.tolist() == [bool(s["relabelled"][1]) for s in steps[1:]]
        # Leading batch shapes are kept: [2, n] rows give [2, n] rewards.
        two = env.compute_reward(np.stack([achieved, achieved]), np.stack([goal, goal]),
                                 {"reached_observation": np.stack([
                                     [i.get("reached_observation", np.zeros(1)) for i in infos]] * 2)}
                                 if env._core.reward_reads_observation else {})
        assert two.shape == (2, len(achieved)) and two[1].tolist() == rewards.tolist()
    # No rows at all (SB3 may relabel none).
    g = env._core.goal_dim
    assert env.compute_reward(np.zeros((0, g)), np.zeros((0, g)), []).shape == (0,)


def test_uav_relabelling_needs_the_step_infos():
    env = make("uav")
    obs, _ = env.reset(seed=1)
    obs, _, _, _, info = env.step(np.zeros(1, np.float32))
    assert np.array_equal(info["reached_observation"], obs["observation"])
    for infos in ({}, [{}], None):  # SB3 without copy_info_dict passes empty dicts
        with pytest.raises(ValueError, match="copy_info_dict=True"):
            env.compute_reward(obs["achieved_goal"][None], obs["desired_goal"][None], infos)


def test_reset_with_a_seed_repeats_and_other_seeds_differ(env_name):
    env = make(env_name)
    first, _ = env.reset(seed=3)
    again, _ = env.reset(seed=3)
    other, _ = env.reset(seed=4)
    flat = lambda o: np.concatenate(list(o.values())) if isinstance(o, dict) else o
    assert np.array_equal(flat(first), flat(again))
    assert not np.array_equal(flat(first), flat(other))
    # Two envs with one seed fly the same episode.
    a, b = make(env_name), make(env_name)
    a.reset(seed=5), b.reset(seed=5)
    rng = np.random.default_rng(0)
    for _ in range(20):
        action = rng.uniform(-1, 1, size=a.action_space.shape).astype(np.float32)
        sa, sb = a.step(action), b.step(action)
        assert np.array_equal(flat(sa[0]), flat(sb[0])) and sa[1:4] == sb[1:4]
        if sa[2] or sa[3]:
            break


def test_spaces_contain_every_observation(env_name):
    env = make(env_name)
    env.action_space.seed(0)
    obs, _ = env.reset(seed=2)
    assert env.observation_space.contains(obs)
    for _ in range(300):
        action = env.action_space.sample()
        assert env.action_space.contains(action) and action.dtype == np.float32
        obs, reward, terminated, truncated, _ = env.step(action)
        assert env.observation_space.contains(obs)
        if terminated or truncated:
            obs, _ = env.reset()
            assert env.observation_space.contains(obs)
    assert env.action_space.shape == (env._core.action_dim,)
    assert np.all(env.action_space.low == -1) and np.all(env.action_space.high == 1)


def test_reset_from_a_given_task():
    uav = make("uav")
    obs, _ = uav.reset(options={"task": [3.0, 4.0, 0.5, 17.0, 16.0]})
    assert obs["achieved_goal"].tolist() == [3.0, 4.0]
    assert obs["desired_goal"].tolist() == [17.0, 16.0]
    pendulum = make("pendulum")
    obs, _ = pendulum.reset(options={"task": [0.5, -1.0]})
    assert np.allclose(obs, [np.cos(0.5), np.sin(0.5), -1.0])
    with pytest.raises(sacher.Error, match="task"):
        uav.reset(options={"task": [1.0, 2.0]})


def test_bad_input_raises_errors_that_name_the_problem():
    env = make("uav")
    with pytest.raises(sacher.Error, match="before reset"):
        env.step(np.zeros(1, np.float32))
    env.reset(seed=0)
    with pytest.raises(ValueError, match=r"expected shape \(1,\), got \(2,\)"):
        env.step(np.zeros(2, np.float32))
    with pytest.raises(ValueError, match=r"expected shape \(1,\), got \(1, 1\)"):
        env.step(np.zeros((1, 1), np.float32))
    for bad in (np.array(["a"]), np.array([1j]), np.array([True]), [None]):
        with pytest.raises(TypeError, match="action"):
            env.step(bad)
    for value in (np.nan, np.inf):
        with pytest.raises(ValueError, match="not finite"):
            env.step(np.array([value], np.float32))
    env.step([0.5])  # a list of numbers, a float64 array: taken as float32
    env.step(np.array([0.5]))
    with pytest.raises(ValueError, match="unknown option"):
        env.reset(options={"tsak": [1, 2, 3, 4, 5]})
    with pytest.raises(ValueError, match="seed"):
        env.reset(seed=-1)
    # Options are the env's YAML keys, checked as the experiment files' are.
    with pytest.raises(sacher.Error) as e:
        sacher.make("uav", goal_radiu=0.5)
    assert "goal_radiu: unknown key" in str(e.value) and "goal_radius" in str(e.value)
    with pytest.raises(sacher.Error, match=r"goal_radius: expected .*> 0.*-1"):
        sacher.make("uav", goal_radius=-1)
    with pytest.raises(sacher.Error, match="bit_flipping"):
        sacher.make("bit_fliping")
    assert sacher.make("uav", goal_radius=0.5, max_steps=50).max_steps == 50
    assert "goal_radius: 0.5" in sacher.make("uav", goal_radius=0.5).options


def test_step_after_the_end_of_an_episode_is_refused():
    env = make("bit_flipping", max_steps=3)
    env.reset(seed=0)
    done = False
    while not done:
        _, _, terminated, truncated, _ = env.step(-np.ones(6, np.float32))  # flips nothing
        done = terminated or truncated
    assert truncated
    with pytest.raises(sacher.Error, match="after the episode ended"):
        env.step(-np.ones(6, np.float32))
    env.reset()
    env.step(-np.ones(6, np.float32))  # a reset starts the next episode


def test_every_registry_env_is_offered():
    assert sacher.env_names() == ["uav", "point", "pendulum", "mountain_car", "bit_flipping",
                                  "parking"]
    assert {env_of(case) for case in ENVS} == set(sacher.env_names())
    assert "n_bits" in sacher.env_options("bit_flipping")


def test_stand_in_spaces_without_gymnasium():
    from sacher.spaces import StandInBox, StandInDict

    box = StandInBox(-1.0, 1.0, (3,), seed=0)
    samples = [box.sample() for _ in range(100)]
    assert all(box.contains(s) and s.dtype == np.float32 for s in samples)
    assert not box.contains(np.zeros(3, np.float64))  # float64 does not cast to float32
    assert not box.contains(np.zeros(2, np.float32)) and not box.contains(np.full(3, 2, np.float32))
    free = StandInBox(-np.inf, np.inf, (2,), seed=1)
    assert free.contains(free.sample())
    space = StandInDict({"a": box, "b": free})
    assert space.contains(space.sample()) and not space.contains({"a": box.sample()})


@pytest.mark.skipif(not sacher.HAVE_GYMNASIUM, reason="Gymnasium is not installed")
def test_gymnasium_takes_the_envs_as_they_are(env_name):
    import gymnasium
    from gymnasium.utils.env_checker import check_env

    env = make(env_name)
    assert isinstance(env, gymnasium.Env)
    check_env(env, skip_render_check=True)
    wrapped = gymnasium.make(f"sacher/{env_of(env_name)}", **ENVS[env_name])
    obs, _ = wrapped.reset(seed=0)
    assert wrapped.observation_space.contains(obs)


def clean_arrivals(env, controller, seeds):
    """Episodes (the first task of each seed) that `controller` flies to the goal with no
    collision on any step."""
    clean = 0
    for seed in seeds:
        obs, _ = env.reset(seed=seed)
        collided = False
        while True:
            obs, _, terminated, truncated, info = env.step(controller(obs))
            collided |= info["collision"]
            if terminated or truncated:
                clean += info["success"] and not collided
                break
    return clean


def test_reference_controllers_fly_the_env_from_python():
    # The UAV on random maps with walls offers the report's references; on the first tasks of
    # seeds 0-29 (measured 2026-12-25: pursuit 17, planner 25, search 26, search_sensed 26)
    # the map-aware ones beat the map-blind pursuit and the model-aware search does best.
    env = sacher.make("uav", layout="random", walls=True)
    assert list(env.reference_controllers()) == ["random", "straight", "pursuit", "planner",
                                                 "search", "search_sensed"]
    assert "model-aware" in env.reference_controllers()["search"]
    flown = {name: clean_arrivals(env, env.reference_controller(name), range(30))
             for name in ("pursuit", "planner", "search")}
    assert flown["search"] >= flown["planner"] > flown["pursuit"]
    assert flown["search"] >= 24
    # Bit flipping's oracle flips exactly the differing bits: one step to the goal
    bits = sacher.make("bit_flipping", n_bits=10)
    obs, _ = bits.reset(seed=3)
    _, reward, terminated, _, info = bits.step(bits.reference_controller("oracle")(obs))
    assert reward == 0.0 and terminated and info["success"]
    # An env without a goal takes its flat observation
    pendulum = sacher.make("pendulum")
    obs, _ = pendulum.reset(seed=1)
    action = pendulum.reference_controller("random", seed=2)(obs)
    assert action.shape == (1,) and -1.0 <= action[0] <= 1.0


def test_forced_collisions_bound_what_the_search_flies():
    # The first tasks of seeds 0-29 of random maps with walls: the model-aware search flies
    # exactly the tasks without a forced collision (tests/envs: 183 of 183 on 200 tasks)
    env = sacher.make("uav", layout="random", walls=True)
    search = env.reference_controller("search")
    forced = 0
    for seed in range(30):
        task = env.sample_task(seed)
        obs, _ = env.reset(options={"task": task})
        assert np.array_equal(obs["observation"], env.reset(seed=seed)[0]["observation"])
        forced += env.collision_forced(task)
        assert clean_arrivals(env, search, [seed]) == (0 if env.collision_forced(task) else 1)
    assert 0 < forced < 10
    assert sacher.make("pendulum").collision_forced([0.5, 0.0]) is None


def test_reference_controllers_name_bad_input():
    env = sacher.make("uav", layout="random", walls=True)
    with pytest.raises(ValueError, match="no reference controller 'nope' .*search_sensed"):
        env.reference_controller("nope")
    planner = env.reference_controller("planner")
    obs, _ = env.reset(seed=0)
    with pytest.raises(TypeError, match="observation dict"):
        planner(obs["observation"])
    with pytest.raises(ValueError, match=r"observation: expected shape \(41,\), got \(3,\)"):
        planner({"observation": np.zeros(3), "desired_goal": obs["desired_goal"]})
    with pytest.raises(ValueError, match="no 'desired_goal'"):
        planner({"observation": obs["observation"]})
