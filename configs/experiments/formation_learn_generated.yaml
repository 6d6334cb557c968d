# Issue 20's randomised training scenes, for the next retraining (not yet used by
# tools/train_formation_policy.sh, which reproduces the shipped recipe): stage 1's config
# (formation_learn.yaml: its learning section unchanged) with each episode's obstacles drawn
# by the scenario generator (scenario.generator, core/formation/scenario.hpp): the pattern from the
# three Fig. 7 ones, random crossings and static obstacles on the route, 2-8 moving obstacles of
# the 8 bodies (the others parked outside the arena), nominal speed 0.2-0.7 m/s. One obstacles
# block serves every pattern, so spread starts at once from the origin (the Fig. 7 spread config
# waits 4 s and drives 4.5 m out). Never uses configs/scenarios/unseen/ (tests/learner/
# unseen_suite_test.cpp checks the training script and what it reads).
scenario:
  name: formation_generated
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
  obstacles:                 # the bodies and the geometry every generated pattern shares
    pattern: random_crossing # (the pattern is drawn per episode by the generator)
    count: 8                 # bodies: the generator's max_obstacles
    radius_m: 0.1            # paper VII-D: safe radius 0.1
    speed_mps: 0.4           # (drawn per episode by the generator)
    spawn_distance_m: 3.5    # as the Fig. 7 configs
    lateral_spread_m: 1.0    # as the Fig. 7 configs
    jitter_m: 0.2
    speed_jitter: 0.2
    start_delay_s: 0.0
    spawn_clearance_m: 0.2   # no start within 0.2 m of a robot's start disc (redrawn)
  generator:
    enabled: true
    patterns: [{pattern: opposite}, {pattern: side}, {pattern: spread},
               {pattern: random_crossing}, {pattern: static}]
    min_obstacles: 2
    max_obstacles: 8
    min_speed_mps: 0.2
    max_speed_mps: 0.7
    shapes: [{shape: square}, {shape: line}, {shape: triangle}]   # variants (per run)
    min_robots: 3
    max_robots: 6
    min_spacing_m: 0.5
    max_spacing_m: 0.7
run:
  episodes: 3000
  seed: 1
  policy: bnl-ids
learning:
  mode: sync
  sharing: shared            # one model for the 4 robots (the paper: one per robot; see results)
  hidden_sizes: [128, 128]   # paper VII-D: 64 (128 learns the side pattern; see results)
  atoms: 51                  # Bellemare et al. 2017
  v_min: -2.0                # collisions (-2 plus the costs before them) clip at the bottom atom
  v_max: 2.0
  discount: 0.99
  n_step: 3
  batch_size: 64             # paper VII-D: 512 (7x the time per train step; docs/benchmarks.md)
  replay_capacity: 100000
  lr_start: 0.001            # paper VII-D: 1e-3 -> 1e-5
  lr_end: 0.0001             # paper VII-D: 1e-5 (see results)
  lr_decay_steps: 100000     # about 40 % of the optimiser steps of 3000 episodes (258 k)
  learning_starts: 1000
  train_steps_per_transition: 0.25
  publish_every_episodes: 5
  refit_samples: 10000
  collision_reward: -2.0     # Eq. 16 says -0.25: see docs/results/formation.md
  correction_cost: 0.002
  formation_cost: 0.02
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
