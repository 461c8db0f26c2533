# Not from the paper: a second target model on an open, centred field, using the truncated
# normal pdfs common in tracking practice. It exercises what Table I does not: a heading
# support that crosses +-pi, a correlated initial covariance, mixed explicit and uniform
# starts, and angle strings in degrees.
name: open_field_normal
description: >-
  Open field [-200, 200]^2, 4 maneuvering intervals with truncated-normal heading and speed
  pdfs (the first heads west across +-pi), n = 12 sensors in two groups.
seed: 7
# Centred so the westward first leg and the later legs (mean track about (150, 0) -> (70, 0)
# -> (70, 60) -> (20, 110) -> (20, 40)) stay far from the walls.
region: {x_min: -200, x_max: 200, y_min: -200, y_max: 200}
horizon: {t0: 0, tf: 40}
# K = 400; at the 8 m/s top speed a vehicle moves 0.8 m per step, under Box2D's 2 m limit.
time_step: 0.1
target:
  initial_position:
    mean: [150, 0]
    # Correlated on purpose (det = 300 > 0) so the full 2x2 path of the sampler is exercised.
    covariance: [[25, 10], [10, 16]]
  intervals:
    - start: 0
      end: 10
      # West, across +-pi: the support [5pi/6, 7pi/6] is written without wrapping.
      heading: {distribution: truncated_normal, mean: pi, sd: pi/12, low: 5pi/6, high: 7pi/6}
      speed: {distribution: truncated_normal, mean: 8, sd: 1, low: 5, high: 11}
    - start: 10
      end: 20
      heading: {distribution: truncated_normal, mean: pi/2, sd: 0.2, low: pi/3, high: 2pi/3}
      speed: {distribution: truncated_normal, mean: 6, sd: 1.5, low: 2, high: 10}
    - start: 20
      end: 30
      heading: {distribution: truncated_normal, mean: 135deg, sd: 20deg, low: 90deg, high: 180deg}
      # low = 0: a target that may stop.
      speed: {distribution: truncated_normal, mean: 7, sd: 2, low: 0, high: 12}
    - start: 30
      end: 40
      heading: {distribution: truncated_normal, mean: -pi/2, sd: 0.3, low: -2pi/3, high: -pi/3}
      speed: {distribution: uniform, low: 5, high: 9}
sensors:
  # Four pre-placed pickets near the target's mean track, faster, with a larger FoV.
  - count: 4
    fov_radius: 8
    hull_radius: 0.5
    dynamics: {model: single_integrator, max_speed: 8}
    initial_positions: [[100, 0], [60, 40], [30, 100], [20, 60]]
  # The rest start anywhere, as in the paper's random initial conditions.
  - count: 8
    fov_radius: 6
    dynamics: {model: single_integrator, max_speed: 6}
    initial_positions: uniform
planner:
  name: grid
coverage:
  cell_size: 2    # 2 m cells: the 400 m field at 1 m would be 4x the paper's grid size
  margin: 20
