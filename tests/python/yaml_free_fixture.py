"""A small scenario as a dict (three sensors, 10 s), for tests that build scenarios in Python."""


def small_scenario():
    return {
        "name": "small",
        "seed": 3,
        "region": {"x_min": 0, "x_max": 200, "y_min": 0, "y_max": 200},
        "horizon": {"t0": 0, "tf": 10},
        "time_step": 0.1,
        "target": {
            "initial_position": {"mean": [60, 100], "covariance": [[10, 0], [0, 10]]},
            "intervals": [
                {"start": 0, "end": 5,
                 "heading": {"distribution": "uniform", "low": -0.3, "high": 0.3},
                 "speed": {"distribution": "uniform", "low": 4, "high": 6}},
                {"start": 5, "end": 10,
                 "heading": {"distribution": "uniform", "low": 0.2, "high": 0.6},
                 "speed": {"distribution": "uniform", "low": 4, "high": 6}},
            ],
        },
        "sensors": [
            {"count": 3, "fov_radius": 5,
             "dynamics": {"model": "single_integrator", "max_speed": 10},
             "initial_positions": "uniform"},
        ],
        "planner": {"name": "grid"},
    }
