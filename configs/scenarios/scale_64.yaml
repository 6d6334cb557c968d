# Scaling scenario: 64 formation robots (8 formations of 8), plus 16 obstacles.
# Formations drive along lanes in alternating directions; dynamic obstacles cross the arena at
# random. Kinematics, radii, gains and speeds are those of the Fig. 7 scenarios
# (formation_opposite.yaml); only the arena, lanes and obstacle count are new (chosen).
# 32 robots per swarm-agent process, one process per core of the 2-core machine: over DDS it
# ticks at 500-1100 ticks/s, against 35-50 with a process per robot (docs/benchmarks.md).
scenario:
  name: scale_64
  dt_s: 0.2                  # paper VII-D
  max_steps: 500             # paper VII-D
  arena: {width_m: 24.0, height_m: 24.0, walls: true}   # chosen: room for the lanes
  goal_tolerance_m: 0.05
  near_miss_margin_m: 0.1
  unicycle:
    v_max_mps: 0.5
    max_turn_rad: 0.6283185307179586   # paper VII-D: 0.2*pi per step
  consensus: {alpha: 0.5, beta: 0.5, gamma: 1.0, normalize_by_degree: true}
  reward: {goal: 1.0, collision: -0.25, step: -0.01}   # paper Eq. 16
  formations:
    - start_m: [-7.0, -7.0]
      goal_m: [7.0, -7.0]
      start_heading_rad: 0.0
      start_jitter_m: 0.05
      topology: ring         # chosen: two neighbours each keeps DDS endpoints few
      robots:                # radius_m 0.1: paper VII-D safe radius
        - {offset_m: [0.9, 0.3], radius_m: 0.1}
        - {offset_m: [0.9, -0.3], radius_m: 0.1}
        - {offset_m: [0.3, 0.3], radius_m: 0.1}
        - {offset_m: [0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.3, 0.3], radius_m: 0.1}
        - {offset_m: [-0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.9, 0.3], radius_m: 0.1}
        - {offset_m: [-0.9, -0.3], radius_m: 0.1}
    - start_m: [7.0, -5.0]
      goal_m: [-7.0, -5.0]
      start_heading_rad: 3.141592653589793
      start_jitter_m: 0.05
      topology: ring         # chosen: two neighbours each keeps DDS endpoints few
      robots:                # radius_m 0.1: paper VII-D safe radius
        - {offset_m: [0.9, 0.3], radius_m: 0.1}
        - {offset_m: [0.9, -0.3], radius_m: 0.1}
        - {offset_m: [0.3, 0.3], radius_m: 0.1}
        - {offset_m: [0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.3, 0.3], radius_m: 0.1}
        - {offset_m: [-0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.9, 0.3], radius_m: 0.1}
        - {offset_m: [-0.9, -0.3], radius_m: 0.1}
    - start_m: [-7.0, -3.0]
      goal_m: [7.0, -3.0]
      start_heading_rad: 0.0
      start_jitter_m: 0.05
      topology: ring         # chosen: two neighbours each keeps DDS endpoints few
      robots:                # radius_m 0.1: paper VII-D safe radius
        - {offset_m: [0.9, 0.3], radius_m: 0.1}
        - {offset_m: [0.9, -0.3], radius_m: 0.1}
        - {offset_m: [0.3, 0.3], radius_m: 0.1}
        - {offset_m: [0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.3, 0.3], radius_m: 0.1}
        - {offset_m: [-0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.9, 0.3], radius_m: 0.1}
        - {offset_m: [-0.9, -0.3], radius_m: 0.1}
    - start_m: [7.0, -1.0]
      goal_m: [-7.0, -1.0]
      start_heading_rad: 3.141592653589793
      start_jitter_m: 0.05
      topology: ring         # chosen: two neighbours each keeps DDS endpoints few
      robots:                # radius_m 0.1: paper VII-D safe radius
        - {offset_m: [0.9, 0.3], radius_m: 0.1}
        - {offset_m: [0.9, -0.3], radius_m: 0.1}
        - {offset_m: [0.3, 0.3], radius_m: 0.1}
        - {offset_m: [0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.3, 0.3], radius_m: 0.1}
        - {offset_m: [-0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.9, 0.3], radius_m: 0.1}
        - {offset_m: [-0.9, -0.3], radius_m: 0.1}
    - start_m: [-7.0, 1.0]
      goal_m: [7.0, 1.0]
      start_heading_rad: 0.0
      start_jitter_m: 0.05
      topology: ring         # chosen: two neighbours each keeps DDS endpoints few
      robots:                # radius_m 0.1: paper VII-D safe radius
        - {offset_m: [0.9, 0.3], radius_m: 0.1}
        - {offset_m: [0.9, -0.3], radius_m: 0.1}
        - {offset_m: [0.3, 0.3], radius_m: 0.1}
        - {offset_m: [0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.3, 0.3], radius_m: 0.1}
        - {offset_m: [-0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.9, 0.3], radius_m: 0.1}
        - {offset_m: [-0.9, -0.3], radius_m: 0.1}
    - start_m: [7.0, 3.0]
      goal_m: [-7.0, 3.0]
      start_heading_rad: 3.141592653589793
      start_jitter_m: 0.05
      topology: ring         # chosen: two neighbours each keeps DDS endpoints few
      robots:                # radius_m 0.1: paper VII-D safe radius
        - {offset_m: [0.9, 0.3], radius_m: 0.1}
        - {offset_m: [0.9, -0.3], radius_m: 0.1}
        - {offset_m: [0.3, 0.3], radius_m: 0.1}
        - {offset_m: [0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.3, 0.3], radius_m: 0.1}
        - {offset_m: [-0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.9, 0.3], radius_m: 0.1}
        - {offset_m: [-0.9, -0.3], radius_m: 0.1}
    - start_m: [-7.0, 5.0]
      goal_m: [7.0, 5.0]
      start_heading_rad: 0.0
      start_jitter_m: 0.05
      topology: ring         # chosen: two neighbours each keeps DDS endpoints few
      robots:                # radius_m 0.1: paper VII-D safe radius
        - {offset_m: [0.9, 0.3], radius_m: 0.1}
        - {offset_m: [0.9, -0.3], radius_m: 0.1}
        - {offset_m: [0.3, 0.3], radius_m: 0.1}
        - {offset_m: [0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.3, 0.3], radius_m: 0.1}
        - {offset_m: [-0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.9, 0.3], radius_m: 0.1}
        - {offset_m: [-0.9, -0.3], radius_m: 0.1}
    - start_m: [7.0, 7.0]
      goal_m: [-7.0, 7.0]
      start_heading_rad: 3.141592653589793
      start_jitter_m: 0.05
      topology: ring         # chosen: two neighbours each keeps DDS endpoints few
      robots:                # radius_m 0.1: paper VII-D safe radius
        - {offset_m: [0.9, 0.3], radius_m: 0.1}
        - {offset_m: [0.9, -0.3], radius_m: 0.1}
        - {offset_m: [0.3, 0.3], radius_m: 0.1}
        - {offset_m: [0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.3, 0.3], radius_m: 0.1}
        - {offset_m: [-0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.9, 0.3], radius_m: 0.1}
        - {offset_m: [-0.9, -0.3], radius_m: 0.1}
  obstacles:
    pattern: random_crossing
    count: 16
    radius_m: 0.1            # paper VII-D: safe radius 0.1
    speed_mps: 0.4
    spawn_distance_m: 11.5   # chosen: outside every formation start and goal, inside the walls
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
deployment:
  robots_per_process: 32    # chosen: 2 agent processes, 7 participants
