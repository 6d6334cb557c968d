# Unseen: two formations of four swap sides head-on (each is the other's moving, reacting
# obstacle; training has one formation and scripted obstacles only), with two side crossers.
scenario:
  name: unseen_two_formations
  dt_s: 0.2                  # paper VII-D
  max_steps: 500             # paper VII-D
  arena: {width_m: 10.0, height_m: 10.0, walls: true}   # as the Fig. 7 scenes
  goal_tolerance_m: 0.05
  near_miss_margin_m: 0.1
  unicycle:
    v_max_mps: 0.5
    max_turn_rad: 0.6283185307179586   # paper VII-D: 0.2*pi per step
  consensus: {alpha: 0.5, beta: 0.5, gamma: 1.0, normalize_by_degree: true}
  reward: {goal: 1.0, collision: -0.25, step: -0.01}   # paper Eq. 16
  formations:
    - start_m: [-3.5, 0.3]
      goal_m: [3.5, 0.3]
      start_heading_rad: 0.0
      start_jitter_m: 0.05
      topology: complete
      robots:                # the shipped policy's 0.6 m square, safe radius 0.1
        - {offset_m: [0.3, 0.3], radius_m: 0.1}
        - {offset_m: [0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.3, 0.3], radius_m: 0.1}
        - {offset_m: [-0.3, -0.3], radius_m: 0.1}
    - start_m: [3.5, -0.3]
      goal_m: [-3.5, -0.3]
      start_heading_rad: 3.141592653589793
      start_jitter_m: 0.05
      topology: complete
      robots:                # the shipped policy's 0.6 m square, safe radius 0.1
        - {offset_m: [0.3, 0.3], radius_m: 0.1}
        - {offset_m: [0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.3, 0.3], radius_m: 0.1}
        - {offset_m: [-0.3, -0.3], radius_m: 0.1}
  obstacles:
    pattern: side
    count: 2
    radius_m: 0.1
    speed_mps: 0.4
    spawn_distance_m: 3.5
    lateral_spread_m: 1.0
    jitter_m: 0.2
    speed_jitter: 0.2
    start_delay_s: 0.0
run:
  episodes: 50
  seed: 3001                 # the held-out suite's seed; training uses 1, validation 2001
  policy: consensus
runtime:
  mode: lockstep
  tick_hz: 50
  command_timeout_ms: 500
  neighbour_timeout_ms: 200
  discovery_timeout_s: 120
  domain_id: auto
