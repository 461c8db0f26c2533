# Wei & Ferrari (IEEE TAC 2015), Section V, Fig. 4: n = 9 sensors with
# r = 6 m tracking the Table I target over (0, 50] s. Values the paper does not give are
# chosen here once, on purpose; each carries its reason (see docs/paper-decisions.md).
name: paper_fig4
description: >-
  Section V, Fig. 4: n = 9 omnidirectional sensors, r = 6 m, Table I target model,
  random (uniform) initial conditions.
# Any fixed seed: the paper averages over random initial conditions, so none is canonical.
seed: 1
# The paper says A = [0, Lx] x [0, Ly] without numbers. Sampled Table I tracks have a
# 0.5-99.5 percentile envelope of x 12..570 m, y -130..270 m (y goes below zero), so the
# rectangle holds that envelope with a margin.
region: {x_min: 0, x_max: 600, y_min: -150, y_max: 300}
horizon: {t0: 0, tf: 50}  # (T0, Tf] = (0, 50] s, Section V
# The paper's Euler discretisation leaves K and dt open: dt = 0.1 s gives K = 500 steps, and at
# the 10 m/s top speed a vehicle moves 1 m per step, well under Box2D's 2 m per-step limit.
time_step: 0.1
target:
  initial_position:
    mean: [20, 180]                   # mu = [20 180]^T m
    covariance: [[10, 0], [0, 10]]    # Sigma = diag([10 10]) m^2
  # Table I: m = 5 intervals (t_j, t_{j+1}] of 10 s, uniform heading (rad, counter-clockwise
  # from +x as in eq. 4) and speed (m/s) pdfs.
  intervals:
    - start: 0
      end: 10
      heading: {distribution: uniform, low: -pi/3, high: -pi/6}
      speed: {distribution: uniform, low: 13, high: 16}
    - start: 10
      end: 20
      heading: {distribution: uniform, low: -pi/16, high: pi/16}
      speed: {distribution: uniform, low: 18, high: 22}
    - start: 20
      end: 30
      heading: {distribution: uniform, low: pi/2, high: 2pi/3}
      speed: {distribution: uniform, low: 11, high: 14}
    - start: 30
      end: 40
      heading: {distribution: uniform, low: -pi/2, high: -pi/3}
      speed: {distribution: uniform, low: 21, high: 26}
    - start: 40
      end: 50
      heading: {distribution: uniform, low: -pi/8, high: pi/8}
      speed: {distribution: uniform, low: 10, high: 14}
sensors:
  - count: 9          # n = 9, Fig. 4
    fov_radius: 6     # r_i = 6 m, Fig. 4
    # Not in the paper (point sensors); a small physical body for Box2D's collision handling.
    hull_radius: 0.5
    # s' = A s + B u, |u| <= 1, with A, B not given: A = 0, B = b I (single integrator) fits
    # "s_i in A, u_i in R^2". b = 10 m/s lets a sensor reach the target's lane from anywhere
    # in the region within the horizon (the target itself moves at 10-26 m/s).
    dynamics: {model: single_integrator, max_speed: 10}
    # Section V: results are averaged over initial conditions drawn uniformly in the region.
    initial_positions: uniform
planner:
  # What a command flies when it names no --planner. Grid, one of the paper's baselines
  # [25], plans in milliseconds; `--planner vim` flies the paper's planner.
  name: grid
