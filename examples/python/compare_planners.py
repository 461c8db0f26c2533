#!/usr/bin/env python3
"""Compare a planner written in Python against trackcover's shipped planners.

Run after the set-up (`bash tools/setup.sh`), from any folder:

    python3 examples/python/compare_planners.py [--conditions 10] [--targets 200] [--out DIR]

It registers `gradient`, a Python planner that steers every sensor up the gradient of its own
detection probability P_d a second ahead (read from tc.CoverageModel, re-aimed every second),
evaluates it beside vim, potential, greedy, grid and random on the paper's Fig. 5 scenario
with the Monte-Carlo engine, prints a table, and writes DIR/compare_planners.png: the fraction
of tracks detected at least once by t, mean over the initial conditions.
"""
import argparse
import os
import pathlib
import sys

import numpy as np

import trackcover as tc

HERE = pathlib.Path(__file__).resolve().parent
SCENARIO = HERE.parent.parent / "scenarios" / "paper_fig5.yaml"


class Gradient(tc.Planner):
    """Every sensor climbs its own P_d gradient `lookahead` seconds ahead, re-aimed every
    `period` seconds (full speed along the gradient in between)."""

    def __init__(self, lookahead, period):
        super().__init__(lookahead=lookahead, period=period)
        self.lookahead = lookahead
        self.period = period

    def setup(self, scenario, initial_states):
        self.model = tc.CoverageModel(scenario)
        self.radius = float(scenario.fov_radii[0])
        self.tf = scenario.tf
        self.every = max(1, round(self.period / scenario.time_step))
        self.u = np.zeros((scenario.num_sensors, 2))

    def act(self, observation):
        if observation.step % self.every == 0:
            t = min(observation.time + self.lookahead, self.tf)
            _, grad = self.model.pd(t, observation.positions, self.radius)
            norm = np.linalg.norm(grad, axis=1, keepdims=True)
            self.u = np.where(norm > 0, grad / np.maximum(norm, 1e-300), 0.0)
        return self.u


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--conditions", type=int, default=10)
    parser.add_argument("--targets", type=int, default=200)
    parser.add_argument("--threads", type=int, default=0)
    parser.add_argument("--out", default="out/compare_planners")
    args = parser.parse_args()

    tc.register_planner("gradient", Gradient, params=[
        tc.Param("lookahead", "float", 1.0, 0.0, 50.0, (), "seconds ahead, s"),
        tc.Param("period", "float", 1.0, 0.1, 50.0, (), "re-aim every this many seconds, s")])
    scenario = tc.load_scenario(str(SCENARIO))
    names = ["vim", "potential", "greedy", "gradient", "grid", "random"]
    print("Monte-Carlo on %s: %d initial conditions x %d tracks, planners %s"
          % (scenario.name, args.conditions, args.targets, ", ".join(names)), file=sys.stderr)
    result = tc.montecarlo(scenario, names, initial_conditions=args.conditions,
                           targets=args.targets, threads=args.threads)

    summary = result["summary"]["planners"]
    print("%-10s %18s %22s %12s" % ("planner", "J (mean +- SD)", "detected by Tf", "plan s"))
    for name in names:
        s = summary[name]
        print("%-10s %9.4f +- %.4f %12.3f +- %.3f %12.3f" % (
            name, s["objective_mean"], s["objective_sd"], s["track_detection_mean"],
            s["track_detection_sd"], s["plan_seconds_mean"]))

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(8, 4.5), dpi=120)
    for name in names:
        curve = result["curves"][name]["detected_mean"]
        ax.plot(result["times"], curve, label=name, lw=2 if name in ("vim", "gradient") else 1)
    ax.set_xlabel("t (s)")
    ax.set_ylabel("tracks detected at least once by t")
    ax.set_title("%s: %d conditions x %d tracks" % (scenario.name, args.conditions,
                                                     args.targets))
    ax.grid(alpha=0.3)
    ax.legend(loc="lower right")
    os.makedirs(args.out, exist_ok=True)
    path = os.path.join(args.out, "compare_planners.png")
    fig.tight_layout()
    fig.savefig(path)
    print("figure -> %s" % path)


if __name__ == "__main__":
    main()
