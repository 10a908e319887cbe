#!/usr/bin/env python3
"""The Python package's speed: the binding's cost per env step above the C++ step, and
sacher.VectorEnv against a Python loop over single envs (env steps per second from Python).

  PYTHONPATH=build/python python3 bench/bench_python.py [--env uav] [--repeats 7] [--json F]

Every figure is the median over --repeats runs; the processor is named from lscpu. Run it
single-threaded and alone (the machine is noisy)."""
import argparse
import json
import platform
import subprocess
import time

import numpy as np

import sacher
from sacher import _sacher


def processor():
    try:
        out = subprocess.run(["lscpu"], capture_output=True, text=True).stdout
    except OSError:
        return platform.processor()
    fields = dict(line.split(":", 1) for line in out.splitlines() if ":" in line)
    get = lambda k: fields.get(k, "?").strip()
    return f"{get('Model name')} (family {get('CPU family')}, model {get('Model')})"


def median_rate(fn, steps, repeats):
    """Median steps per second of fn() (which takes `steps` steps)."""
    rates = []
    for _ in range(repeats):
        start = time.perf_counter()
        fn()
        rates.append(steps / (time.perf_counter() - start))
    return float(np.median(rates))


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--env", default="uav")
    parser.add_argument("--steps", type=int, default=200_000, help="single-env steps per run")
    parser.add_argument("--num-envs", type=int, default=64)
    parser.add_argument("--vector-steps", type=int, default=5_000, help="VectorEnv calls per run")
    parser.add_argument("--repeats", type=int, default=7)
    parser.add_argument("--json", help="also write the figures here")
    args = parser.parse_args()

    rng = np.random.default_rng(0)
    env = sacher.make(args.env)
    dim = env.action_space.shape[0]
    actions = rng.uniform(-1, 1, size=(1024, dim)).astype(np.float32)

    cpp = median_rate(lambda: _sacher.time_cpp_steps(args.env, {}, args.steps, 0, actions),
                      args.steps, args.repeats)

    def python_single():
        env.reset(seed=0)
        step = env.step
        for t in range(args.steps):
            _, _, terminated, truncated, _ = step(actions[t & 1023])
            if terminated or truncated:
                env.reset()

    single = median_rate(python_single, args.steps, args.repeats)

    n = args.num_envs
    singles = [sacher.make(args.env) for _ in range(n)]
    loop_calls = max(args.vector_steps // 10, 50)

    def python_loop():
        for i, e in enumerate(singles):
            e.reset(seed=i)
        for t in range(loop_calls):
            a = actions[t & 1023]
            for e in singles:
                _, _, terminated, truncated, _ = e.step(a)
                if terminated or truncated:
                    e.reset()

    loop = median_rate(python_loop, loop_calls * n, args.repeats)

    vec = sacher.VectorEnv(args.env, n)
    batch = np.ascontiguousarray(np.resize(actions, (n * 16, dim)).reshape(16, n, dim))

    def vector():
        vec.reset(seed=0)
        for t in range(args.vector_steps):
            vec.step(batch[t & 15])

    vector_rate = median_rate(vector, args.vector_steps * n, args.repeats)

    figures = {
        "env": args.env,
        "processor": processor(),
        "date": time.strftime("%Y-%m-%d"),
        "repeats": args.repeats,
        "cpp_steps_per_s": cpp,
        "python_single_steps_per_s": single,
        "binding_overhead_us_per_step": 1e6 / single - 1e6 / cpp,
        "num_envs": n,
        "python_loop_steps_per_s": loop,
        "vector_env_steps_per_s": vector_rate,
        "vector_over_loop": vector_rate / loop,
    }
    print(f"sacher Python package on {figures['processor']}, {figures['date']}, env {args.env}, "
          f"medians of {args.repeats} runs")
    print(f"  C++ step alone              {cpp / 1e6:8.2f} M steps/s ({1e6 / cpp:.3f} us/step)")
    print(f"  Python, one env             {single / 1e6:8.3f} M steps/s ({1e6 / single:.3f} us/step)")
    print(f"  binding overhead            {figures['binding_overhead_us_per_step']:8.3f} us/step "
          "(target <= 5)")
    print(f"  Python loop over {n} envs   {loop / 1e6:8.3f} M steps/s")
    print(f"  VectorEnv, {n} envs         {vector_rate / 1e6:8.3f} M steps/s (target >= 1 M), "
          f"{figures['vector_over_loop']:.1f}x the loop")
    if args.json:
        with open(args.json, "w") as f:
            json.dump(figures, f, indent=2)
            f.write("\n")


if __name__ == "__main__":
    main()
