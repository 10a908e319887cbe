#!/usr/bin/env python3
"""Checks that the includes inside agents/ and experiments/ run one way: each file belongs to a
layer, and a file may include the headers of its own layer and of the layers below, never of
one above. A file that no layer names is an error too, so a new file is placed on purpose.

    scripts/check_layers.py        (exit 1 with one line per arrow that runs back up)
"""
import os
import re
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))

# Lowest layer first. Names are file stems: x.h and x.cpp sit in the same layer.
LAYERS = {
    "agents/src": [
        # operations: loss operations and kernels on float arrays, torch-free
        ("operations", ["losses", "flat_kernels"]),
        # engine: networks, flat buffers, Adam, stacked MLPs and their GEMMs, the parameter store
        # that owns them, checkpoints of them, the shared network helpers (construction, batch
        # checks, exploration noise, export)
        ("engine", ["networks", "flat_update", "parameter_store", "flat_internal", "checkpoint",
                    "agent_io"]),
        # loss terms: what a critic or actor step adds beside its algorithm's own loss
        ("loss terms", ["loss_terms", "cql_penalty", "action_penalty"]),
        # learners: one update per algorithm family on the engine
        ("learners", ["learner", "sac_update", "deterministic_update"]),
        # shells: the Agent classes that own networks, learner, replay-facing state
        ("shells", ["algorithms", "sac", "deterministic", "shell", "export", "featured_agent"]),
        # registry: configs and the algorithm table
        ("registry", ["agent_config", "registry"]),
    ],
    "experiments": [
        ("basics", ["run_folder", "experiment_config", "slurm", "status", "metrics", "evaluation",
                    "trial_checkpoint"]),
        ("held-out sets", ["heldout"]),
        ("trials and scores", ["trainer", "scores"]),
        ("runs and reports", ["runner", "report", "compare", "figures", "tracking_stage",
                              "slurm_states", "torch_threads"]),
        ("commands", ["policy_commands"]),
    ],
}
INCLUDE = re.compile(r'^#include "(?:sacher/experiments/)?([A-Za-z0-9_]+)\.h"', re.M)


def sources(folder):
    for base, _, files in os.walk(os.path.join(ROOT, folder)):
        for f in sorted(files):
            if f.endswith((".h", ".cpp")):
                yield os.path.join(base, f)


def problems():
    out = []
    for folder, layers in LAYERS.items():
        layer_of = {stem: i for i, (_, stems) in enumerate(layers) for stem in stems}
        for path in sources(folder):
            rel = os.path.relpath(path, ROOT)
            if "/cli/" in rel:  # the command line sits above everything
                continue
            stem = os.path.splitext(os.path.basename(path))[0]
            if stem not in layer_of:
                out.append(f"{rel}: in no layer of scripts/check_layers.py")
                continue
            with open(path) as stream:
                text = stream.read()
            for included in INCLUDE.findall(text):
                if included in layer_of and layer_of[included] > layer_of[stem]:
                    out.append(f"{rel}: includes {included}.h, a layer above "
                               f"({layers[layer_of[stem]][0]} -> {layers[layer_of[included]][0]})")
    return out


if __name__ == "__main__":
    found = problems()
    for line in found:
        print(line)
    print(f"check_layers: {len(found)} arrow(s) running back up" if found
          else "check_layers: every include runs down")
    sys.exit(1 if found else 0)
