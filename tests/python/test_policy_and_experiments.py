"""sacher.load_policy, sacher.eval, sacher.run and sacher.report: the command line's code,
with its tables as Python objects."""
import os
from pathlib import Path

import numpy as np
import pytest

import sacher
from conftest import SOURCE_DIR

POLICY = os.path.join(SOURCE_DIR, "docs", "policies", "sacher_tuned.pt")


def test_a_policy_in_python_flies_sacher_evals_episodes():
    """Each episode of `sacher eval`, flown again from Python with load_policy on sacher.make:
    the same lengths, outcomes and returns."""
    policy = sacher.load_policy(POLICY)
    assert policy.env_id == "uav-landing-v0" and policy.action_dim == 1
    result = sacher.eval(POLICY, episodes=6, seed=3)
    assert result["episodes"] == 6 and result["env_id"] == "uav-landing-v0"
    env = sacher.make("uav")
    returns = []
    for row in result["episodes_table"]:
        task = [row[f"task_{i}"] for i in range(5)]
        obs, _ = env.reset(options={"task": task})
        total, length, collided = 0.0, 0, False
        while True:
            action = policy(obs)
            assert action.dtype == np.float32 and action.shape == (1,)
            obs, reward, terminated, truncated, info = env.step(action)
            total += reward
            length += 1
            collided = collided or info["collision"]
            if terminated or truncated:
                break
        # The tasks come back printed to 10 digits, so the paths agree closely, not bit for bit.
        assert length == row["length"] and info["success"] == bool(row["success"])
        assert collided == bool(row["collision"])
        assert total == pytest.approx(row["return"], rel=1e-4, abs=1e-4)
        returns.append(total)
    assert np.mean(returns) == pytest.approx(result["mean_return"], rel=1e-4, abs=1e-4)
    assert result["success"] == np.mean([r["success"] for r in result["episodes_table"]])


def test_eval_flies_the_test_split_of_the_config():
    result = sacher.eval(POLICY, test_split=True, set=["evaluation.test_split_episodes=7"])
    assert result["episodes"] == 7 and result["seed"] == 20261224
    assert len(result["episodes_table"]) == 7
    with pytest.raises(ValueError, match="not both"):
        sacher.eval(POLICY, test_set=True, test_split=True)


def test_policy_batches_equal_rows():
    policy = sacher.load_policy(POLICY)
    env = sacher.make("uav")
    rows = []
    for seed in range(8):
        obs, _ = env.reset(seed=seed)
        rows.append(policy.inputs(obs))
    batch = np.stack(rows)
    assert np.allclose(policy(batch), np.stack([policy(r) for r in rows]), atol=1e-6)
    assert np.all(np.abs(policy(batch)) <= 1)
    assert np.allclose(policy.env_actions(batch), policy(batch) * policy.action_scale)
    with pytest.raises(ValueError, match="width 7"):
        policy(np.zeros((2, 3), np.float32))


def test_bad_policy_files_are_named(tmp_path):
    bad = tmp_path / "bad.pt"
    bad.write_text("not a policy")
    with pytest.raises(ValueError, match="bad.pt: not a TorchScript policy file"):
        sacher.load_policy(bad)
    with pytest.raises(sacher.experiments.Error, match="no such file|ExistingFile|does not exist"):
        sacher.eval(tmp_path / "missing.pt", episodes=2)


def test_run_and_report_return_the_summary_tables(tmp_path):
    out = tmp_path / "run"
    report = sacher.run(os.path.join(SOURCE_DIR, "experiments", "smoke.yaml"), out=out,
                        set=["train.epochs=1", "train.episodes_per_epoch=2",
                             "evaluation.episodes=5", "evaluation.validation_episodes=10",
                             "report.plots=false", "tracking.enabled=false"])
    algorithms = [row["algorithm"] for row in report.summary]
    assert algorithms and all(row["trials"] >= 1 and row["failed"] == 0 for row in report.summary)
    assert (out / "summary.csv").exists() and "Headline" in report.markdown
    row = report.row(algorithms[0])
    assert 0.0 <= row["test_clean_success_iqm"] <= 1.0
    again = sacher.report(out, plots=False, tracking=False)
    assert again.summary == report.summary
    with pytest.raises(KeyError, match="no algorithm"):
        report.row("nope")
    with pytest.raises(sacher.experiments.Error, match="train.epochz"):
        sacher.run(os.path.join(SOURCE_DIR, "experiments", "smoke.yaml"), out=tmp_path / "bad",
                   set=["train.epochz=1"])
