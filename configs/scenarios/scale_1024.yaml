# Scaling scenario: 1024 formation robots (128 formations of 8), plus 128 obstacles.
# Four columns of 32 lanes (2 m apart), each lane 14 m long; formations drive along them in
# alternating directions; dynamic obstacles cross the arena at random. Kinematics, radii, gains
# and speeds are those of scale_64.yaml and scale_256.yaml (the Fig. 7 scenarios); only the
# arena, lanes and obstacle count are new (chosen). 128 robots per swarm-agent process: 8 agent
# processes, 13 DDS participants, which discover in about 5 s and tick at about 25 ticks/s over
# DDS on the 2-core machine (docs/benchmarks.md, "Scaling"); 16 per process (64 processes)
# discovered in 34 s.
scenario:
  name: scale_1024
  dt_s: 0.2                  # paper VII-D
  max_steps: 500             # paper VII-D
  arena: {width_m: 120.0, height_m: 120.0, walls: true}   # chosen: lanes well inside the spawn circle
  goal_tolerance_m: 0.05
  near_miss_margin_m: 0.1
  unicycle:
    v_max_mps: 0.5
    max_turn_rad: 0.6283185307179586   # paper VII-D: 0.2*pi per step
  consensus: {alpha: 0.5, beta: 0.5, gamma: 1.0, normalize_by_degree: true}
  reward: {goal: 1.0, collision: -0.25, step: -0.01}   # paper Eq. 16
  formations:
    - start_m: [-49.0, -31.0]
      goal_m: [-35.0, -31.0]
      start_heading_rad: 0.0
      start_jitter_m: 0.05
      topology: ring
      robots:                # radius_m 0.1: paper VII-D safe radius
        - {offset_m: [0.9, 0.3], radius_m: 0.1}
        - {offset_m: [0.9, -0.3], radius_m: 0.1}
        - {offset_m: [0.3, 0.3], radius_m: 0.1}
        - {offset_m: [0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.3, 0.3], radius_m: 0.1}
        - {offset_m: [-0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.9, 0.3], radius_m: 0.1}
        - {offset_m: [-0.9, -0.3], radius_m: 0.1}
    - start_m: [-35.0, -29.0]
      goal_m: [-49.0, -29.0]
      start_heading_rad: 3.141592653589793
      start_jitter_m: 0.05
      topology: ring
      robots:                # radius_m 0.1: paper VII-D safe radius
        - {offset_m: [0.9, 0.3], radius_m: 0.1}
        - {offset_m: [0.9, -0.3], radius_m: 0.1}
        - {offset_m: [0.3, 0.3], radius_m: 0.1}
        - {offset_m: [0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.3, 0.3], radius_m: 0.1}
        - {offset_m: [-0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.9, 0.3], radius_m: 0.1}
        - {offset_m: [-0.9, -0.3], radius_m: 0.1}
    - start_m: [-49.0, -27.0]
      goal_m: [-35.0, -27.0]
      start_heading_rad: 0.0
      start_jitter_m: 0.05
      topology: ring
      robots:                # radius_m 0.1: paper VII-D safe radius
        - {offset_m: [0.9, 0.3], radius_m: 0.1}
        - {offset_m: [0.9, -0.3], radius_m: 0.1}
        - {offset_m: [0.3, 0.3], radius_m: 0.1}
        - {offset_m: [0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.3, 0.3], radius_m: 0.1}
        - {offset_m: [-0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.9, 0.3], radius_m: 0.1}
        - {offset_m: [-0.9, -0.3], radius_m: 0.1}
    - start_m: [-35.0, -25.0]
      goal_m: [-49.0, -25.0]
      start_heading_rad: 3.141592653589793
      start_jitter_m: 0.05
      topology: ring
      robots:                # radius_m 0.1: paper VII-D safe radius
        - {offset_m: [0.9, 0.3], radius_m: 0.1}
        - {offset_m: [0.9, -0.3], radius_m: 0.1}
        - {offset_m: [0.3, 0.3], radius_m: 0.1}
        - {offset_m: [0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.3, 0.3], radius_m: 0.1}
        - {offset_m: [-0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.9, 0.3], radius_m: 0.1}
        - {offset_m: [-0.9, -0.3], radius_m: 0.1}
    - start_m: [-49.0, -23.0]
      goal_m: [-35.0, -23.0]
      start_heading_rad: 0.0
      start_jitter_m: 0.05
      topology: ring
      robots:                # radius_m 0.1: paper VII-D safe radius
        - {offset_m: [0.9, 0.3], radius_m: 0.1}
        - {offset_m: [0.9, -0.3], radius_m: 0.1}
        - {offset_m: [0.3, 0.3], radius_m: 0.1}
        - {offset_m: [0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.3, 0.3], radius_m: 0.1}
        - {offset_m: [-0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.9, 0.3], radius_m: 0.1}
        - {offset_m: [-0.9, -0.3], radius_m: 0.1}
    - start_m: [-35.0, -21.0]
      goal_m: [-49.0, -21.0]
      start_heading_rad: 3.141592653589793
      start_jitter_m: 0.05
      topology: ring
      robots:                # radius_m 0.1: paper VII-D safe radius
        - {offset_m: [0.9, 0.3], radius_m: 0.1}
        - {offset_m: [0.9, -0.3], radius_m: 0.1}
        - {offset_m: [0.3, 0.3], radius_m: 0.1}
        - {offset_m: [0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.3, 0.3], radius_m: 0.1}
        - {offset_m: [-0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.9, 0.3], radius_m: 0.1}
        - {offset_m: [-0.9, -0.3], radius_m: 0.1}
    - start_m: [-49.0, -19.0]
      goal_m: [-35.0, -19.0]
      start_heading_rad: 0.0
      start_jitter_m: 0.05
      topology: ring
      robots:                # radius_m 0.1: paper VII-D safe radius
        - {offset_m: [0.9, 0.3], radius_m: 0.1}
        - {offset_m: [0.9, -0.3], radius_m: 0.1}
        - {offset_m: [0.3, 0.3], radius_m: 0.1}
        - {offset_m: [0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.3, 0.3], radius_m: 0.1}
        - {offset_m: [-0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.9, 0.3], radius_m: 0.1}
        - {offset_m: [-0.9, -0.3], radius_m: 0.1}
    - start_m: [-35.0, -17.0]
      goal_m: [-49.0, -17.0]
      start_heading_rad: 3.141592653589793
      start_jitter_m: 0.05
      topology: ring
      robots:                # radius_m 0.1: paper VII-D safe radius
        - {offset_m: [0.9, 0.3], radius_m: 0.1}
        - {offset_m: [0.9, -0.3], radius_m: 0.1}
        - {offset_m: [0.3, 0.3], radius_m: 0.1}
        - {offset_m: [0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.3, 0.3], radius_m: 0.1}
        - {offset_m: [-0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.9, 0.3], radius_m: 0.1}
        - {offset_m: [-0.9, -0.3], radius_m: 0.1}
    - start_m: [-49.0, -15.0]
      goal_m: [-35.0, -15.0]
      start_heading_rad: 0.0
      start_jitter_m: 0.05
      topology: ring
      robots:                # radius_m 0.1: paper VII-D safe radius
        - {offset_m: [0.9, 0.3], radius_m: 0.1}
        - {offset_m: [0.9, -0.3], radius_m: 0.1}
        - {offset_m: [0.3, 0.3], radius_m: 0.1}
        - {offset_m: [0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.3, 0.3], radius_m: 0.1}
        - {offset_m: [-0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.9, 0.3], radius_m: 0.1}
        - {offset_m: [-0.9, -0.3], radius_m: 0.1}
    - start_m: [-35.0, -13.0]
      goal_m: [-49.0, -13.0]
      start_heading_rad: 3.141592653589793
      start_jitter_m: 0.05
      topology: ring
      robots:                # radius_m 0.1: paper VII-D safe radius
        - {offset_m: [0.9, 0.3], radius_m: 0.1}
        - {offset_m: [0.9, -0.3], radius_m: 0.1}
        - {offset_m: [0.3, 0.3], radius_m: 0.1}
        - {offset_m: [0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.3, 0.3], radius_m: 0.1}
        - {offset_m: [-0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.9, 0.3], radius_m: 0.1}
        - {offset_m: [-0.9, -0.3], radius_m: 0.1}
    - start_m: [-49.0, -11.0]
      goal_m: [-35.0, -11.0]
      start_heading_rad: 0.0
      start_jitter_m: 0.05
      topology: ring
      robots:                # radius_m 0.1: paper VII-D safe radius
        - {offset_m: [0.9, 0.3], radius_m: 0.1}
        - {offset_m: [0.9, -0.3], radius_m: 0.1}
        - {offset_m: [0.3, 0.3], radius_m: 0.1}
        - {offset_m: [0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.3, 0.3], radius_m: 0.1}
        - {offset_m: [-0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.9, 0.3], radius_m: 0.1}
        - {offset_m: [-0.9, -0.3], radius_m: 0.1}
    - start_m: [-35.0, -9.0]
      goal_m: [-49.0, -9.0]
      start_heading_rad: 3.141592653589793
      start_jitter_m: 0.05
      topology: ring
      robots:                # radius_m 0.1: paper VII-D safe radius
        - {offset_m: [0.9, 0.3], radius_m: 0.1}
        - {offset_m: [0.9, -0.3], radius_m: 0.1}
        - {offset_m: [0.3, 0.3], radius_m: 0.1}
        - {offset_m: [0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.3, 0.3], radius_m: 0.1}
        - {offset_m: [-0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.9, 0.3], radius_m: 0.1}
        - {offset_m: [-0.9, -0.3], radius_m: 0.1}
    - start_m: [-49.0, -7.0]
      goal_m: [-35.0, -7.0]
      start_heading_rad: 0.0
      start_jitter_m: 0.05
      topology: ring
      robots:                # radius_m 0.1: paper VII-D safe radius
        - {offset_m: [0.9, 0.3], radius_m: 0.1}
        - {offset_m: [0.9, -0.3], radius_m: 0.1}
        - {offset_m: [0.3, 0.3], radius_m: 0.1}
        - {offset_m: [0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.3, 0.3], radius_m: 0.1}
        - {offset_m: [-0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.9, 0.3], radius_m: 0.1}
        - {offset_m: [-0.9, -0.3], radius_m: 0.1}
    - start_m: [-35.0, -5.0]
      goal_m: [-49.0, -5.0]
      start_heading_rad: 3.141592653589793
      start_jitter_m: 0.05
      topology: ring
      robots:                # radius_m 0.1: paper VII-D safe radius
        - {offset_m: [0.9, 0.3], radius_m: 0.1}
        - {offset_m: [0.9, -0.3], radius_m: 0.1}
        - {offset_m: [0.3, 0.3], radius_m: 0.1}
        - {offset_m: [0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.3, 0.3], radius_m: 0.1}
        - {offset_m: [-0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.9, 0.3], radius_m: 0.1}
        - {offset_m: [-0.9, -0.3], radius_m: 0.1}
    - start_m: [-49.0, -3.0]
      goal_m: [-35.0, -3.0]
      start_heading_rad: 0.0
      start_jitter_m: 0.05
      topology: ring
      robots:                # radius_m 0.1: paper VII-D safe radius
        - {offset_m: [0.9, 0.3], radius_m: 0.1}
        - {offset_m: [0.9, -0.3], radius_m: 0.1}
        - {offset_m: [0.3, 0.3], radius_m: 0.1}
        - {offset_m: [0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.3, 0.3], radius_m: 0.1}
        - {offset_m: [-0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.9, 0.3], radius_m: 0.1}
        - {offset_m: [-0.9, -0.3], radius_m: 0.1}
    - start_m: [-35.0, -1.0]
      goal_m: [-49.0, -1.0]
      start_heading_rad: 3.141592653589793
      start_jitter_m: 0.05
      topology: ring
      robots:                # radius_m 0.1: paper VII-D safe radius
        - {offset_m: [0.9, 0.3], radius_m: 0.1}
        - {offset_m: [0.9, -0.3], radius_m: 0.1}
        - {offset_m: [0.3, 0.3], radius_m: 0.1}
        - {offset_m: [0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.3, 0.3], radius_m: 0.1}
        - {offset_m: [-0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.9, 0.3], radius_m: 0.1}
        - {offset_m: [-0.9, -0.3], radius_m: 0.1}
    - start_m: [-49.0, 1.0]
      goal_m: [-35.0, 1.0]
      start_heading_rad: 0.0
      start_jitter_m: 0.05
      topology: ring
      robots:                # radius_m 0.1: paper VII-D safe radius
        - {offset_m: [0.9, 0.3], radius_m: 0.1}
        - {offset_m: [0.9, -0.3], radius_m: 0.1}
        - {offset_m: [0.3, 0.3], radius_m: 0.1}
        - {offset_m: [0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.3, 0.3], radius_m: 0.1}
        - {offset_m: [-0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.9, 0.3], radius_m: 0.1}
        - {offset_m: [-0.9, -0.3], radius_m: 0.1}
    - start_m: [-35.0, 3.0]
      goal_m: [-49.0, 3.0]
      start_heading_rad: 3.141592653589793
      start_jitter_m: 0.05
      topology: ring
      robots:                # radius_m 0.1: paper VII-D safe radius
        - {offset_m: [0.9, 0.3], radius_m: 0.1}
        - {offset_m: [0.9, -0.3], radius_m: 0.1}
        - {offset_m: [0.3, 0.3], radius_m: 0.1}
        - {offset_m: [0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.3, 0.3], radius_m: 0.1}
        - {offset_m: [-0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.9, 0.3], radius_m: 0.1}
        - {offset_m: [-0.9, -0.3], radius_m: 0.1}
    - start_m: [-49.0, 5.0]
      goal_m: [-35.0, 5.0]
      start_heading_rad: 0.0
      start_jitter_m: 0.05
      topology: ring
      robots:                # radius_m 0.1: paper VII-D safe radius
        - {offset_m: [0.9, 0.3], radius_m: 0.1}
        - {offset_m: [0.9, -0.3], radius_m: 0.1}
        - {offset_m: [0.3, 0.3], radius_m: 0.1}
        - {offset_m: [0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.3, 0.3], radius_m: 0.1}
        - {offset_m: [-0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.9, 0.3], radius_m: 0.1}
        - {offset_m: [-0.9, -0.3], radius_m: 0.1}
    - start_m: [-35.0, 7.0]
      goal_m: [-49.0, 7.0]
      start_heading_rad: 3.141592653589793
      start_jitter_m: 0.05
      topology: ring
      robots:                # radius_m 0.1: paper VII-D safe radius
        - {offset_m: [0.9, 0.3], radius_m: 0.1}
        - {offset_m: [0.9, -0.3], radius_m: 0.1}
        - {offset_m: [0.3, 0.3], radius_m: 0.1}
        - {offset_m: [0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.3, 0.3], radius_m: 0.1}
        - {offset_m: [-0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.9, 0.3], radius_m: 0.1}
        - {offset_m: [-0.9, -0.3], radius_m: 0.1}
    - start_m: [-49.0, 9.0]
      goal_m: [-35.0, 9.0]
      start_heading_rad: 0.0
      start_jitter_m: 0.05
      topology: ring
      robots:                # radius_m 0.1: paper VII-D safe radius
        - {offset_m: [0.9, 0.3], radius_m: 0.1}
        - {offset_m: [0.9, -0.3], radius_m: 0.1}
        - {offset_m: [0.3, 0.3], radius_m: 0.1}
        - {offset_m: [0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.3, 0.3], radius_m: 0.1}
        - {offset_m: [-0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.9, 0.3], radius_m: 0.1}
        - {offset_m: [-0.9, -0.3], radius_m: 0.1}
    - start_m: [-35.0, 11.0]
      goal_m: [-49.0, 11.0]
      start_heading_rad: 3.141592653589793
      start_jitter_m: 0.05
      topology: ring
      robots:                # radius_m 0.1: paper VII-D safe radius
        - {offset_m: [0.9, 0.3], radius_m: 0.1}
        - {offset_m: [0.9, -0.3], radius_m: 0.1}
        - {offset_m: [0.3, 0.3], radius_m: 0.1}
        - {offset_m: [0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.3, 0.3], radius_m: 0.1}
        - {offset_m: [-0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.9, 0.3], radius_m: 0.1}
        - {offset_m: [-0.9, -0.3], radius_m: 0.1}
    - start_m: [-49.0, 13.0]
      goal_m: [-35.0, 13.0]
      start_heading_rad: 0.0
      start_jitter_m: 0.05
      topology: ring
      robots:                # radius_m 0.1: paper VII-D safe radius
        - {offset_m: [0.9, 0.3], radius_m: 0.1}
        - {offset_m: [0.9, -0.3], radius_m: 0.1}
        - {offset_m: [0.3, 0.3], radius_m: 0.1}
        - {offset_m: [0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.3, 0.3], radius_m: 0.1}
        - {offset_m: [-0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.9, 0.3], radius_m: 0.1}
        - {offset_m: [-0.9, -0.3], radius_m: 0.1}
    - start_m: [-35.0, 15.0]
      goal_m: [-49.0, 15.0]
      start_heading_rad: 3.141592653589793
      start_jitter_m: 0.05
      topology: ring
      robots:                # radius_m 0.1: paper VII-D safe radius
        - {offset_m: [0.9, 0.3], radius_m: 0.1}
        - {offset_m: [0.9, -0.3], radius_m: 0.1}
        - {offset_m: [0.3, 0.3], radius_m: 0.1}
        - {offset_m: [0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.3, 0.3], radius_m: 0.1}
        - {offset_m: [-0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.9, 0.3], radius_m: 0.1}
        - {offset_m: [-0.9, -0.3], radius_m: 0.1}
    - start_m: [-49.0, 17.0]
      goal_m: [-35.0, 17.0]
      start_heading_rad: 0.0
      start_jitter_m: 0.05
      topology: ring
      robots:                # radius_m 0.1: paper VII-D safe radius
        - {offset_m: [0.9, 0.3], radius_m: 0.1}
        - {offset_m: [0.9, -0.3], radius_m: 0.1}
        - {offset_m: [0.3, 0.3], radius_m: 0.1}
        - {offset_m: [0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.3, 0.3], radius_m: 0.1}
        - {offset_m: [-0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.9, 0.3], radius_m: 0.1}
        - {offset_m: [-0.9, -0.3], radius_m: 0.1}
    - start_m: [-35.0, 19.0]
      goal_m: [-49.0, 19.0]
      start_heading_rad: 3.141592653589793
      start_jitter_m: 0.05
      topology: ring
      robots:                # radius_m 0.1: paper VII-D safe radius
        - {offset_m: [0.9, 0.3], radius_m: 0.1}
        - {offset_m: [0.9, -0.3], radius_m: 0.1}
        - {offset_m: [0.3, 0.3], radius_m: 0.1}
        - {offset_m: [0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.3, 0.3], radius_m: 0.1}
        - {offset_m: [-0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.9, 0.3], radius_m: 0.1}
        - {offset_m: [-0.9, -0.3], radius_m: 0.1}
    - start_m: [-49.0, 21.0]
      goal_m: [-35.0, 21.0]
      start_heading_rad: 0.0
      start_jitter_m: 0.05
      topology: ring
      robots:                # radius_m 0.1: paper VII-D safe radius
        - {offset_m: [0.9, 0.3], radius_m: 0.1}
        - {offset_m: [0.9, -0.3], radius_m: 0.1}
        - {offset_m: [0.3, 0.3], radius_m: 0.1}
        - {offset_m: [0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.3, 0.3], radius_m: 0.1}
        - {offset_m: [-0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.9, 0.3], radius_m: 0.1}
        - {offset_m: [-0.9, -0.3], radius_m: 0.1}
    - start_m: [-35.0, 23.0]
      goal_m: [-49.0, 23.0]
      start_heading_rad: 3.141592653589793
      start_jitter_m: 0.05
      topology: ring
      robots:                # radius_m 0.1: paper VII-D safe radius
        - {offset_m: [0.9, 0.3], radius_m: 0.1}
        - {offset_m: [0.9, -0.3], radius_m: 0.1}
        - {offset_m: [0.3, 0.3], radius_m: 0.1}
        - {offset_m: [0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.3, 0.3], radius_m: 0.1}
        - {offset_m: [-0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.9, 0.3], radius_m: 0.1}
        - {offset_m: [-0.9, -0.3], radius_m: 0.1}
    - start_m: [-49.0, 25.0]
      goal_m: [-35.0, 25.0]
      start_heading_rad: 0.0
      start_jitter_m: 0.05
      topology: ring
      robots:                # radius_m 0.1: paper VII-D safe radius
        - {offset_m: [0.9, 0.3], radius_m: 0.1}
        - {offset_m: [0.9, -0.3], radius_m: 0.1}
        - {offset_m: [0.3, 0.3], radius_m: 0.1}
        - {offset_m: [0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.3, 0.3], radius_m: 0.1}
        - {offset_m: [-0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.9, 0.3], radius_m: 0.1}
        - {offset_m: [-0.9, -0.3], radius_m: 0.1}
    - start_m: [-35.0, 27.0]
      goal_m: [-49.0, 27.0]
      start_heading_rad: 3.141592653589793
      start_jitter_m: 0.05
      topology: ring
      robots:                # radius_m 0.1: paper VII-D safe radius
        - {offset_m: [0.9, 0.3], radius_m: 0.1}
        - {offset_m: [0.9, -0.3], radius_m: 0.1}
        - {offset_m: [0.3, 0.3], radius_m: 0.1}
        - {offset_m: [0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.3, 0.3], radius_m: 0.1}
        - {offset_m: [-0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.9, 0.3], radius_m: 0.1}
        - {offset_m: [-0.9, -0.3], radius_m: 0.1}
    - start_m: [-49.0, 29.0]
      goal_m: [-35.0, 29.0]
      start_heading_rad: 0.0
      start_jitter_m: 0.05
      topology: ring
      robots:                # radius_m 0.1: paper VII-D safe radius
        - {offset_m: [0.9, 0.3], radius_m: 0.1}
        - {offset_m: [0.9, -0.3], radius_m: 0.1}
        - {offset_m: [0.3, 0.3], radius_m: 0.1}
        - {offset_m: [0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.3, 0.3], radius_m: 0.1}
        - {offset_m: [-0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.9, 0.3], radius_m: 0.1}
        - {offset_m: [-0.9, -0.3], radius_m: 0.1}
    - start_m: [-35.0, 31.0]
      goal_m: [-49.0, 31.0]
      start_heading_rad: 3.141592653589793
      start_jitter_m: 0.05
      topology: ring
      robots:                # radius_m 0.1: paper VII-D safe radius
        - {offset_m: [0.9, 0.3], radius_m: 0.1}
        - {offset_m: [0.9, -0.3], radius_m: 0.1}
        - {offset_m: [0.3, 0.3], radius_m: 0.1}
        - {offset_m: [0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.3, 0.3], radius_m: 0.1}
        - {offset_m: [-0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.9, 0.3], radius_m: 0.1}
        - {offset_m: [-0.9, -0.3], radius_m: 0.1}
    - start_m: [-21.0, -31.0]
      goal_m: [-7.0, -31.0]
      start_heading_rad: 0.0
      start_jitter_m: 0.05
      topology: ring
      robots:                # radius_m 0.1: paper VII-D safe radius
        - {offset_m: [0.9, 0.3], radius_m: 0.1}
        - {offset_m: [0.9, -0.3], radius_m: 0.1}
        - {offset_m: [0.3, 0.3], radius_m: 0.1}
        - {offset_m: [0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.3, 0.3], radius_m: 0.1}
        - {offset_m: [-0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.9, 0.3], radius_m: 0.1}
        - {offset_m: [-0.9, -0.3], radius_m: 0.1}
    - start_m: [-7.0, -29.0]
      goal_m: [-21.0, -29.0]
      start_heading_rad: 3.141592653589793
      start_jitter_m: 0.05
      topology: ring
      robots:                # radius_m 0.1: paper VII-D safe radius
        - {offset_m: [0.9, 0.3], radius_m: 0.1}
        - {offset_m: [0.9, -0.3], radius_m: 0.1}
        - {offset_m: [0.3, 0.3], radius_m: 0.1}
        - {offset_m: [0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.3, 0.3], radius_m: 0.1}
        - {offset_m: [-0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.9, 0.3], radius_m: 0.1}
        - {offset_m: [-0.9, -0.3], radius_m: 0.1}
    - start_m: [-21.0, -27.0]
      goal_m: [-7.0, -27.0]
      start_heading_rad: 0.0
      start_jitter_m: 0.05
      topology: ring
      robots:                # radius_m 0.1: paper VII-D safe radius
        - {offset_m: [0.9, 0.3], radius_m: 0.1}
        - {offset_m: [0.9, -0.3], radius_m: 0.1}
        - {offset_m: [0.3, 0.3], radius_m: 0.1}
        - {offset_m: [0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.3, 0.3], radius_m: 0.1}
        - {offset_m: [-0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.9, 0.3], radius_m: 0.1}
        - {offset_m: [-0.9, -0.3], radius_m: 0.1}
    - start_m: [-7.0, -25.0]
      goal_m: [-21.0, -25.0]
      start_heading_rad: 3.141592653589793
      start_jitter_m: 0.05
      topology: ring
      robots:                # radius_m 0.1: paper VII-D safe radius
        - {offset_m: [0.9, 0.3], radius_m: 0.1}
        - {offset_m: [0.9, -0.3], radius_m: 0.1}
        - {offset_m: [0.3, 0.3], radius_m: 0.1}
        - {offset_m: [0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.3, 0.3], radius_m: 0.1}
        - {offset_m: [-0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.9, 0.3], radius_m: 0.1}
        - {offset_m: [-0.9, -0.3], radius_m: 0.1}
    - start_m: [-21.0, -23.0]
      goal_m: [-7.0, -23.0]
      start_heading_rad: 0.0
      start_jitter_m: 0.05
      topology: ring
      robots:                # radius_m 0.1: paper VII-D safe radius
        - {offset_m: [0.9, 0.3], radius_m: 0.1}
        - {offset_m: [0.9, -0.3], radius_m: 0.1}
        - {offset_m: [0.3, 0.3], radius_m: 0.1}
        - {offset_m: [0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.3, 0.3], radius_m: 0.1}
        - {offset_m: [-0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.9, 0.3], radius_m: 0.1}
        - {offset_m: [-0.9, -0.3], radius_m: 0.1}
    - start_m: [-7.0, -21.0]
      goal_m: [-21.0, -21.0]
      start_heading_rad: 3.141592653589793
      start_jitter_m: 0.05
      topology: ring
      robots:                # radius_m 0.1: paper VII-D safe radius
        - {offset_m: [0.9, 0.3], radius_m: 0.1}
        - {offset_m: [0.9, -0.3], radius_m: 0.1}
        - {offset_m: [0.3, 0.3], radius_m: 0.1}
        - {offset_m: [0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.3, 0.3], radius_m: 0.1}
        - {offset_m: [-0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.9, 0.3], radius_m: 0.1}
        - {offset_m: [-0.9, -0.3], radius_m: 0.1}
    - start_m: [-21.0, -19.0]
      goal_m: [-7.0, -19.0]
      start_heading_rad: 0.0
      start_jitter_m: 0.05
      topology: ring
      robots:                # radius_m 0.1: paper VII-D safe radius
        - {offset_m: [0.9, 0.3], radius_m: 0.1}
        - {offset_m: [0.9, -0.3], radius_m: 0.1}
        - {offset_m: [0.3, 0.3], radius_m: 0.1}
        - {offset_m: [0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.3, 0.3], radius_m: 0.1}
        - {offset_m: [-0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.9, 0.3], radius_m: 0.1}
        - {offset_m: [-0.9, -0.3], radius_m: 0.1}
    - start_m: [-7.0, -17.0]
      goal_m: [-21.0, -17.0]
      start_heading_rad: 3.141592653589793
      start_jitter_m: 0.05
      topology: ring
      robots:                # radius_m 0.1: paper VII-D safe radius
        - {offset_m: [0.9, 0.3], radius_m: 0.1}
        - {offset_m: [0.9, -0.3], radius_m: 0.1}
        - {offset_m: [0.3, 0.3], radius_m: 0.1}
        - {offset_m: [0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.3, 0.3], radius_m: 0.1}
        - {offset_m: [-0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.9, 0.3], radius_m: 0.1}
        - {offset_m: [-0.9, -0.3], radius_m: 0.1}
    - start_m: [-21.0, -15.0]
      goal_m: [-7.0, -15.0]
      start_heading_rad: 0.0
      start_jitter_m: 0.05
      topology: ring
      robots:                # radius_m 0.1: paper VII-D safe radius
        - {offset_m: [0.9, 0.3], radius_m: 0.1}
        - {offset_m: [0.9, -0.3], radius_m: 0.1}
        - {offset_m: [0.3, 0.3], radius_m: 0.1}
        - {offset_m: [0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.3, 0.3], radius_m: 0.1}
        - {offset_m: [-0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.9, 0.3], radius_m: 0.1}
        - {offset_m: [-0.9, -0.3], radius_m: 0.1}
    - start_m: [-7.0, -13.0]
      goal_m: [-21.0, -13.0]
      start_heading_rad: 3.141592653589793
      start_jitter_m: 0.05
      topology: ring
      robots:                # radius_m 0.1: paper VII-D safe radius
        - {offset_m: [0.9, 0.3], radius_m: 0.1}
        - {offset_m: [0.9, -0.3], radius_m: 0.1}
        - {offset_m: [0.3, 0.3], radius_m: 0.1}
        - {offset_m: [0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.3, 0.3], radius_m: 0.1}
        - {offset_m: [-0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.9, 0.3], radius_m: 0.1}
        - {offset_m: [-0.9, -0.3], radius_m: 0.1}
    - start_m: [-21.0, -11.0]
      goal_m: [-7.0, -11.0]
      start_heading_rad: 0.0
      start_jitter_m: 0.05
      topology: ring
      robots:                # radius_m 0.1: paper VII-D safe radius
        - {offset_m: [0.9, 0.3], radius_m: 0.1}
        - {offset_m: [0.9, -0.3], radius_m: 0.1}
        - {offset_m: [0.3, 0.3], radius_m: 0.1}
        - {offset_m: [0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.3, 0.3], radius_m: 0.1}
        - {offset_m: [-0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.9, 0.3], radius_m: 0.1}
        - {offset_m: [-0.9, -0.3], radius_m: 0.1}
    - start_m: [-7.0, -9.0]
      goal_m: [-21.0, -9.0]
      start_heading_rad: 3.141592653589793
      start_jitter_m: 0.05
      topology: ring
      robots:                # radius_m 0.1: paper VII-D safe radius
        - {offset_m: [0.9, 0.3], radius_m: 0.1}
        - {offset_m: [0.9, -0.3], radius_m: 0.1}
        - {offset_m: [0.3, 0.3], radius_m: 0.1}
        - {offset_m: [0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.3, 0.3], radius_m: 0.1}
        - {offset_m: [-0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.9, 0.3], radius_m: 0.1}
        - {offset_m: [-0.9, -0.3], radius_m: 0.1}
    - start_m: [-21.0, -7.0]
      goal_m: [-7.0, -7.0]
      start_heading_rad: 0.0
      start_jitter_m: 0.05
      topology: ring
      robots:                # radius_m 0.1: paper VII-D safe radius
        - {offset_m: [0.9, 0.3], radius_m: 0.1}
        - {offset_m: [0.9, -0.3], radius_m: 0.1}
        - {offset_m: [0.3, 0.3], radius_m: 0.1}
        - {offset_m: [0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.3, 0.3], radius_m: 0.1}
        - {offset_m: [-0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.9, 0.3], radius_m: 0.1}
        - {offset_m: [-0.9, -0.3], radius_m: 0.1}
    - start_m: [-7.0, -5.0]
      goal_m: [-21.0, -5.0]
      start_heading_rad: 3.141592653589793
      start_jitter_m: 0.05
      topology: ring
      robots:                # radius_m 0.1: paper VII-D safe radius
        - {offset_m: [0.9, 0.3], radius_m: 0.1}
        - {offset_m: [0.9, -0.3], radius_m: 0.1}
        - {offset_m: [0.3, 0.3], radius_m: 0.1}
        - {offset_m: [0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.3, 0.3], radius_m: 0.1}
        - {offset_m: [-0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.9, 0.3], radius_m: 0.1}
        - {offset_m: [-0.9, -0.3], radius_m: 0.1}
    - start_m: [-21.0, -3.0]
      goal_m: [-7.0, -3.0]
      start_heading_rad: 0.0
      start_jitter_m: 0.05
      topology: ring
      robots:                # radius_m 0.1: paper VII-D safe radius
        - {offset_m: [0.9, 0.3], radius_m: 0.1}
        - {offset_m: [0.9, -0.3], radius_m: 0.1}
        - {offset_m: [0.3, 0.3], radius_m: 0.1}
        - {offset_m: [0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.3, 0.3], radius_m: 0.1}
        - {offset_m: [-0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.9, 0.3], radius_m: 0.1}
        - {offset_m: [-0.9, -0.3], radius_m: 0.1}
    - start_m: [-7.0, -1.0]
      goal_m: [-21.0, -1.0]
      start_heading_rad: 3.141592653589793
      start_jitter_m: 0.05
      topology: ring
      robots:                # radius_m 0.1: paper VII-D safe radius
        - {offset_m: [0.9, 0.3], radius_m: 0.1}
        - {offset_m: [0.9, -0.3], radius_m: 0.1}
        - {offset_m: [0.3, 0.3], radius_m: 0.1}
        - {offset_m: [0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.3, 0.3], radius_m: 0.1}
        - {offset_m: [-0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.9, 0.3], radius_m: 0.1}
        - {offset_m: [-0.9, -0.3], radius_m: 0.1}
    - start_m: [-21.0, 1.0]
      goal_m: [-7.0, 1.0]
      start_heading_rad: 0.0
      start_jitter_m: 0.05
      topology: ring
      robots:                # radius_m 0.1: paper VII-D safe radius
        - {offset_m: [0.9, 0.3], radius_m: 0.1}
        - {offset_m: [0.9, -0.3], radius_m: 0.1}
        - {offset_m: [0.3, 0.3], radius_m: 0.1}
        - {offset_m: [0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.3, 0.3], radius_m: 0.1}
        - {offset_m: [-0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.9, 0.3], radius_m: 0.1}
        - {offset_m: [-0.9, -0.3], radius_m: 0.1}
    - start_m: [-7.0, 3.0]
      goal_m: [-21.0, 3.0]
      start_heading_rad: 3.141592653589793
      start_jitter_m: 0.05
      topology: ring
      robots:                # radius_m 0.1: paper VII-D safe radius
        - {offset_m: [0.9, 0.3], radius_m: 0.1}
        - {offset_m: [0.9, -0.3], radius_m: 0.1}
        - {offset_m: [0.3, 0.3], radius_m: 0.1}
        - {offset_m: [0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.3, 0.3], radius_m: 0.1}
        - {offset_m: [-0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.9, 0.3], radius_m: 0.1}
        - {offset_m: [-0.9, -0.3], radius_m: 0.1}
    - start_m: [-21.0, 5.0]
      goal_m: [-7.0, 5.0]
      start_heading_rad: 0.0
      start_jitter_m: 0.05
      topology: ring
      robots:                # radius_m 0.1: paper VII-D safe radius
        - {offset_m: [0.9, 0.3], radius_m: 0.1}
        - {offset_m: [0.9, -0.3], radius_m: 0.1}
        - {offset_m: [0.3, 0.3], radius_m: 0.1}
        - {offset_m: [0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.3, 0.3], radius_m: 0.1}
        - {offset_m: [-0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.9, 0.3], radius_m: 0.1}
        - {offset_m: [-0.9, -0.3], radius_m: 0.1}
    - start_m: [-7.0, 7.0]
      goal_m: [-21.0, 7.0]
      start_heading_rad: 3.141592653589793
      start_jitter_m: 0.05
      topology: ring
      robots:                # radius_m 0.1: paper VII-D safe radius
        - {offset_m: [0.9, 0.3], radius_m: 0.1}
        - {offset_m: [0.9, -0.3], radius_m: 0.1}
        - {offset_m: [0.3, 0.3], radius_m: 0.1}
        - {offset_m: [0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.3, 0.3], radius_m: 0.1}
        - {offset_m: [-0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.9, 0.3], radius_m: 0.1}
        - {offset_m: [-0.9, -0.3], radius_m: 0.1}
    - start_m: [-21.0, 9.0]
      goal_m: [-7.0, 9.0]
      start_heading_rad: 0.0
      start_jitter_m: 0.05
      topology: ring
      robots:                # radius_m 0.1: paper VII-D safe radius
        - {offset_m: [0.9, 0.3], radius_m: 0.1}
        - {offset_m: [0.9, -0.3], radius_m: 0.1}
        - {offset_m: [0.3, 0.3], radius_m: 0.1}
        - {offset_m: [0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.3, 0.3], radius_m: 0.1}
        - {offset_m: [-0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.9, 0.3], radius_m: 0.1}
        - {offset_m: [-0.9, -0.3], radius_m: 0.1}
    - start_m: [-7.0, 11.0]
      goal_m: [-21.0, 11.0]
      start_heading_rad: 3.141592653589793
      start_jitter_m: 0.05
      topology: ring
      robots:                # radius_m 0.1: paper VII-D safe radius
        - {offset_m: [0.9, 0.3], radius_m: 0.1}
        - {offset_m: [0.9, -0.3], radius_m: 0.1}
        - {offset_m: [0.3, 0.3], radius_m: 0.1}
        - {offset_m: [0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.3, 0.3], radius_m: 0.1}
        - {offset_m: [-0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.9, 0.3], radius_m: 0.1}
        - {offset_m: [-0.9, -0.3], radius_m: 0.1}
    - start_m: [-21.0, 13.0]
      goal_m: [-7.0, 13.0]
      start_heading_rad: 0.0
      start_jitter_m: 0.05
      topology: ring
      robots:                # radius_m 0.1: paper VII-D safe radius
        - {offset_m: [0.9, 0.3], radius_m: 0.1}
        - {offset_m: [0.9, -0.3], radius_m: 0.1}
        - {offset_m: [0.3, 0.3], radius_m: 0.1}
        - {offset_m: [0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.3, 0.3], radius_m: 0.1}
        - {offset_m: [-0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.9, 0.3], radius_m: 0.1}
        - {offset_m: [-0.9, -0.3], radius_m: 0.1}
    - start_m: [-7.0, 15.0]
      goal_m: [-21.0, 15.0]
      start_heading_rad: 3.141592653589793
      start_jitter_m: 0.05
      topology: ring
      robots:                # radius_m 0.1: paper VII-D safe radius
        - {offset_m: [0.9, 0.3], radius_m: 0.1}
        - {offset_m: [0.9, -0.3], radius_m: 0.1}
        - {offset_m: [0.3, 0.3], radius_m: 0.1}
        - {offset_m: [0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.3, 0.3], radius_m: 0.1}
        - {offset_m: [-0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.9, 0.3], radius_m: 0.1}
        - {offset_m: [-0.9, -0.3], radius_m: 0.1}
    - start_m: [-21.0, 17.0]
      goal_m: [-7.0, 17.0]
      start_heading_rad: 0.0
      start_jitter_m: 0.05
      topology: ring
      robots:                # radius_m 0.1: paper VII-D safe radius
        - {offset_m: [0.9, 0.3], radius_m: 0.1}
        - {offset_m: [0.9, -0.3], radius_m: 0.1}
        - {offset_m: [0.3, 0.3], radius_m: 0.1}
        - {offset_m: [0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.3, 0.3], radius_m: 0.1}
        - {offset_m: [-0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.9, 0.3], radius_m: 0.1}
        - {offset_m: [-0.9, -0.3], radius_m: 0.1}
    - start_m: [-7.0, 19.0]
      goal_m: [-21.0, 19.0]
      start_heading_rad: 3.141592653589793
      start_jitter_m: 0.05
      topology: ring
      robots:                # radius_m 0.1: paper VII-D safe radius
        - {offset_m: [0.9, 0.3], radius_m: 0.1}
        - {offset_m: [0.9, -0.3], radius_m: 0.1}
        - {offset_m: [0.3, 0.3], radius_m: 0.1}
        - {offset_m: [0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.3, 0.3], radius_m: 0.1}
        - {offset_m: [-0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.9, 0.3], radius_m: 0.1}
        - {offset_m: [-0.9, -0.3], radius_m: 0.1}
    - start_m: [-21.0, 21.0]
      goal_m: [-7.0, 21.0]
      start_heading_rad: 0.0
      start_jitter_m: 0.05
      topology: ring
      robots:                # radius_m 0.1: paper VII-D safe radius
        - {offset_m: [0.9, 0.3], radius_m: 0.1}
        - {offset_m: [0.9, -0.3], radius_m: 0.1}
        - {offset_m: [0.3, 0.3], radius_m: 0.1}
        - {offset_m: [0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.3, 0.3], radius_m: 0.1}
        - {offset_m: [-0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.9, 0.3], radius_m: 0.1}
        - {offset_m: [-0.9, -0.3], radius_m: 0.1}
    - start_m: [-7.0, 23.0]
      goal_m: [-21.0, 23.0]
      start_heading_rad: 3.141592653589793
      start_jitter_m: 0.05
      topology: ring
      robots:                # radius_m 0.1: paper VII-D safe radius
        - {offset_m: [0.9, 0.3], radius_m: 0.1}
        - {offset_m: [0.9, -0.3], radius_m: 0.1}
        - {offset_m: [0.3, 0.3], radius_m: 0.1}
        - {offset_m: [0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.3, 0.3], radius_m: 0.1}
        - {offset_m: [-0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.9, 0.3], radius_m: 0.1}
        - {offset_m: [-0.9, -0.3], radius_m: 0.1}
    - start_m: [-21.0, 25.0]
      goal_m: [-7.0, 25.0]
      start_heading_rad: 0.0
      start_jitter_m: 0.05
      topology: ring
      robots:                # radius_m 0.1: paper VII-D safe radius
        - {offset_m: [0.9, 0.3], radius_m: 0.1}
        - {offset_m: [0.9, -0.3], radius_m: 0.1}
        - {offset_m: [0.3, 0.3], radius_m: 0.1}
        - {offset_m: [0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.3, 0.3], radius_m: 0.1}
        - {offset_m: [-0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.9, 0.3], radius_m: 0.1}
        - {offset_m: [-0.9, -0.3], radius_m: 0.1}
    - start_m: [-7.0, 27.0]
      goal_m: [-21.0, 27.0]
      start_heading_rad: 3.141592653589793
      start_jitter_m: 0.05
      topology: ring
      robots:                # radius_m 0.1: paper VII-D safe radius
        - {offset_m: [0.9, 0.3], radius_m: 0.1}
        - {offset_m: [0.9, -0.3], radius_m: 0.1}
        - {offset_m: [0.3, 0.3], radius_m: 0.1}
        - {offset_m: [0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.3, 0.3], radius_m: 0.1}
        - {offset_m: [-0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.9, 0.3], radius_m: 0.1}
        - {offset_m: [-0.9, -0.3], radius_m: 0.1}
    - start_m: [-21.0, 29.0]
      goal_m: [-7.0, 29.0]
      start_heading_rad: 0.0
      start_jitter_m: 0.05
      topology: ring
      robots:                # radius_m 0.1: paper VII-D safe radius
        - {offset_m: [0.9, 0.3], radius_m: 0.1}
        - {offset_m: [0.9, -0.3], radius_m: 0.1}
        - {offset_m: [0.3, 0.3], radius_m: 0.1}
        - {offset_m: [0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.3, 0.3], radius_m: 0.1}
        - {offset_m: [-0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.9, 0.3], radius_m: 0.1}
        - {offset_m: [-0.9, -0.3], radius_m: 0.1}
    - start_m: [-7.0, 31.0]
      goal_m: [-21.0, 31.0]
      start_heading_rad: 3.141592653589793
      start_jitter_m: 0.05
      topology: ring
      robots:                # radius_m 0.1: paper VII-D safe radius
        - {offset_m: [0.9, 0.3], radius_m: 0.1}
        - {offset_m: [0.9, -0.3], radius_m: 0.1}
        - {offset_m: [0.3, 0.3], radius_m: 0.1}
        - {offset_m: [0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.3, 0.3], radius_m: 0.1}
        - {offset_m: [-0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.9, 0.3], radius_m: 0.1}
        - {offset_m: [-0.9, -0.3], radius_m: 0.1}
    - start_m: [7.0, -31.0]
      goal_m: [21.0, -31.0]
      start_heading_rad: 0.0
      start_jitter_m: 0.05
      topology: ring
      robots:                # radius_m 0.1: paper VII-D safe radius
        - {offset_m: [0.9, 0.3], radius_m: 0.1}
        - {offset_m: [0.9, -0.3], radius_m: 0.1}
        - {offset_m: [0.3, 0.3], radius_m: 0.1}
        - {offset_m: [0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.3, 0.3], radius_m: 0.1}
        - {offset_m: [-0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.9, 0.3], radius_m: 0.1}
        - {offset_m: [-0.9, -0.3], radius_m: 0.1}
    - start_m: [21.0, -29.0]
      goal_m: [7.0, -29.0]
      start_heading_rad: 3.141592653589793
      start_jitter_m: 0.05
      topology: ring
      robots:                # radius_m 0.1: paper VII-D safe radius
        - {offset_m: [0.9, 0.3], radius_m: 0.1}
        - {offset_m: [0.9, -0.3], radius_m: 0.1}
        - {offset_m: [0.3, 0.3], radius_m: 0.1}
        - {offset_m: [0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.3, 0.3], radius_m: 0.1}
        - {offset_m: [-0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.9, 0.3], radius_m: 0.1}
        - {offset_m: [-0.9, -0.3], radius_m: 0.1}
    - start_m: [7.0, -27.0]
      goal_m: [21.0, -27.0]
      start_heading_rad: 0.0
      start_jitter_m: 0.05
      topology: ring
      robots:                # radius_m 0.1: paper VII-D safe radius
        - {offset_m: [0.9, 0.3], radius_m: 0.1}
        - {offset_m: [0.9, -0.3], radius_m: 0.1}
        - {offset_m: [0.3, 0.3], radius_m: 0.1}
        - {offset_m: [0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.3, 0.3], radius_m: 0.1}
        - {offset_m: [-0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.9, 0.3], radius_m: 0.1}
        - {offset_m: [-0.9, -0.3], radius_m: 0.1}
    - start_m: [21.0, -25.0]
      goal_m: [7.0, -25.0]
      start_heading_rad: 3.141592653589793
      start_jitter_m: 0.05
      topology: ring
      robots:                # radius_m 0.1: paper VII-D safe radius
        - {offset_m: [0.9, 0.3], radius_m: 0.1}
        - {offset_m: [0.9, -0.3], radius_m: 0.1}
        - {offset_m: [0.3, 0.3], radius_m: 0.1}
        - {offset_m: [0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.3, 0.3], radius_m: 0.1}
        - {offset_m: [-0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.9, 0.3], radius_m: 0.1}
        - {offset_m: [-0.9, -0.3], radius_m: 0.1}
    - start_m: [7.0, -23.0]
      goal_m: [21.0, -23.0]
      start_heading_rad: 0.0
      start_jitter_m: 0.05
      topology: ring
      robots:                # radius_m 0.1: paper VII-D safe radius
        - {offset_m: [0.9, 0.3], radius_m: 0.1}
        - {offset_m: [0.9, -0.3], radius_m: 0.1}
        - {offset_m: [0.3, 0.3], radius_m: 0.1}
        - {offset_m: [0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.3, 0.3], radius_m: 0.1}
        - {offset_m: [-0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.9, 0.3], radius_m: 0.1}
        - {offset_m: [-0.9, -0.3], radius_m: 0.1}
    - start_m: [21.0, -21.0]
      goal_m: [7.0, -21.0]
      start_heading_rad: 3.141592653589793
      start_jitter_m: 0.05
      topology: ring
      robots:                # radius_m 0.1: paper VII-D safe radius
        - {offset_m: [0.9, 0.3], radius_m: 0.1}
        - {offset_m: [0.9, -0.3], radius_m: 0.1}
        - {offset_m: [0.3, 0.3], radius_m: 0.1}
        - {offset_m: [0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.3, 0.3], radius_m: 0.1}
        - {offset_m: [-0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.9, 0.3], radius_m: 0.1}
        - {offset_m: [-0.9, -0.3], radius_m: 0.1}
    - start_m: [7.0, -19.0]
      goal_m: [21.0, -19.0]
      start_heading_rad: 0.0
      start_jitter_m: 0.05
      topology: ring
      robots:                # radius_m 0.1: paper VII-D safe radius
        - {offset_m: [0.9, 0.3], radius_m: 0.1}
        - {offset_m: [0.9, -0.3], radius_m: 0.1}
        - {offset_m: [0.3, 0.3], radius_m: 0.1}
        - {offset_m: [0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.3, 0.3], radius_m: 0.1}
        - {offset_m: [-0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.9, 0.3], radius_m: 0.1}
        - {offset_m: [-0.9, -0.3], radius_m: 0.1}
    - start_m: [21.0, -17.0]
      goal_m: [7.0, -17.0]
      start_heading_rad: 3.141592653589793
      start_jitter_m: 0.05
      topology: ring
      robots:                # radius_m 0.1: paper VII-D safe radius
        - {offset_m: [0.9, 0.3], radius_m: 0.1}
        - {offset_m: [0.9, -0.3], radius_m: 0.1}
        - {offset_m: [0.3, 0.3], radius_m: 0.1}
        - {offset_m: [0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.3, 0.3], radius_m: 0.1}
        - {offset_m: [-0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.9, 0.3], radius_m: 0.1}
        - {offset_m: [-0.9, -0.3], radius_m: 0.1}
    - start_m: [7.0, -15.0]
      goal_m: [21.0, -15.0]
      start_heading_rad: 0.0
      start_jitter_m: 0.05
      topology: ring
      robots:                # radius_m 0.1: paper VII-D safe radius
        - {offset_m: [0.9, 0.3], radius_m: 0.1}
        - {offset_m: [0.9, -0.3], radius_m: 0.1}
        - {offset_m: [0.3, 0.3], radius_m: 0.1}
        - {offset_m: [0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.3, 0.3], radius_m: 0.1}
        - {offset_m: [-0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.9, 0.3], radius_m: 0.1}
        - {offset_m: [-0.9, -0.3], radius_m: 0.1}
    - start_m: [21.0, -13.0]
      goal_m: [7.0, -13.0]
      start_heading_rad: 3.141592653589793
      start_jitter_m: 0.05
      topology: ring
      robots:                # radius_m 0.1: paper VII-D safe radius
        - {offset_m: [0.9, 0.3], radius_m: 0.1}
        - {offset_m: [0.9, -0.3], radius_m: 0.1}
        - {offset_m: [0.3, 0.3], radius_m: 0.1}
        - {offset_m: [0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.3, 0.3], radius_m: 0.1}
        - {offset_m: [-0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.9, 0.3], radius_m: 0.1}
        - {offset_m: [-0.9, -0.3], radius_m: 0.1}
    - start_m: [7.0, -11.0]
      goal_m: [21.0, -11.0]
      start_heading_rad: 0.0
      start_jitter_m: 0.05
      topology: ring
      robots:                # radius_m 0.1: paper VII-D safe radius
        - {offset_m: [0.9, 0.3], radius_m: 0.1}
        - {offset_m: [0.9, -0.3], radius_m: 0.1}
        - {offset_m: [0.3, 0.3], radius_m: 0.1}
        - {offset_m: [0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.3, 0.3], radius_m: 0.1}
        - {offset_m: [-0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.9, 0.3], radius_m: 0.1}
        - {offset_m: [-0.9, -0.3], radius_m: 0.1}
    - start_m: [21.0, -9.0]
      goal_m: [7.0, -9.0]
      start_heading_rad: 3.141592653589793
      start_jitter_m: 0.05
      topology: ring
      robots:                # radius_m 0.1: paper VII-D safe radius
        - {offset_m: [0.9, 0.3], radius_m: 0.1}
        - {offset_m: [0.9, -0.3], radius_m: 0.1}
        - {offset_m: [0.3, 0.3], radius_m: 0.1}
        - {offset_m: [0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.3, 0.3], radius_m: 0.1}
        - {offset_m: [-0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.9, 0.3], radius_m: 0.1}
        - {offset_m: [-0.9, -0.3], radius_m: 0.1}
    - start_m: [7.0, -7.0]
      goal_m: [21.0, -7.0]
      start_heading_rad: 0.0
      start_jitter_m: 0.05
      topology: ring
      robots:                # radius_m 0.1: paper VII-D safe radius
        - {offset_m: [0.9, 0.3], radius_m: 0.1}
        - {offset_m: [0.9, -0.3], radius_m: 0.1}
        - {offset_m: [0.3, 0.3], radius_m: 0.1}
        - {offset_m: [0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.3, 0.3], radius_m: 0.1}
        - {offset_m: [-0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.9, 0.3], radius_m: 0.1}
        - {offset_m: [-0.9, -0.3], radius_m: 0.1}
    - start_m: [21.0, -5.0]
      goal_m: [7.0, -5.0]
      start_heading_rad: 3.141592653589793
      start_jitter_m: 0.05
      topology: ring
      robots:                # radius_m 0.1: paper VII-D safe radius
        - {offset_m: [0.9, 0.3], radius_m: 0.1}
        - {offset_m: [0.9, -0.3], radius_m: 0.1}
        - {offset_m: [0.3, 0.3], radius_m: 0.1}
        - {offset_m: [0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.3, 0.3], radius_m: 0.1}
        - {offset_m: [-0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.9, 0.3], radius_m: 0.1}
        - {offset_m: [-0.9, -0.3], radius_m: 0.1}
    - start_m: [7.0, -3.0]
      goal_m: [21.0, -3.0]
      start_heading_rad: 0.0
      start_jitter_m: 0.05
      topology: ring
      robots:                # radius_m 0.1: paper VII-D safe radius
        - {offset_m: [0.9, 0.3], radius_m: 0.1}
        - {offset_m: [0.9, -0.3], radius_m: 0.1}
        - {offset_m: [0.3, 0.3], radius_m: 0.1}
        - {offset_m: [0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.3, 0.3], radius_m: 0.1}
        - {offset_m: [-0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.9, 0.3], radius_m: 0.1}
        - {offset_m: [-0.9, -0.3], radius_m: 0.1}
    - start_m: [21.0, -1.0]
      goal_m: [7.0, -1.0]
      start_heading_rad: 3.141592653589793
      start_jitter_m: 0.05
      topology: ring
      robots:                # radius_m 0.1: paper VII-D safe radius
        - {offset_m: [0.9, 0.3], radius_m: 0.1}
        - {offset_m: [0.9, -0.3], radius_m: 0.1}
        - {offset_m: [0.3, 0.3], radius_m: 0.1}
        - {offset_m: [0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.3, 0.3], radius_m: 0.1}
        - {offset_m: [-0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.9, 0.3], radius_m: 0.1}
        - {offset_m: [-0.9, -0.3], radius_m: 0.1}
    - start_m: [7.0, 1.0]
      goal_m: [21.0, 1.0]
      start_heading_rad: 0.0
      start_jitter_m: 0.05
      topology: ring
      robots:                # radius_m 0.1: paper VII-D safe radius
        - {offset_m: [0.9, 0.3], radius_m: 0.1}
        - {offset_m: [0.9, -0.3], radius_m: 0.1}
        - {offset_m: [0.3, 0.3], radius_m: 0.1}
        - {offset_m: [0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.3, 0.3], radius_m: 0.1}
        - {offset_m: [-0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.9, 0.3], radius_m: 0.1}
        - {offset_m: [-0.9, -0.3], radius_m: 0.1}
    - start_m: [21.0, 3.0]
      goal_m: [7.0, 3.0]
      start_heading_rad: 3.141592653589793
      start_jitter_m: 0.05
      topology: ring
      robots:                # radius_m 0.1: paper VII-D safe radius
        - {offset_m: [0.9, 0.3], radius_m: 0.1}
        - {offset_m: [0.9, -0.3], radius_m: 0.1}
        - {offset_m: [0.3, 0.3], radius_m: 0.1}
        - {offset_m: [0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.3, 0.3], radius_m: 0.1}
        - {offset_m: [-0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.9, 0.3], radius_m: 0.1}
        - {offset_m: [-0.9, -0.3], radius_m: 0.1}
    - start_m: [7.0, 5.0]
      goal_m: [21.0, 5.0]
      start_heading_rad: 0.0
      start_jitter_m: 0.05
      topology: ring
      robots:                # radius_m 0.1: paper VII-D safe radius
        - {offset_m: [0.9, 0.3], radius_m: 0.1}
        - {offset_m: [0.9, -0.3], radius_m: 0.1}
        - {offset_m: [0.3, 0.3], radius_m: 0.1}
        - {offset_m: [0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.3, 0.3], radius_m: 0.1}
        - {offset_m: [-0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.9, 0.3], radius_m: 0.1}
        - {offset_m: [-0.9, -0.3], radius_m: 0.1}
    - start_m: [21.0, 7.0]
      goal_m: [7.0, 7.0]
      start_heading_rad: 3.141592653589793
      start_jitter_m: 0.05
      topology: ring
      robots:                # radius_m 0.1: paper VII-D safe radius
        - {offset_m: [0.9, 0.3], radius_m: 0.1}
        - {offset_m: [0.9, -0.3], radius_m: 0.1}
        - {offset_m: [0.3, 0.3], radius_m: 0.1}
        - {offset_m: [0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.3, 0.3], radius_m: 0.1}
        - {offset_m: [-0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.9, 0.3], radius_m: 0.1}
        - {offset_m: [-0.9, -0.3], radius_m: 0.1}
    - start_m: [7.0, 9.0]
      goal_m: [21.0, 9.0]
      start_heading_rad: 0.0
      start_jitter_m: 0.05
      topology: ring
      robots:                # radius_m 0.1: paper VII-D safe radius
        - {offset_m: [0.9, 0.3], radius_m: 0.1}
        - {offset_m: [0.9, -0.3], radius_m: 0.1}
        - {offset_m: [0.3, 0.3], radius_m: 0.1}
        - {offset_m: [0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.3, 0.3], radius_m: 0.1}
        - {offset_m: [-0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.9, 0.3], radius_m: 0.1}
        - {offset_m: [-0.9, -0.3], radius_m: 0.1}
    - start_m: [21.0, 11.0]
      goal_m: [7.0, 11.0]
      start_heading_rad: 3.141592653589793
      start_jitter_m: 0.05
      topology: ring
      robots:                # radius_m 0.1: paper VII-D safe radius
        - {offset_m: [0.9, 0.3], radius_m: 0.1}
        - {offset_m: [0.9, -0.3], radius_m: 0.1}
        - {offset_m: [0.3, 0.3], radius_m: 0.1}
        - {offset_m: [0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.3, 0.3], radius_m: 0.1}
        - {offset_m: [-0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.9, 0.3], radius_m: 0.1}
        - {offset_m: [-0.9, -0.3], radius_m: 0.1}
    - start_m: [7.0, 13.0]
      goal_m: [21.0, 13.0]
      start_heading_rad: 0.0
      start_jitter_m: 0.05
      topology: ring
      robots:                # radius_m 0.1: paper VII-D safe radius
        - {offset_m: [0.9, 0.3], radius_m: 0.1}
        - {offset_m: [0.9, -0.3], radius_m: 0.1}
        - {offset_m: [0.3, 0.3], radius_m: 0.1}
        - {offset_m: [0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.3, 0.3], radius_m: 0.1}
        - {offset_m: [-0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.9, 0.3], radius_m: 0.1}
        - {offset_m: [-0.9, -0.3], radius_m: 0.1}
    - start_m: [21.0, 15.0]
      goal_m: [7.0, 15.0]
      start_heading_rad: 3.141592653589793
      start_jitter_m: 0.05
      topology: ring
      robots:                # radius_m 0.1: paper VII-D safe radius
        - {offset_m: [0.9, 0.3], radius_m: 0.1}
        - {offset_m: [0.9, -0.3], radius_m: 0.1}
        - {offset_m: [0.3, 0.3], radius_m: 0.1}
        - {offset_m: [0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.3, 0.3], radius_m: 0.1}
        - {offset_m: [-0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.9, 0.3], radius_m: 0.1}
        - {offset_m: [-0.9, -0.3], radius_m: 0.1}
    - start_m: [7.0, 17.0]
      goal_m: [21.0, 17.0]
      start_heading_rad: 0.0
      start_jitter_m: 0.05
      topology: ring
      robots:                # radius_m 0.1: paper VII-D safe radius
        - {offset_m: [0.9, 0.3], radius_m: 0.1}
        - {offset_m: [0.9, -0.3], radius_m: 0.1}
        - {offset_m: [0.3, 0.3], radius_m: 0.1}
        - {offset_m: [0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.3, 0.3], radius_m: 0.1}
        - {offset_m: [-0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.9, 0.3], radius_m: 0.1}
        - {offset_m: [-0.9, -0.3], radius_m: 0.1}
    - start_m: [21.0, 19.0]
      goal_m: [7.0, 19.0]
      start_heading_rad: 3.141592653589793
      start_jitter_m: 0.05
      topology: ring
      robots:                # radius_m 0.1: paper VII-D safe radius
        - {offset_m: [0.9, 0.3], radius_m: 0.1}
        - {offset_m: [0.9, -0.3], radius_m: 0.1}
        - {offset_m: [0.3, 0.3], radius_m: 0.1}
        - {offset_m: [0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.3, 0.3], radius_m: 0.1}
        - {offset_m: [-0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.9, 0.3], radius_m: 0.1}
        - {offset_m: [-0.9, -0.3], radius_m: 0.1}
    - start_m: [7.0, 21.0]
      goal_m: [21.0, 21.0]
      start_heading_rad: 0.0
      start_jitter_m: 0.05
      topology: ring
      robots:                # radius_m 0.1: paper VII-D safe radius
        - {offset_m: [0.9, 0.3], radius_m: 0.1}
        - {offset_m: [0.9, -0.3], radius_m: 0.1}
        - {offset_m: [0.3, 0.3], radius_m: 0.1}
        - {offset_m: [0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.3, 0.3], radius_m: 0.1}
        - {offset_m: [-0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.9, 0.3], radius_m: 0.1}
        - {offset_m: [-0.9, -0.3], radius_m: 0.1}
    - start_m: [21.0, 23.0]
      goal_m: [7.0, 23.0]
      start_heading_rad: 3.141592653589793
      start_jitter_m: 0.05
      topology: ring
      robots:                # radius_m 0.1: paper VII-D safe radius
        - {offset_m: [0.9, 0.3], radius_m: 0.1}
        - {offset_m: [0.9, -0.3], radius_m: 0.1}
        - {offset_m: [0.3, 0.3], radius_m: 0.1}
        - {offset_m: [0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.3, 0.3], radius_m: 0.1}
        - {offset_m: [-0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.9, 0.3], radius_m: 0.1}
        - {offset_m: [-0.9, -0.3], radius_m: 0.1}
    - start_m: [7.0, 25.0]
      goal_m: [21.0, 25.0]
      start_heading_rad: 0.0
      start_jitter_m: 0.05
      topology: ring
      robots:                # radius_m 0.1: paper VII-D safe radius
        - {offset_m: [0.9, 0.3], radius_m: 0.1}
        - {offset_m: [0.9, -0.3], radius_m: 0.1}
        - {offset_m: [0.3, 0.3], radius_m: 0.1}
        - {offset_m: [0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.3, 0.3], radius_m: 0.1}
        - {offset_m: [-0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.9, 0.3], radius_m: 0.1}
        - {offset_m: [-0.9, -0.3], radius_m: 0.1}
    - start_m: [21.0, 27.0]
      goal_m: [7.0, 27.0]
      start_heading_rad: 3.141592653589793
      start_jitter_m: 0.05
      topology: ring
      robots:                # radius_m 0.1: paper VII-D safe radius
        - {offset_m: [0.9, 0.3], radius_m: 0.1}
        - {offset_m: [0.9, -0.3], radius_m: 0.1}
        - {offset_m: [0.3, 0.3], radius_m: 0.1}
        - {offset_m: [0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.3, 0.3], radius_m: 0.1}
        - {offset_m: [-0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.9, 0.3], radius_m: 0.1}
        - {offset_m: [-0.9, -0.3], radius_m: 0.1}
    - start_m: [7.0, 29.0]
      goal_m: [21.0, 29.0]
      start_heading_rad: 0.0
      start_jitter_m: 0.05
      topology: ring
      robots:                # radius_m 0.1: paper VII-D safe radius
        - {offset_m: [0.9, 0.3], radius_m: 0.1}
        - {offset_m: [0.9, -0.3], radius_m: 0.1}
        - {offset_m: [0.3, 0.3], radius_m: 0.1}
        - {offset_m: [0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.3, 0.3], radius_m: 0.1}
        - {offset_m: [-0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.9, 0.3], radius_m: 0.1}
        - {offset_m: [-0.9, -0.3], radius_m: 0.1}
    - start_m: [21.0, 31.0]
      goal_m: [7.0, 31.0]
      start_heading_rad: 3.141592653589793
      start_jitter_m: 0.05
      topology: ring
      robots:                # radius_m 0.1: paper VII-D safe radius
        - {offset_m: [0.9, 0.3], radius_m: 0.1}
        - {offset_m: [0.9, -0.3], radius_m: 0.1}
        - {offset_m: [0.3, 0.3], radius_m: 0.1}
        - {offset_m: [0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.3, 0.3], radius_m: 0.1}
        - {offset_m: [-0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.9, 0.3], radius_m: 0.1}
        - {offset_m: [-0.9, -0.3], radius_m: 0.1}
    - start_m: [35.0, -31.0]
      goal_m: [49.0, -31.0]
      start_heading_rad: 0.0
      start_jitter_m: 0.05
      topology: ring
      robots:                # radius_m 0.1: paper VII-D safe radius
        - {offset_m: [0.9, 0.3], radius_m: 0.1}
        - {offset_m: [0.9, -0.3], radius_m: 0.1}
        - {offset_m: [0.3, 0.3], radius_m: 0.1}
        - {offset_m: [0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.3, 0.3], radius_m: 0.1}
        - {offset_m: [-0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.9, 0.3], radius_m: 0.1}
        - {offset_m: [-0.9, -0.3], radius_m: 0.1}
    - start_m: [49.0, -29.0]
      goal_m: [35.0, -29.0]
      start_heading_rad: 3.141592653589793
      start_jitter_m: 0.05
      topology: ring
      robots:                # radius_m 0.1: paper VII-D safe radius
        - {offset_m: [0.9, 0.3], radius_m: 0.1}
        - {offset_m: [0.9, -0.3], radius_m: 0.1}
        - {offset_m: [0.3, 0.3], radius_m: 0.1}
        - {offset_m: [0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.3, 0.3], radius_m: 0.1}
        - {offset_m: [-0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.9, 0.3], radius_m: 0.1}
        - {offset_m: [-0.9, -0.3], radius_m: 0.1}
    - start_m: [35.0, -27.0]
      goal_m: [49.0, -27.0]
      start_heading_rad: 0.0
      start_jitter_m: 0.05
      topology: ring
      robots:                # radius_m 0.1: paper VII-D safe radius
        - {offset_m: [0.9, 0.3], radius_m: 0.1}
        - {offset_m: [0.9, -0.3], radius_m: 0.1}
        - {offset_m: [0.3, 0.3], radius_m: 0.1}
        - {offset_m: [0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.3, 0.3], radius_m: 0.1}
        - {offset_m: [-0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.9, 0.3], radius_m: 0.1}
        - {offset_m: [-0.9, -0.3], radius_m: 0.1}
    - start_m: [49.0, -25.0]
      goal_m: [35.0, -25.0]
      start_heading_rad: 3.141592653589793
      start_jitter_m: 0.05
      topology: ring
      robots:                # radius_m 0.1: paper VII-D safe radius
        - {offset_m: [0.9, 0.3], radius_m: 0.1}
        - {offset_m: [0.9, -0.3], radius_m: 0.1}
        - {offset_m: [0.3, 0.3], radius_m: 0.1}
        - {offset_m: [0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.3, 0.3], radius_m: 0.1}
        - {offset_m: [-0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.9, 0.3], radius_m: 0.1}
        - {offset_m: [-0.9, -0.3], radius_m: 0.1}
    - start_m: [35.0, -23.0]
      goal_m: [49.0, -23.0]
      start_heading_rad: 0.0
      start_jitter_m: 0.05
      topology: ring
      robots:                # radius_m 0.1: paper VII-D safe radius
        - {offset_m: [0.9, 0.3], radius_m: 0.1}
        - {offset_m: [0.9, -0.3], radius_m: 0.1}
        - {offset_m: [0.3, 0.3], radius_m: 0.1}
        - {offset_m: [0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.3, 0.3], radius_m: 0.1}
        - {offset_m: [-0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.9, 0.3], radius_m: 0.1}
        - {offset_m: [-0.9, -0.3], radius_m: 0.1}
    - start_m: [49.0, -21.0]
      goal_m: [35.0, -21.0]
      start_heading_rad: 3.141592653589793
      start_jitter_m: 0.05
      topology: ring
      robots:                # radius_m 0.1: paper VII-D safe radius
        - {offset_m: [0.9, 0.3], radius_m: 0.1}
        - {offset_m: [0.9, -0.3], radius_m: 0.1}
        - {offset_m: [0.3, 0.3], radius_m: 0.1}
        - {offset_m: [0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.3, 0.3], radius_m: 0.1}
        - {offset_m: [-0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.9, 0.3], radius_m: 0.1}
        - {offset_m: [-0.9, -0.3], radius_m: 0.1}
    - start_m: [35.0, -19.0]
      goal_m: [49.0, -19.0]
      start_heading_rad: 0.0
      start_jitter_m: 0.05
      topology: ring
      robots:                # radius_m 0.1: paper VII-D safe radius
        - {offset_m: [0.9, 0.3], radius_m: 0.1}
        - {offset_m: [0.9, -0.3], radius_m: 0.1}
        - {offset_m: [0.3, 0.3], radius_m: 0.1}
        - {offset_m: [0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.3, 0.3], radius_m: 0.1}
        - {offset_m: [-0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.9, 0.3], radius_m: 0.1}
        - {offset_m: [-0.9, -0.3], radius_m: 0.1}
    - start_m: [49.0, -17.0]
      goal_m: [35.0, -17.0]
      start_heading_rad: 3.141592653589793
      start_jitter_m: 0.05
      topology: ring
      robots:                # radius_m 0.1: paper VII-D safe radius
        - {offset_m: [0.9, 0.3], radius_m: 0.1}
        - {offset_m: [0.9, -0.3], radius_m: 0.1}
        - {offset_m: [0.3, 0.3], radius_m: 0.1}
        - {offset_m: [0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.3, 0.3], radius_m: 0.1}
        - {offset_m: [-0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.9, 0.3], radius_m: 0.1}
        - {offset_m: [-0.9, -0.3], radius_m: 0.1}
    - start_m: [35.0, -15.0]
      goal_m: [49.0, -15.0]
      start_heading_rad: 0.0
      start_jitter_m: 0.05
      topology: ring
      robots:                # radius_m 0.1: paper VII-D safe radius
        - {offset_m: [0.9, 0.3], radius_m: 0.1}
        - {offset_m: [0.9, -0.3], radius_m: 0.1}
        - {offset_m: [0.3, 0.3], radius_m: 0.1}
        - {offset_m: [0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.3, 0.3], radius_m: 0.1}
        - {offset_m: [-0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.9, 0.3], radius_m: 0.1}
        - {offset_m: [-0.9, -0.3], radius_m: 0.1}
    - start_m: [49.0, -13.0]
      goal_m: [35.0, -13.0]
      start_heading_rad: 3.141592653589793
      start_jitter_m: 0.05
      topology: ring
      robots:                # radius_m 0.1: paper VII-D safe radius
        - {offset_m: [0.9, 0.3], radius_m: 0.1}
        - {offset_m: [0.9, -0.3], radius_m: 0.1}
        - {offset_m: [0.3, 0.3], radius_m: 0.1}
        - {offset_m: [0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.3, 0.3], radius_m: 0.1}
        - {offset_m: [-0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.9, 0.3], radius_m: 0.1}
        - {offset_m: [-0.9, -0.3], radius_m: 0.1}
    - start_m: [35.0, -11.0]
      goal_m: [49.0, -11.0]
      start_heading_rad: 0.0
      start_jitter_m: 0.05
      topology: ring
      robots:                # radius_m 0.1: paper VII-D safe radius
        - {offset_m: [0.9, 0.3], radius_m: 0.1}
        - {offset_m: [0.9, -0.3], radius_m: 0.1}
        - {offset_m: [0.3, 0.3], radius_m: 0.1}
        - {offset_m: [0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.3, 0.3], radius_m: 0.1}
        - {offset_m: [-0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.9, 0.3], radius_m: 0.1}
        - {offset_m: [-0.9, -0.3], radius_m: 0.1}
    - start_m: [49.0, -9.0]
      goal_m: [35.0, -9.0]
      start_heading_rad: 3.141592653589793
      start_jitter_m: 0.05
      topology: ring
      robots:                # radius_m 0.1: paper VII-D safe radius
        - {offset_m: [0.9, 0.3], radius_m: 0.1}
        - {offset_m: [0.9, -0.3], radius_m: 0.1}
        - {offset_m: [0.3, 0.3], radius_m: 0.1}
        - {offset_m: [0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.3, 0.3], radius_m: 0.1}
        - {offset_m: [-0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.9, 0.3], radius_m: 0.1}
        - {offset_m: [-0.9, -0.3], radius_m: 0.1}
    - start_m: [35.0, -7.0]
      goal_m: [49.0, -7.0]
      start_heading_rad: 0.0
      start_jitter_m: 0.05
      topology: ring
      robots:                # radius_m 0.1: paper VII-D safe radius
        - {offset_m: [0.9, 0.3], radius_m: 0.1}
        - {offset_m: [0.9, -0.3], radius_m: 0.1}
        - {offset_m: [0.3, 0.3], radius_m: 0.1}
        - {offset_m: [0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.3, 0.3], radius_m: 0.1}
        - {offset_m: [-0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.9, 0.3], radius_m: 0.1}
        - {offset_m: [-0.9, -0.3], radius_m: 0.1}
    - start_m: [49.0, -5.0]
      goal_m: [35.0, -5.0]
      start_heading_rad: 3.141592653589793
      start_jitter_m: 0.05
      topology: ring
      robots:                # radius_m 0.1: paper VII-D safe radius
        - {offset_m: [0.9, 0.3], radius_m: 0.1}
        - {offset_m: [0.9, -0.3], radius_m: 0.1}
        - {offset_m: [0.3, 0.3], radius_m: 0.1}
        - {offset_m: [0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.3, 0.3], radius_m: 0.1}
        - {offset_m: [-0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.9, 0.3], radius_m: 0.1}
        - {offset_m: [-0.9, -0.3], radius_m: 0.1}
    - start_m: [35.0, -3.0]
      goal_m: [49.0, -3.0]
      start_heading_rad: 0.0
      start_jitter_m: 0.05
      topology: ring
      robots:                # radius_m 0.1: paper VII-D safe radius
        - {offset_m: [0.9, 0.3], radius_m: 0.1}
        - {offset_m: [0.9, -0.3], radius_m: 0.1}
        - {offset_m: [0.3, 0.3], radius_m: 0.1}
        - {offset_m: [0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.3, 0.3], radius_m: 0.1}
        - {offset_m: [-0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.9, 0.3], radius_m: 0.1}
        - {offset_m: [-0.9, -0.3], radius_m: 0.1}
    - start_m: [49.0, -1.0]
      goal_m: [35.0, -1.0]
      start_heading_rad: 3.141592653589793
      start_jitter_m: 0.05
      topology: ring
      robots:                # radius_m 0.1: paper VII-D safe radius
        - {offset_m: [0.9, 0.3], radius_m: 0.1}
        - {offset_m: [0.9, -0.3], radius_m: 0.1}
        - {offset_m: [0.3, 0.3], radius_m: 0.1}
        - {offset_m: [0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.3, 0.3], radius_m: 0.1}
        - {offset_m: [-0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.9, 0.3], radius_m: 0.1}
        - {offset_m: [-0.9, -0.3], radius_m: 0.1}
    - start_m: [35.0, 1.0]
      goal_m: [49.0, 1.0]
      start_heading_rad: 0.0
      start_jitter_m: 0.05
      topology: ring
      robots:                # radius_m 0.1: paper VII-D safe radius
        - {offset_m: [0.9, 0.3], radius_m: 0.1}
        - {offset_m: [0.9, -0.3], radius_m: 0.1}
        - {offset_m: [0.3, 0.3], radius_m: 0.1}
        - {offset_m: [0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.3, 0.3], radius_m: 0.1}
        - {offset_m: [-0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.9, 0.3], radius_m: 0.1}
        - {offset_m: [-0.9, -0.3], radius_m: 0.1}
    - start_m: [49.0, 3.0]
      goal_m: [35.0, 3.0]
      start_heading_rad: 3.141592653589793
      start_jitter_m: 0.05
      topology: ring
      robots:                # radius_m 0.1: paper VII-D safe radius
        - {offset_m: [0.9, 0.3], radius_m: 0.1}
        - {offset_m: [0.9, -0.3], radius_m: 0.1}
        - {offset_m: [0.3, 0.3], radius_m: 0.1}
        - {offset_m: [0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.3, 0.3], radius_m: 0.1}
        - {offset_m: [-0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.9, 0.3], radius_m: 0.1}
        - {offset_m: [-0.9, -0.3], radius_m: 0.1}
    - start_m: [35.0, 5.0]
      goal_m: [49.0, 5.0]
      start_heading_rad: 0.0
      start_jitter_m: 0.05
      topology: ring
      robots:                # radius_m 0.1: paper VII-D safe radius
        - {offset_m: [0.9, 0.3], radius_m: 0.1}
        - {offset_m: [0.9, -0.3], radius_m: 0.1}
        - {offset_m: [0.3, 0.3], radius_m: 0.1}
        - {offset_m: [0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.3, 0.3], radius_m: 0.1}
        - {offset_m: [-0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.9, 0.3], radius_m: 0.1}
        - {offset_m: [-0.9, -0.3], radius_m: 0.1}
    - start_m: [49.0, 7.0]
      goal_m: [35.0, 7.0]
      start_heading_rad: 3.141592653589793
      start_jitter_m: 0.05
      topology: ring
      robots:                # radius_m 0.1: paper VII-D safe radius
        - {offset_m: [0.9, 0.3], radius_m: 0.1}
        - {offset_m: [0.9, -0.3], radius_m: 0.1}
        - {offset_m: [0.3, 0.3], radius_m: 0.1}
        - {offset_m: [0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.3, 0.3], radius_m: 0.1}
        - {offset_m: [-0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.9, 0.3], radius_m: 0.1}
        - {offset_m: [-0.9, -0.3], radius_m: 0.1}
    - start_m: [35.0, 9.0]
      goal_m: [49.0, 9.0]
      start_heading_rad: 0.0
      start_jitter_m: 0.05
      topology: ring
      robots:                # radius_m 0.1: paper VII-D safe radius
        - {offset_m: [0.9, 0.3], radius_m: 0.1}
        - {offset_m: [0.9, -0.3], radius_m: 0.1}
        - {offset_m: [0.3, 0.3], radius_m: 0.1}
        - {offset_m: [0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.3, 0.3], radius_m: 0.1}
        - {offset_m: [-0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.9, 0.3], radius_m: 0.1}
        - {offset_m: [-0.9, -0.3], radius_m: 0.1}
    - start_m: [49.0, 11.0]
      goal_m: [35.0, 11.0]
      start_heading_rad: 3.141592653589793
      start_jitter_m: 0.05
      topology: ring
      robots:                # radius_m 0.1: paper VII-D safe radius
        - {offset_m: [0.9, 0.3], radius_m: 0.1}
        - {offset_m: [0.9, -0.3], radius_m: 0.1}
        - {offset_m: [0.3, 0.3], radius_m: 0.1}
        - {offset_m: [0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.3, 0.3], radius_m: 0.1}
        - {offset_m: [-0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.9, 0.3], radius_m: 0.1}
        - {offset_m: [-0.9, -0.3], radius_m: 0.1}
    - start_m: [35.0, 13.0]
      goal_m: [49.0, 13.0]
      start_heading_rad: 0.0
      start_jitter_m: 0.05
      topology: ring
      robots:                # radius_m 0.1: paper VII-D safe radius
        - {offset_m: [0.9, 0.3], radius_m: 0.1}
        - {offset_m: [0.9, -0.3], radius_m: 0.1}
        - {offset_m: [0.3, 0.3], radius_m: 0.1}
        - {offset_m: [0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.3, 0.3], radius_m: 0.1}
        - {offset_m: [-0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.9, 0.3], radius_m: 0.1}
        - {offset_m: [-0.9, -0.3], radius_m: 0.1}
    - start_m: [49.0, 15.0]
      goal_m: [35.0, 15.0]
      start_heading_rad: 3.141592653589793
      start_jitter_m: 0.05
      topology: ring
      robots:                # radius_m 0.1: paper VII-D safe radius
        - {offset_m: [0.9, 0.3], radius_m: 0.1}
        - {offset_m: [0.9, -0.3], radius_m: 0.1}
        - {offset_m: [0.3, 0.3], radius_m: 0.1}
        - {offset_m: [0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.3, 0.3], radius_m: 0.1}
        - {offset_m: [-0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.9, 0.3], radius_m: 0.1}
        - {offset_m: [-0.9, -0.3], radius_m: 0.1}
    - start_m: [35.0, 17.0]
      goal_m: [49.0, 17.0]
      start_heading_rad: 0.0
      start_jitter_m: 0.05
      topology: ring
      robots:                # radius_m 0.1: paper VII-D safe radius
        - {offset_m: [0.9, 0.3], radius_m: 0.1}
        - {offset_m: [0.9, -0.3], radius_m: 0.1}
        - {offset_m: [0.3, 0.3], radius_m: 0.1}
        - {offset_m: [0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.3, 0.3], radius_m: 0.1}
        - {offset_m: [-0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.9, 0.3], radius_m: 0.1}
        - {offset_m: [-0.9, -0.3], radius_m: 0.1}
    - start_m: [49.0, 19.0]
      goal_m: [35.0, 19.0]
      start_heading_rad: 3.141592653589793
      start_jitter_m: 0.05
      topology: ring
      robots:                # radius_m 0.1: paper VII-D safe radius
        - {offset_m: [0.9, 0.3], radius_m: 0.1}
        - {offset_m: [0.9, -0.3], radius_m: 0.1}
        - {offset_m: [0.3, 0.3], radius_m: 0.1}
        - {offset_m: [0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.3, 0.3], radius_m: 0.1}
        - {offset_m: [-0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.9, 0.3], radius_m: 0.1}
        - {offset_m: [-0.9, -0.3], radius_m: 0.1}
    - start_m: [35.0, 21.0]
      goal_m: [49.0, 21.0]
      start_heading_rad: 0.0
      start_jitter_m: 0.05
      topology: ring
      robots:                # radius_m 0.1: paper VII-D safe radius
        - {offset_m: [0.9, 0.3], radius_m: 0.1}
        - {offset_m: [0.9, -0.3], radius_m: 0.1}
        - {offset_m: [0.3, 0.3], radius_m: 0.1}
        - {offset_m: [0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.3, 0.3], radius_m: 0.1}
        - {offset_m: [-0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.9, 0.3], radius_m: 0.1}
        - {offset_m: [-0.9, -0.3], radius_m: 0.1}
    - start_m: [49.0, 23.0]
      goal_m: [35.0, 23.0]
      start_heading_rad: 3.141592653589793
      start_jitter_m: 0.05
      topology: ring
      robots:                # radius_m 0.1: paper VII-D safe radius
        - {offset_m: [0.9, 0.3], radius_m: 0.1}
        - {offset_m: [0.9, -0.3], radius_m: 0.1}
        - {offset_m: [0.3, 0.3], radius_m: 0.1}
        - {offset_m: [0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.3, 0.3], radius_m: 0.1}
        - {offset_m: [-0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.9, 0.3], radius_m: 0.1}
        - {offset_m: [-0.9, -0.3], radius_m: 0.1}
    - start_m: [35.0, 25.0]
      goal_m: [49.0, 25.0]
      start_heading_rad: 0.0
      start_jitter_m: 0.05
      topology: ring
      robots:                # radius_m 0.1: paper VII-D safe radius
        - {offset_m: [0.9, 0.3], radius_m: 0.1}
        - {offset_m: [0.9, -0.3], radius_m: 0.1}
        - {offset_m: [0.3, 0.3], radius_m: 0.1}
        - {offset_m: [0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.3, 0.3], radius_m: 0.1}
        - {offset_m: [-0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.9, 0.3], radius_m: 0.1}
        - {offset_m: [-0.9, -0.3], radius_m: 0.1}
    - start_m: [49.0, 27.0]
      goal_m: [35.0, 27.0]
      start_heading_rad: 3.141592653589793
      start_jitter_m: 0.05
      topology: ring
      robots:                # radius_m 0.1: paper VII-D safe radius
        - {offset_m: [0.9, 0.3], radius_m: 0.1}
        - {offset_m: [0.9, -0.3], radius_m: 0.1}
        - {offset_m: [0.3, 0.3], radius_m: 0.1}
        - {offset_m: [0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.3, 0.3], radius_m: 0.1}
        - {offset_m: [-0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.9, 0.3], radius_m: 0.1}
        - {offset_m: [-0.9, -0.3], radius_m: 0.1}
    - start_m: [35.0, 29.0]
      goal_m: [49.0, 29.0]
      start_heading_rad: 0.0
      start_jitter_m: 0.05
      topology: ring
      robots:                # radius_m 0.1: paper VII-D safe radius
        - {offset_m: [0.9, 0.3], radius_m: 0.1}
        - {offset_m: [0.9, -0.3], radius_m: 0.1}
        - {offset_m: [0.3, 0.3], radius_m: 0.1}
        - {offset_m: [0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.3, 0.3], radius_m: 0.1}
        - {offset_m: [-0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.9, 0.3], radius_m: 0.1}
        - {offset_m: [-0.9, -0.3], radius_m: 0.1}
    - start_m: [49.0, 31.0]
      goal_m: [35.0, 31.0]
      start_heading_rad: 3.141592653589793
      start_jitter_m: 0.05
      topology: ring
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
    count: 128
    radius_m: 0.1            # paper VII-D: safe radius 0.1
    speed_mps: 0.4
    spawn_distance_m: 59.5   # chosen: outside every formation start and goal, inside the walls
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
  robots_per_process: 128   # chosen: 8 agent processes, 13 participants
