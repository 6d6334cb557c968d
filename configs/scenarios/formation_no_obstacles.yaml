# Test scenario: 4 robots, no obstacles, a short route. The formation starts up to 0.25 m off
# shape (start jitter) and must close up to the square by the time it reaches its goal.
scenario:
  name: formation_no_obstacles
  dt_s: 0.2                  # paper VII-D
  max_steps: 150             # few steps: a fast test
  arena: {width_m: 10.0, height_m: 10.0, walls: true}
  goal_tolerance_m: 0.02     # tight, so a success means the shape is within a few cm
  near_miss_margin_m: 0.1
  unicycle:
    v_max_mps: 0.5
    max_turn_rad: 0.6283185307179586   # paper VII-D: 0.2*pi per step
  consensus: {alpha: 0.5, beta: 0.5, gamma: 1.0, normalize_by_degree: true}
  formations:
    - start_m: [-1.5, 0.0]
      goal_m: [1.5, 0.0]
      start_heading_rad: 0.0
      start_jitter_m: 0.25
      topology: leader_follower
      robots:                # radius_m 0.1: paper VII-D safe radius
        - {offset_m: [0.3, 0.3], radius_m: 0.1}
        - {offset_m: [0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.3, 0.3], radius_m: 0.1}
        - {offset_m: [-0.3, -0.3], radius_m: 0.1}
run:
  episodes: 3
  seed: 7
  policy: consensus
