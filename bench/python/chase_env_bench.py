#!/usr/bin/env python3
"""Python-side overhead of the standoff package per control step and UAV (issue: <= 50 us).

Each case runs a chase with only the Python-driven team (guidance=[]), so that nothing but the
simulation and the Python side costs time, and subtracts what the chase itself reports it spent
(summary.json's timing_s: traffic, estimation, guidance, recording) from the wall time of the
stepping. What remains is the Python side: building the observations, calling the law or handing
in the actions, checking the commands, plus the loop's own few unaccounted C++ lines (so the
figure is an upper bound). Cases: ChaseEnv.step with fixed actions, and standoff.run with a
Python law, each for 2 and 4 UAVs; the median of --repeat runs.

Usage: PYTHONPATH=build/python python3 bench/python/chase_env_bench.py [--duration S]
       [--repeat K] [--net FILE]
"""
import argparse
import statistics
import time

import standoff

NOMINAL = (40.0, 0.0)


def simulated_s(summary):
    timing = summary["timing_s"]
    return timing["traffic"] + timing["estimation"] + timing["guidance"] + timing["recording"]


def env_case(uavs, duration, net, seed):
    env = standoff.ChaseEnv(net=net, duration=duration, guidance=[], uavs=uavs, seed=seed)
    actions = [NOMINAL] * uavs
    start = time.perf_counter()
    env.reset()  # the chase's start-up (timing_s.startup) is subtracted below
    steps, done = 0, False
    while not done:
        _, done, _ = env.step(actions)
        steps += 1
    summary = env.summary()
    wall = time.perf_counter() - start - summary["timing_s"]["startup"]
    return wall, simulated_s(summary), steps


def law_case(uavs, duration, net, seed):
    calls = [0]

    def law(observation):
        calls[0] += 1
        return NOMINAL

    start = time.perf_counter()
    summary = standoff.run(net=net, duration=duration, guidance=[], laws={"bench": law},
                           uavs=uavs, seed=seed)
    wall = time.perf_counter() - start - summary["timing_s"]["startup"]
    return wall, simulated_s(summary), calls[0] // uavs


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--duration", type=float, default=300)
    parser.add_argument("--repeat", type=int, default=3)
    parser.add_argument("--net")
    args = parser.parse_args()
    print(f"{'case':<18} {'uavs':>4} {'steps':>6} {'wall ms/step':>13} {'sim ms/step':>12} "
          f"{'python us/step/uav':>19}")
    for name, case in (("ChaseEnv.step", env_case), ("run(laws=...)", law_case)):
        for uavs in (2, 4):
            overheads, walls, sims = [], [], []
            for k in range(args.repeat):
                wall, sim, steps = case(uavs, args.duration, args.net, 1 + k)
                walls.append(wall / steps)
                sims.append(sim / steps)
                overheads.append((wall - sim) / steps / uavs)
            print(f"{name:<18} {uavs:>4} {steps:>6} {statistics.median(walls) * 1e3:>13.3f} "
                  f"{statistics.median(sims) * 1e3:>12.3f} "
                  f"{statistics.median(overheads) * 1e6:>19.1f}")


if __name__ == "__main__":
    main()
