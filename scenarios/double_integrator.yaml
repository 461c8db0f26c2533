# Not from the paper: vehicles with inertia (double integrator, s = [x, y, vx, vy]) instead of
# the single integrator used for the paper's figures, on a smaller field with a slower target
# that makes one turn.
name: double_integrator
description: >-
  n = 6 double-integrator vehicles (max_accel 2 m/s^2, damping 0.2 1/s) tracking a target
  that turns left once, on a 300 x 200 m field.
seed: 3
# Holds the mean track (20, 100) -> (110, 100) -> (150, 140) with room for its spread.
region: {x_min: 0, x_max: 300, y_min: 0, y_max: 200}
horizon: {t0: 0, tf: 30}
# K = 600: a different step size from the paper scenarios' 0.1 s, on purpose, so nothing
# silently assumes dt = 0.1. At the 10 m/s terminal speed a vehicle moves 0.5 m per step.
time_step: 0.05
target:
  initial_position:
    mean: [20, 100]
    covariance: [[4, 0], [0, 4]]
  intervals:
    - start: 0
      end: 15
      heading: {distribution: uniform, low: -pi/12, high: pi/12}
      speed: {distribution: uniform, low: 5, high: 7}
    - start: 15
      end: 30
      heading: {distribution: uniform, low: 30deg, high: 60deg}
      speed: {distribution: uniform, low: 3, high: 5}
sensors:
  - count: 6
    fov_radius: 10
    hull_radius: 0.75
    # v' = -damping v + max_accel u: damping bounds the speed at max_accel / damping = 10 m/s,
    # the same top speed as the paper scenarios' single integrator.
    dynamics: {model: double_integrator, max_accel: 2, damping: 0.2}
    initial_positions: uniform
planner:
  name: grid
