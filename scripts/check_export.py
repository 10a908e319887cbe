#!/usr/bin/env python3
"""Checks a sacher TorchScript policy file against expected environment actions.

Usage: python3 scripts/check_export.py <policy.pt> <inputs.csv> <expected.csv> [--tol 1e-6]

inputs.csv holds a header line, then one row of obs_dim + goal_dim raw network inputs
([observation, desired_goal], as the environment gives them) per line; expected.csv holds a
header line, then one row of action_dim environment actions per line. The policy is loaded with
torch.jit.load, forward runs on all inputs at once, and every |action - expected| must be
<= tol. Prints the maximum difference; exit status 0 on success, 1 on a mismatch, 2 on bad
input.
"""
import argparse
import csv
import sys

import torch


def read_rows(path):
    """Numeric rows of a CSV file with one header line."""
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    if not rows:
        raise ValueError(f"{path}: empty file (expected a header line and rows)")
    data = []
    for line, row in enumerate(rows[1:], start=2):
        try:
            data.append([float(v) for v in row])
        except ValueError:
            raise ValueError(f"{path}:{line}: not a row of numbers: {row}")
    if not data:
        raise ValueError(f"{path}: no rows after the header")
    width = len(data[0])
    for line, row in enumerate(data, start=2):
        if len(row) != width:
            raise ValueError(f"{path}:{line}: {len(row)} values, expected {width}")
    return data


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("policy")
    parser.add_argument("inputs")
    parser.add_argument("expected")
    parser.add_argument("--tol", type=float, default=1e-6, help="largest allowed difference")
    args = parser.parse_args()

    try:
        policy = torch.jit.load(args.policy, map_location="cpu")
        inputs = read_rows(args.inputs)
        expected = read_rows(args.expected)
    except (OSError, ValueError, RuntimeError) as e:
        print(f"check_export: {e}", file=sys.stderr)
        return 2
    policy.eval()
    in_dim = int(policy.obs_dim) + int(policy.goal_dim)
    action_dim = int(policy.action_dim)
    problems = []
    if len(inputs[0]) != in_dim:
        problems.append(f"{args.inputs}: {len(inputs[0])} columns, the policy takes {in_dim}")
    if len(expected[0]) != action_dim:
        problems.append(f"{args.expected}: {len(expected[0])} columns, the policy gives {action_dim}")
    if len(inputs) != len(expected):
        problems.append(f"{len(inputs)} input rows but {len(expected)} expected rows")
    if problems:
        for p in problems:
            print(f"check_export: {p}", file=sys.stderr)
        return 2

    with torch.no_grad():
        actions = policy(torch.tensor(inputs, dtype=torch.float32))
    if tuple(actions.shape) != (len(inputs), action_dim) or actions.dtype != torch.float32:
        print(f"check_export: forward returned {tuple(actions.shape)} {actions.dtype}, expected "
              f"({len(inputs)}, {action_dim}) float32", file=sys.stderr)
        return 1
    diff = (actions.double() - torch.tensor(expected, dtype=torch.float64)).abs()
    max_diff = float(diff.max())
    print(f"check_export: {args.policy} ({policy.algorithm}, {policy.env_id}): {len(inputs)} rows, "
          f"max |difference| = {max_diff:.3g} (tolerance {args.tol:g})")
    if not max_diff <= args.tol:
        row = int(diff.max(dim=1).values.argmax())
        print(f"check_export: mismatch, worst row {row + 2} of {args.expected}", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
