"""tc.montecarlo gives `trackcover montecarlo`'s summary (timings apart), for any thread count."""
import json
import subprocess

import numpy as np

import trackcover as tc


def without_timing(summary):
    summary = dict(summary)
    summary.pop("timing", None)
    for p in summary["planners"].values():
        for key in [k for k in p if "seconds" in k]:
            p.pop(key)
    return summary


def test_montecarlo_equals_the_cli(fig5, cli, source, tmp_path):
    r = tc.montecarlo(fig5, ["grid", "random"], initial_conditions=3, targets=50, threads=2)
    subprocess.run([cli, "montecarlo", str(source / "scenarios" / "paper_fig5.yaml"),
                    "--planners", "grid,random", "--initial-conditions", "3", "--targets", "50",
                    "--no-plots", "--out", str(tmp_path / "mc")], check=True, capture_output=True)
    ref = json.loads((tmp_path / "mc" / "summary.json").read_text())
    ours = without_timing(r["summary"])
    theirs = without_timing(ref)
    for key in ("conditions_evaluated",):
        ours.pop(key, None)
        theirs.pop(key, None)
    assert ours == theirs
    K = fig5.num_steps
    assert r["times"].shape == (K,)
    assert r["curves"]["grid"]["detected_mean"].shape == (K,)
    assert np.all(np.diff(r["curves"]["grid"]["detected_mean"]) >= 0)  # detected once stays so
    assert r["per_condition"]["random"]["objective"].shape == (3,)
    assert np.mean(r["per_condition"]["grid"]["objective"]) == r["summary"]["planners"]["grid"][
        "objective_mean"]


def test_montecarlo_does_not_depend_on_threads(fig5):
    one = tc.montecarlo(fig5, "greedy", initial_conditions=3, targets=40, threads=1)
    two = tc.montecarlo(fig5, "greedy", initial_conditions=3, targets=40, threads=2)
    assert without_timing(one["summary"]) == without_timing(two["summary"])
    assert one["curves"]["greedy"]["analytic_mean"].tolist() == two["curves"]["greedy"][
        "analytic_mean"].tolist()
