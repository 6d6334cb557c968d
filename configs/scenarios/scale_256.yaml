# Scaling scenario: 256 formation robots (32 formations of 8), plus 64 obstacles.
# Two columns of 16 lanes; formations drive along them in alternating directions; dynamic
# obstacles cross the arena at random. Kinematics, radii, gains and speeds are those of
# scale_64.yaml (the Fig. 7 scenarios); only the arena, lanes and obstacle count are new (chosen).
# One DDS participant per robot would pass the participant limit (core/config/run_config.hpp
# kMaxParticipants), so the robots are packed 64 per swarm-agent process (4 agent processes:
# over DDS on 2 cores 134 ticks/s against 58 with 8 per process, docs/benchmarks.md).
scenario:
  name: scale_256
  dt_s: 0.2                  # paper VII-D
  max_steps: 500             # paper VII-D
  arena: {width_m: 60.0, height_m: 60.0, walls: true}   # chosen: lanes well inside the spawn circle
  goal_tolerance_m: 0.05
  near_miss_margin_m: 0.1
  unicycle:
    v_max_mps: 0.5
    max_turn_rad: 0.6283185307179586   # paper VII-D: 0.2*pi per step
  consensus: {alpha: 0.5, beta: 0.5, gamma: 1.0, normalize_by_degree: true}
  reward: {goal: 1.0, collision: -0.25, step: -0.01}   # paper Eq. 16
  formations:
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
  obstacles:
    pattern: random_crossing
    count: 64
    radius_m: 0.1            # paper VII-D: safe radius 0.1
    speed_mps: 0.4
    spawn_distance_m: 29.5   # chosen: outside every formation start and goal, inside the walls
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
  robots_per_process: 64    # chosen: 4 agent processes, 9 participants
