# Scaling scenario: 4 formation robots (1 formation of 4), plus 2 obstacles: the smallest point of
# the 4-1024 robot sweep (bench/swarm/scale_sweep.py). The formation drives along one lane;
# dynamic obstacles cross the arena at random. Kinematics, radii, gains, speeds, arena and lane
# length are those of scale_16.yaml (the Fig. 7 scenarios); only the formation and obstacle
# counts are new (chosen).
scenario:
  name: scale_4
  dt_s: 0.2                  # paper VII-D
  max_steps: 500             # paper VII-D
  arena: {width_m: 24.0, height_m: 24.0, walls: true}   # chosen: the arena of scale_16
  goal_tolerance_m: 0.05
  near_miss_margin_m: 0.1
  unicycle:
    v_max_mps: 0.5
    max_turn_rad: 0.6283185307179586   # paper VII-D: 0.2*pi per step
  consensus: {alpha: 0.5, beta: 0.5, gamma: 1.0, normalize_by_degree: true}
  reward: {goal: 1.0, collision: -0.25, step: -0.01}   # paper Eq. 16
  formations:
    - start_m: [-7.0, 0.0]
      goal_m: [7.0, 0.0]
      start_heading_rad: 0.0
      start_jitter_m: 0.05
      topology: ring         # chosen: two neighbours each keeps DDS endpoints few
      robots:                # radius_m 0.1: paper VII-D safe radius
        - {offset_m: [0.3, 0.3], radius_m: 0.1}
        - {offset_m: [0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.3, 0.3], radius_m: 0.1}
        - {offset_m: [-0.3, -0.3], radius_m: 0.1}
  obstacles:
    pattern: random_crossing
    count: 2                 # chosen: half the robot count, as in scale_16
    radius_m: 0.1            # paper VII-D: safe radius 0.1
    speed_mps: 0.4
    spawn_distance_m: 11.5   # chosen: outside the formation's start and goal, inside the walls
    jitter_m: 0.2
    speed_jitter: 0.2
run:
  episodes: 2
  seed: 1
  policy: consensus
runtime:
  mode: lockstep
  tick_hz: 50
  command_timeout_ms: 500
  neighbour_timeout_ms: 200
  discovery_timeout_s: 120
  domain_id: auto
