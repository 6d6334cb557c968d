# Paper Fig. 7 (top): robots 0-3 keep a formation and drive to their goals while robots 4-7, dynamic
# obstacles, drive straight at them from the opposite direction.
# Numbers from the paper say "# paper VII-D". The paper gives no arena, speeds, formation shape or
# gains; those were chosen once (reasons in the comments below) and are identical in
# formation_opposite.yaml, formation_side.yaml and formation_spread.yaml.
scenario:
  name: formation_opposite
  dt_s: 0.2                  # paper VII-D: every time step is 0.2 s
  max_steps: 500             # paper VII-D: at most 500 steps per episode
  arena: {width_m: 10.0, height_m: 10.0, walls: true}   # chosen
  goal_tolerance_m: 0.05     # chosen: half a robot radius
  near_miss_margin_m: 0.1    # chosen: one robot radius
  unicycle:
    v_max_mps: 0.5           # chosen
    max_turn_rad: 0.6283185307179586   # paper VII-D: max turn 0.2*pi rad per 0.2 s step
  consensus: {alpha: 0.5, beta: 0.5, gamma: 1.0, normalize_by_degree: true}   # chosen (Eq. 13)
  reward: {goal: 1.0, collision: -0.25, step: -0.01}   # paper Eq. 16
  formations:
    - start_m: [-3.5, 0.0]   # chosen: 7 m from start to goal through the arena centre
      goal_m: [3.5, 0.0]
      start_heading_rad: 0.0
      start_jitter_m: 0.05
      topology: complete     # paper VII-D: "any directed graph"; complete chosen
      robots:                # chosen: a 0.6 m square; safe radius 0.1 (paper VII-D)
        - {offset_m: [0.3, 0.3], radius_m: 0.1}
        - {offset_m: [0.3, -0.3], radius_m: 0.1}
        - {offset_m: [-0.3, 0.3], radius_m: 0.1}
        - {offset_m: [-0.3, -0.3], radius_m: 0.1}
  obstacles:
    pattern: opposite        # paper Fig. 7 top
    count: 4                 # paper VII-D: robots 4-7 are dynamic obstacles
    radius_m: 0.1            # paper VII-D: safe radius 0.1
    speed_mps: 0.4           # chosen
    spawn_distance_m: 3.5    # chosen: start on the far side, at the formation's goal line
    lateral_spread_m: 1.0    # chosen: lanes over [-1, 1] m, across the formation's 0.6 m width
    jitter_m: 0.2            # chosen
    speed_jitter: 0.2        # chosen: speeds 0.32-0.48 m/s
    start_delay_s: 0.0
run:
  episodes: 5
  seed: 1
  policy: bnl-ids
runtime:
  mode: lockstep
  tick_hz: 50
  command_timeout_ms: 500
  neighbour_timeout_ms: 200
  discovery_timeout_s: 120
  domain_id: auto
learning:
  hidden_sizes: [8, 8]
  atoms: 11
  observation_bodies: 1
  batch_size: 16
  learning_starts: 20
  replay_capacity: 100
  refit_samples: 100
  publish_every_episodes: 1
  checkpoint_every_episodes: 2
