"""tc.coverage against the CLI's `trackcover coverage` (an independent path to the same model)
and its gradient against finite differences of its own value."""
import json
import subprocess

import numpy as np
import pytest

import trackcover as tc


def cli_coverage(cli, source, t, x, y, r, exact):
    out = subprocess.run(
        [cli, "coverage", str(source / "scenarios" / "paper_fig5.yaml"), "--time", repr(t),
         "--at", "%r,%r" % (x, y), "--radius", repr(r), "--exact" if exact else "--fast"],
        check=True, capture_output=True, text=True).stdout
    return json.loads(out)


@pytest.mark.parametrize("exact", [True, False])
def test_coverage_equals_the_cli(fig5, cli, source, exact):
    points = np.array([[150.0, 100.0], [160.0, 95.0], [500.0, 0.0]])
    p, grad = tc.coverage(fig5, 10.0, points, 5.0, exact=exact)
    assert p.shape == (3,) and grad.shape == (3, 2)
    for j, (x, y) in enumerate(points):
        ref = cli_coverage(cli, source, 10.0, x, y, 5.0, exact)
        assert p[j] == ref["p"]
        assert grad[j].tolist() == ref["grad"]


def test_exact_gradient_matches_finite_differences(fig5):
    model = tc.CoverageModel(fig5)
    s = np.array([[155.0, 98.0]])
    h = 1e-3
    p, grad = model.pd(10.0, s, 5.0, exact=True)
    assert p[0] > 1e-3
    for axis in range(2):
        e = np.zeros((1, 2))
        e[0, axis] = h
        up, _ = model.pd(10.0, s + e, 5.0, exact=True)
        down, _ = model.pd(10.0, s - e, 5.0, exact=True)
        assert grad[0, axis] == pytest.approx((up[0] - down[0]) / (2 * h), rel=1e-4, abs=1e-9)


def test_bad_queries_are_refused(fig5):
    with pytest.raises(tc.InputError):
        tc.coverage(fig5, 99.0, np.zeros((1, 2)), 5.0)
    with pytest.raises(tc.InputError):
        tc.coverage(fig5, 10.0, np.zeros((4, 3)), 5.0)
    with pytest.raises(tc.InputError):
        tc.coverage(fig5, 10.0, np.zeros((1, 2)), -1.0)
    with pytest.raises(tc.InputError):
        tc.coverage(fig5, 10.0, np.array([[np.nan, 0.0]]), 5.0)
