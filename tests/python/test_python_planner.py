"""A planner written in Python runs in the C++ world and Monte-Carlo engine, with typed,
validated parameters, and is measured on the same metrics as the shipped planners."""
import numpy as np
import pytest

import trackcover as tc


class GoTo(tc.Planner):
    """Every sensor flies at `speed` (a fraction of full control) towards a fixed point."""

    def __init__(self, x, y, speed):
        super().__init__(x=x, y=y, speed=speed)
        self.goal = np.array([x, y])
        self.speed = speed
        self.setup_calls = 0

    def setup(self, scenario, initial_states):
        self.setup_calls += 1
        assert initial_states.shape[0] == scenario.num_sensors

    def act(self, observation):
        d = self.goal - observation.positions
        norm = np.linalg.norm(d, axis=1, keepdims=True)
        return self.speed * d / np.maximum(norm, 1e-9)


class Stay(tc.Planner):
    def act(self, observation):
        return np.zeros((len(observation.positions), 2))


class Broken(tc.Planner):
    def act(self, observation):
        return np.zeros((3, 3))


@pytest.fixture(autouse=True)
def registered():
    tc.register_planner("goto", GoTo, params=[
        tc.Param("x", "float", 150.0, 0.0, 600.0, (), "goal x, m"),
        tc.Param("y", "float", 100.0, -150.0, 300.0, (), "goal y, m"),
        tc.Param("speed", "float", 1.0, 0.0, 1.0, (), "fraction of full control")])
    tc.register_planner("stay", Stay)
    tc.register_planner("broken", Broken)
    yield
    for name in ("goto", "stay", "broken"):
        tc.unregister_planner(name)


def test_a_python_planner_flies_in_the_world(fig5):
    still = tc.run(fig5, planner="stay", seed=5, targets=1)
    assert np.array_equal(still.trajectories[0], still.trajectories[-1])
    moved = tc.run(fig5, planner="goto", seed=5, targets=1, params={"speed": 0.5})
    start = moved.trajectories[0]
    goal = np.array([150.0, 100.0])
    # Single integrator at 10 m/s top speed: after 1 s at half control every sensor is 5 m
    # closer to the goal (unless it already arrived or touched another).
    d0 = np.linalg.norm(start - goal, axis=1)
    d1 = np.linalg.norm(moved.trajectories[10] - goal, axis=1)
    far = d0 > 10
    assert np.allclose((d0 - d1)[far], 5.0, atol=0.05)


def test_python_planner_parameters_are_validated(fig5):
    with pytest.raises(tc.ScenarioError) as info:
        tc.plan(fig5, planner="goto", params={"speed": 2.0})
    assert info.value.key == "planner.params.speed"
    with pytest.raises(tc.ScenarioError):
        tc.plan(fig5, planner="goto", params={"sped": 0.5})
    with pytest.raises(tc.InputError):
        tc.plan(fig5, planner="broken")
    with pytest.raises(ValueError):
        tc.register_planner("vim", Stay)


def test_a_python_planner_beside_vim_in_montecarlo(fig5):
    r = tc.montecarlo(fig5, ["goto", "vim", "stay"], initial_conditions=2, targets=100, threads=2)
    s = r["summary"]["planners"]
    assert s["vim"]["objective_mean"] > s["goto"]["objective_mean"] > 0.0
    again = tc.montecarlo(fig5, ["goto", "stay"], initial_conditions=2, targets=100, threads=1)
    assert again["curves"]["goto"]["analytic_mean"].tolist() == r["curves"]["goto"][
        "analytic_mean"].tolist()
    names = [p["name"] for p in tc.planners()]
    assert "vim" in names and "goto" in names
