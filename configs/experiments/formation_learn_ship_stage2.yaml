# The shipped formation policy's recipe, stage 2 (issue 20, session 30; models/README.md):
# formation_learn_wide_stage2.yaml with the same three changes as formation_learn_ship.yaml
# (formation cost 0.1, collision reward -3, support down to -6). Put it in place of the
# config.yaml of a formation_learn_ship.yaml run at 4000 episodes, resume in steps of 250 to
# 6000 keeping each policy checkpoint, and average those at 5000-6000 (`swarm average`;
# tools/train_formation_policy.sh does all of it).
scenario:
  name: formation_fig7_mix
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
  obstacles:                 # the shape every mix entry shares: 4 obstacles of radius 0.1
    pattern: opposite        # (the motion comes from obstacle_mix)
    count: 4                 # paper VII-D: robots 4-7 are dynamic obstacles
    radius_m: 0.1            # paper VII-D: safe radius 0.1
    speed_mps: 0.4           # chosen
    spawn_distance_m: 3.5    # chosen: start on the far side, at the formation's goal line
    lateral_spread_m: 1.0    # chosen: lanes over [-1, 1] m, across the formation's 0.6 m width
    jitter_m: 0.2            # chosen
    speed_jitter: 0.2        # chosen: speeds 0.32-0.48 m/s
    start_delay_s: 0.0
  obstacle_mix:              # each episode one of the three Fig. 7 blocks, as in formation_*.yaml
    - pattern: opposite        # paper Fig. 7 top
      count: 4                 # paper VII-D: robots 4-7 are dynamic obstacles
      radius_m: 0.1            # paper VII-D: safe radius 0.1
      speed_mps: 0.4           # chosen
      spawn_distance_m: 3.5    # chosen: start on the far side, at the formation's goal line
      lateral_spread_m: 1.0    # chosen: lanes over [-1, 1] m, across the formation's 0.6 m width
      jitter_m: 0.2            # chosen
      speed_jitter: 0.2        # chosen: speeds 0.32-0.48 m/s
      start_delay_s: 0.0
    - pattern: side            # paper Fig. 7 middle
      count: 4                 # paper VII-D: robots 4-7 are dynamic obstacles
      radius_m: 0.1            # paper VII-D: safe radius 0.1
      speed_mps: 0.4           # chosen
      spawn_distance_m: 3.5    # chosen: start 3.5 m to the side of the path
      lateral_spread_m: 1.0    # chosen: crossing lanes at x in [-1, 1] m, near mid-route
      jitter_m: 0.2            # chosen
      speed_jitter: 0.2        # chosen: speeds 0.32-0.48 m/s
      start_delay_s: 0.0
    - pattern: spread          # paper Fig. 7 bottom
      count: 4                 # paper VII-D: robots 4-7 are dynamic obstacles
      radius_m: 0.1            # paper VII-D: safe radius 0.1
      speed_mps: 0.4           # chosen
      spawn_distance_m: 4.5    # chosen: drive 4.5 m out, past the goals (x <= 3.8 m)
      lateral_spread_m: 1.0    # unused by spread
      jitter_m: 0.2            # chosen
      speed_jitter: 0.2        # chosen: speeds 0.32-0.48 m/s
      start_delay_s: 4.0      # chosen: start spreading as the formation approaches
    - pattern: spread          # listed twice: spread is the hardest pattern (results)
      count: 4                 # paper VII-D: robots 4-7 are dynamic obstacles
      radius_m: 0.1            # paper VII-D: safe radius 0.1
      speed_mps: 0.4           # chosen
      spawn_distance_m: 4.5    # chosen: drive 4.5 m out, past the goals (x <= 3.8 m)
      lateral_spread_m: 1.0    # unused by spread
      jitter_m: 0.2            # chosen
      speed_jitter: 0.2        # chosen: speeds 0.32-0.48 m/s
      start_delay_s: 4.0      # chosen: start spreading as the formation approaches
    - pattern: spread          # stage 2: spread four times of six
      count: 4                 # paper VII-D: robots 4-7 are dynamic obstacles
      radius_m: 0.1            # paper VII-D: safe radius 0.1
      speed_mps: 0.4           # chosen
      spawn_distance_m: 4.5    # chosen: drive 4.5 m out, past the goals (x <= 3.8 m)
      lateral_spread_m: 1.0    # unused by spread
      jitter_m: 0.2            # chosen
      speed_jitter: 0.2        # chosen: speeds 0.32-0.48 m/s
      start_delay_s: 4.0      # chosen: start spreading as the formation approaches
    - pattern: spread          # stage 2: spread four times of six
      count: 4                 # paper VII-D: robots 4-7 are dynamic obstacles
      radius_m: 0.1            # paper VII-D: safe radius 0.1
      speed_mps: 0.4           # chosen
      spawn_distance_m: 4.5    # chosen: drive 4.5 m out, past the goals (x <= 3.8 m)
      lateral_spread_m: 1.0    # unused by spread
      jitter_m: 0.2            # chosen
      speed_jitter: 0.2        # chosen: speeds 0.32-0.48 m/s
      start_delay_s: 4.0      # chosen: start spreading as the formation approaches
run:
  episodes: 6000           # stage 2: episodes 4000-5999
  seed: 1
  policy: bnl-ids
learning:
  mode: sync
  sharing: shared            # one model for the 4 robots (the paper: one per robot; see results)
  hidden_sizes: [128, 128]   # paper VII-D: 64 (128 learns the side pattern; see results)
  atoms: 51                  # Bellemare et al. 2017
  v_min: -6.0                # session 30: below every return at these costs
  v_max: 2.0
  discount: 0.99
  n_step: 3
  batch_size: 64             # paper VII-D: 512 (7x the time per train step; docs/benchmarks.md)
  replay_capacity: 100000
  lr_start: 0.001            # paper VII-D: 1e-3 -> 1e-5
  lr_end: 0.00001            # stage 2: the paper's 1e-5 (stage 1: 1e-4)
  lr_decay_steps: 500000     # stage 2 (stage 1: 100 000)
  learning_starts: 1000
  train_steps_per_transition: 0.25
  publish_every_episodes: 5
  refit_samples: 100000      # session 29: the whole replay
  collision_reward: -3.0     # session 30 (Eq. 16 says -0.25; formation_learn.yaml: -2)
  correction_cost: 0.002
  formation_cost: 0.1        # session 30 (formation_learn_wide*.yaml: 0.05)
  proximity_cost: 0.05       # shaping: see docs/results/formation.md
  proximity_margin_m: 0.3    # 1.5 safe radii of clearance
  checkpoint_every_episodes: 100
runtime:
  mode: lockstep
  tick_hz: 50
  command_timeout_ms: 500
  neighbour_timeout_ms: 200
  discovery_timeout_s: 120
  domain_id: auto
