"""trackcover: plan the motion of mobile sensor networks that must detect a maneuvering target.

The C++ simulator behind `trackcover` (Wei & Ferrari, IEEE TAC 2015), from Python: strict
scenario loading, the analytic detection probability and its gradient, the shipped planners
(vim, direct, potential, greedy, grid, random), closed-loop missions, Monte-Carlo evaluation
and off-screen frames, all with numpy arrays in and out. Planners written in Python (subclasses
of `Planner`) run inside the same C++ world and Monte-Carlo engine as the shipped ones.

    import trackcover as tc
    s = tc.load_scenario("scenarios/paper_fig5.yaml")
    r = tc.plan(s, planner="vim", seed=1)
    print(r.objective, r.states.shape)

C++ work releases the GIL; a Python planner takes it back for its own calls.
"""

import json as _json

from ._trackcover import (  # noqa: F401  (re-exported)
    CoverageModel,
    Detection,
    InputError,
    Mission,
    Observation,
    OutputError,
    PlanResult,
    Scenario,
    ScenarioError,
    load_scenario,
    render_frame,
)
from . import _trackcover
from .planner import Param, Planner, registered_planners, register_planner, unregister_planner
from .planner import _registered_entries

__all__ = [
    "CoverageModel", "Detection", "InputError", "Mission", "Observation", "OutputError",
    "Param", "PlanResult", "Planner", "Scenario", "ScenarioError", "coverage",
    "load_scenario", "montecarlo", "plan", "planners", "register_planner",
    "registered_planners", "render_frame", "run", "scenario_from_dict", "unregister_planner",
]


def scenario_from_dict(d, name="<dict>"):
    """A scenario from a dict shaped like the YAML file, with the same strict checks.

    The dict is written as JSON (which the YAML loader reads), one key per line, so a refusal's
    ScenarioError carries the line in that text and, above all, the key path (e.g.
    ``target.intervals[1].start``) of the value to change.
    """
    if not isinstance(d, dict):
        raise TypeError("scenario_from_dict expects a dict, got %s" % type(d).__name__)
    return _trackcover._scenario_from_text(_json.dumps(d, indent=1), name)


def coverage(scenario, t, points, radius, exact=False):
    """(p, grad): P_d of a disk of `radius` at each of the (N, 2) `points` at time `t`.

    Shapes (N,) and (N, 2). Builds the scenario's coverage model on each call; for many
    queries build ``CoverageModel(scenario)`` once and call its ``pd``.
    """
    return CoverageModel(scenario).pd(t, points, radius, exact)


def plan(scenario, planner="vim", seed=None, params=None, threads=1):
    """Plans with `planner`, flies the plan from the initial positions (no target).

    Returns a PlanResult: ``objective`` (J of the flown trajectories), ``states`` (K+1, n, 2),
    ``controls`` (K, n, 2), ``pd`` (K,) and ``report`` (plan.json as a dict). `params` are the
    planner's parameters by name (values as in a scenario file); `seed` overrides the
    scenario's; `threads` is for the belief precomputation (0: all cores).
    """
    return _trackcover._plan(scenario, planner, seed, dict(params or {}), threads,
                             _registered_entries())


def run(scenario, planner=None, seed=None, targets=None, params=None):
    """One closed-loop mission against `targets` sampled tracks: a Mission with arrays.

    ``trajectories`` (K+1, n, 2), ``controls`` (K, n, 2), ``targets`` (K+1, M, 2),
    ``detections`` and ``contacts`` (dicts of equal-length arrays), ``summary`` (summary.json).
    `planner` defaults to the scenario's, `targets` to the scenario's targets (track m follows
    target m mod their number).
    """
    return _trackcover._run(scenario, planner, seed, targets, dict(params or {}),
                            _registered_entries())


def montecarlo(scenario, planners, initial_conditions=100, targets=1000, threads=0, seed=None):
    """Section V's evaluation: `initial_conditions` random starts x `planners` x `targets` tracks.

    Returns a dict: ``summary`` (summary.json as a dict), ``times`` (K,), ``curves`` (per
    planner: ``analytic_mean``/``_sd`` of sum_i P_d, ``inside_mean``/``_sd``,
    ``detected_mean``/``_sd``, ``overcount_mean``, each (K,)) and ``per_condition`` (per planner:
    ``objective`` and ``max_separation_violation``, each (N,)). The numbers equal
    ``trackcover montecarlo``'s for the same arguments, for any thread count.
    """
    if isinstance(planners, str):
        planners = [planners]
    return _trackcover._montecarlo(scenario, list(planners), initial_conditions, targets,
                                   threads, seed, _registered_entries())


def planners():
    """Every planner available now: the shipped ones and those registered from Python.

    A list of dicts with ``name``, ``summary`` and ``params`` (each with name, type, default,
    min, max, choices, doc).
    """
    out = [{"name": n, "summary": s, "params": p} for n, s, p in _trackcover._builtin_planners()]
    out += registered_planners()
    return out
