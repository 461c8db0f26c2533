"""tc.plan and tc.run give the CLI's numbers bit for bit, with the documented array shapes."""
import csv
import json
import subprocess

import numpy as np
import pytest

import trackcover as tc


def test_plan_equals_the_cli(fig5, cli, source, tmp_path):
    r = tc.plan(fig5, planner="greedy", seed=4)
    n, K = fig5.num_sensors, fig5.num_steps
    assert r.states.shape == (K + 1, n, 2)
    assert r.controls.shape == (K, n, 2)
    assert r.pd.shape == (K,)
    assert r.objective == pytest.approx(r.pd.mean(), rel=1e-12)
    subprocess.run([cli, "plan", str(source / "scenarios" / "paper_fig5.yaml"), "--planner",
                    "greedy", "--seed", "4", "--out", str(tmp_path / "p")], check=True,
                   capture_output=True)
    ref = json.loads((tmp_path / "p" / "plan.json").read_text())
    for key in ("objective", "iterations", "converged", "fallback",
                "imposed_separation_violation_m2", "flown_separation_violation_m2",
                "flown_separation_violation_once_apart_m2", "flown_pairs_never_apart",
                "contact_events", "objective_history"):
        assert r.report[key] == ref[key], key
    assert ref["converged"] is None  # greedy has no optimality test to pass
    with open(tmp_path / "p" / "trajectories.csv") as f:
        rows = list(csv.DictReader(f))
    last = [row for row in rows if int(row["step"]) == K]
    assert [[float(row["x"]), float(row["y"])] for row in last] == r.states[K].tolist()


def test_plan_params_are_typed_and_checked(fig5):
    r = tc.plan(fig5, planner="grid", seed=1, params={"control_weight": 0.01})
    assert r.report["planner"] == "grid"
    with pytest.raises(tc.ScenarioError) as info:
        tc.plan(fig5, planner="grid", params={"control_weight": "lots"})
    assert info.value.key == "planner.params.control_weight"
    with pytest.raises(tc.ScenarioError):
        tc.plan(fig5, planner="no_such_planner")


def test_run_equals_the_cli(fig5, cli, source, tmp_path):
    m = tc.run(fig5, planner="potential", seed=2, targets=3)
    n, K = fig5.num_sensors, fig5.num_steps
    assert m.trajectories.shape == (K + 1, n, 2)
    assert m.controls.shape == (K, n, 2)
    assert m.targets.shape == (K + 1, 3, 2)
    subprocess.run([cli, "run", str(source / "scenarios" / "paper_fig5.yaml"), "--planner",
                    "potential", "--seed", "2", "--targets", "3", "--out", str(tmp_path / "r")],
                   check=True, capture_output=True)
    summary = json.loads((tmp_path / "r" / "summary.json").read_text())
    assert m.summary["detection_events"] == summary["detection_events"] == len(m.detections["step"])
    assert m.summary["first_detection_time"] == summary["first_detection_time"]
    with open(tmp_path / "r" / "detections.csv") as f:
        rows = list(csv.DictReader(f))
    assert [int(row["sensor"]) for row in rows] == m.detections["sensor"].tolist()
    with open(tmp_path / "r" / "target.csv") as f:
        rows = [row for row in csv.DictReader(f) if int(row["step"]) == K]
    assert [[float(row["x"]), float(row["y"])] for row in rows] == m.targets[K].tolist()


def test_render_frame_is_an_rgb_image(fig5):
    m = tc.run(fig5, planner="grid", seed=1, targets=1)
    frame = tc.render_frame(m, 250, width=320, height=180)
    assert frame.shape == (180, 320, 3) and frame.dtype == np.uint8
    colours = np.unique(frame.reshape(-1, 3), axis=0)
    assert len(colours) > 20  # the map, its heat map, vehicles and text, not a blank buffer
    with pytest.raises(tc.InputError):
        tc.render_frame(m, 10_000)
