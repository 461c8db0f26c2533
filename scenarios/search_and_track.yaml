# Search and track (issue 20): paper_fig5's region, horizon and sensors with an imperfect
# sensor model and two targets of different Markov models. Each value carries its reason;
# docs/belief.md describes the sensor model and the belief the world keeps of each target.
name: search_and_track
description: >-
  Two targets (Table I's and a slow one from the south), n = 20 sensors with r = 5 m,
  detection probability 0.9 and rare false alarms.
seed: 1  # any fixed seed: results are averaged over seeds, none is canonical
# paper_fig5's region: it holds Table I's 0.5-99.5 percentile envelope, and the second
# target's reach (below) with room to spare.
region: {x_min: 0, x_max: 600, y_min: -150, y_max: 300}
horizon: {t0: 0, tf: 50}  # paper_fig5's (0, 50] s
time_step: 0.1            # paper_fig5's: 1 m per step at the sensors' top speed
targets:
  # Table I's target (paper_fig5), so this scenario extends the paper's case.
  - initial_position:
      mean: [20, 180]
      covariance: [[10, 0], [0, 10]]
    intervals:
      - {start: 0, end: 10, heading: {distribution: uniform, low: -pi/3, high: -pi/6},
         speed: {distribution: uniform, low: 13, high: 16}}
      - {start: 10, end: 20, heading: {distribution: uniform, low: -pi/16, high: pi/16},
         speed: {distribution: uniform, low: 18, high: 22}}
      - {start: 20, end: 30, heading: {distribution: uniform, low: pi/2, high: 2pi/3},
         speed: {distribution: uniform, low: 11, high: 14}}
      - {start: 30, end: 40, heading: {distribution: uniform, low: -pi/2, high: -pi/3},
         speed: {distribution: uniform, low: 21, high: 26}}
      - {start: 40, end: 50, heading: {distribution: uniform, low: -pi/8, high: pi/8},
         speed: {distribution: uniform, low: 10, high: 14}}
  # A slow target from the south (a walker beside Table I's vehicle): a wider start (5 m
  # standard deviation) and headings known less well (a quarter turn, then a third), so that
  # searching for it matters; it stays inside the region at its top speed (8 m/s x 50 s).
  - count: 1
    initial_position:
      mean: [420, -80]
      covariance: [[25, 0], [0, 25]]
    intervals:
      - start: 0
        end: 25
        heading: {distribution: uniform, low: pi/2, high: pi}
        speed: {distribution: uniform, low: 3, high: 6}
      - start: 25
        end: 50
        heading: {distribution: truncated_normal, mean: pi/2, sd: 0.4, low: pi/6, high: 5pi/6}
        speed: {distribution: uniform, low: 4, high: 8}
sensors:
  - count: 20          # paper_fig5's n = 20
    fov_radius: 5      # paper_fig5's r = 5 m
    # A real sensor misses now and then: 0.9 keeps one look in ten empty although the target
    # is in the FoV, so the belief must not rule out a disk after one empty look.
    detection_probability: 0.9
    # Expected false detections per sensor and step: 20 sensors x 500 steps x 0.002 = 20 per
    # mission, as many as a good plan's true detections, so false alarms matter without
    # drowning the true ones.
    false_alarm_rate: 0.002
    hull_radius: 0.5   # paper_fig5's Box2D body
    dynamics: {model: single_integrator, max_speed: 10}  # paper_fig5's 10 m/s
    initial_positions: uniform  # Section V's random initial conditions
planner:
  # paper_fig5's default, cheap enough for every end-to-end test; `--planner vim` flies the
  # paper's planner, which optimises the expected number of detections summed over both
  # targets (docs/images/search_and_track_frame.png).
  name: grid
# Particles per target: 2000 put ~200 in a 5 m disk where the belief is dense (enough for a
# P_d to about 2%) and update in well under a millisecond per step; resample when fewer than
# half of them carry the weight (the usual ESS rule).
belief: {particles: 2000, resample_threshold: 0.5}
