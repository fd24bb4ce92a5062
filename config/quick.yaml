# A small version of config.yaml for CI: every rule, every page, coarse particles.
cases:
  solitary_rigid:            # the paper's cases at their own spacing, which the validation bars assume;
    scene: data/scenes/solitary_rigid.toml     # their sweeps at the config's dr = 0.02 m
    alone: ["numerics.dr=0.01"]
  solitary_porous:
    scene: data/scenes/solitary_porous.toml
    alone: ["numerics.dr=0.01"]
  solitary_exact: data/scenes/solitary_exact.toml
  solitary_wall: data/scenes/solitary_wall.toml
  still_tank: data/scenes/still_tank.toml
  dam_break_porous: data/scenes/dam_break_porous.toml  # 6 s at dr = 0.02 m, for the flow page
  dam_break_obstacle:        # its 0.04 m of water needs dr <= 0.01 m (four particles across)
    scene: data/scenes/dam_break_obstacle.toml
    overrides: ["numerics.dr=0.01"]
  porous_dam_break:          # the first two measured times; its 0.025 m of water needs dr = 0.005 m
    scene: data/scenes/porous_dam_break.toml
    overrides: ["numerics.dr=0.005", "numerics.t_end=0.76", "output.times=[0.35, 0.75]"]  # frames 0.02 s apart
  porous_filling:
    scene: data/scenes/porous_filling.toml
    overrides: ["numerics.dr=0.005"]
  dam_break: data/scenes/dam_break.toml
  paddle_solitary: data/scenes/paddle_solitary.toml     # the rigid case's wave made by a piston paddle
  runup: data/scenes/runup.toml
  runup_low:
    scene: data/scenes/runup.toml
    overrides: ["initial.amplitude=0.004", "initial.crest_x=2.44"]
  still_beach: data/scenes/still_beach.toml

overrides: ["numerics.dr=0.02"]  # the paper's Δt = 0.001 s, as the validation page's bars assume

sweeps:
  interface_width:
    cases: [solitary_porous]
    key: interface.width
    values: [0.01, 0.02, 0.04]
  interface_model:
    cases: [solitary_porous]
    key: interface.model
    values: [averaged, none]
  dr:
    cases: [solitary_rigid, solitary_porous]
    key: numerics.dr
    values: [0.04, 0.025, 0.02]
    overrides: ["numerics.dt=0"]
  convergence:
    cases: [solitary_exact]
    key: numerics.dr
    values: [0.04, 0.025, 0.02]
    overrides: ["numerics.dt=0", "numerics.shifting=true"]
    proportional: {numerics.dt_max: 0.1}   # the step's cap 0.1 s/m × dr: Δt refined with dr (the convergence page)
  convergence_euler:         # the Euler equations' own wave (initial.theory = euler), with shifting
    cases: [solitary_exact]
    key: numerics.dr
    values: [0.04, 0.025, 0.02]
    overrides: ["numerics.dt=0", "numerics.shifting=true", "initial.theory=euler"]
    proportional: {numerics.dt_max: 0.1}   # as the convergence sweep's
  convergence_euler_own_depth:  # the same with each free-surface particle at its own depth (the convergence page)
    cases: [solitary_exact]
    key: numerics.dr
    values: [0.04, 0.025, 0.02]
    overrides: ["numerics.dt=0", "numerics.shifting=true", "initial.theory=euler", "numerics.surface_depth=own"]
    proportional: {numerics.dt_max: 0.1}   # as the convergence sweep's
  convergence_no_shifting:
    cases: [solitary_exact]
    key: numerics.dr
    values: [0.04, 0.025, 0.02]
    overrides: ["numerics.dt=0", "numerics.shifting=false"]
    proportional: {numerics.dt_max: 0.1}   # as the convergence sweep's
  surface_depth:
    cases: [solitary_rigid]
    key: numerics.dr
    values: [0.02, 0.01]
    overrides: ["numerics.surface_depth=own"]
  dr_no_shifting:
    cases: [solitary_rigid, solitary_porous]
    key: numerics.dr
    values: [0.04, 0.025, 0.02]
    overrides: ["numerics.dt=0", "numerics.shifting=false"]
  shifting:
    cases: [solitary_rigid, solitary_porous]
    key: numerics.shifting
    values: ["true", "false"]
  paddle_dt:                 # the paddle's wave at half the step (the paddle page: where its height goes)
    cases: [paddle_solitary]
    key: numerics.dt
    values: [0.0005]
  paddle_no_shifting:        # the paddle's wave without shifting, at the case's step and at half of it
    cases: [paddle_solitary]
    key: numerics.dt
    values: [0.001, 0.0005]
    overrides: ["numerics.shifting=false"]
  paddle_dr:                 # the paddle's wave over dr (the paddle page: by spacing)
    cases: [paddle_solitary]
    key: numerics.dr
    values: [0.01]         # the case is at 0.02 m; 0.01 m is the bar's spacing
  paddle_motion:             # the paddle moved by Goring's motion, under (25) (the paddle page: where the height goes)
    cases: [paddle_solitary]
    key: paddle.motion
    values: [goring]
  paddle_shifting:           # the shifting coefficient A of the paddle's wave (the paddle page: the case is at A = 4)
    cases: [paddle_solitary]
    key: numerics.shifting_coefficient
    values: [2.0, 3.0, 5.0, 6.0]
  propagation:               # the Euler wave carried 4 m over a flat bed, past where the validation stops
    cases: [solitary_exact]
    key: tank.length
    values: [7.0]
    overrides: ["initial.theory=euler", "initial.crest_x=0.8", "numerics.t_end=3.0", "output.times=[1, 2, 3]"]
  propagation_shifting:      # the same with shifting, over dr (the convergence page: over distance)
    cases: [solitary_exact]
    key: numerics.dr
    values: [0.02, 0.01]
    overrides: ["initial.theory=euler", "initial.crest_x=0.8", "numerics.t_end=3.0", "output.times=[1, 2, 3]",
                "numerics.shifting=true", "tank.length=7.0"]
  still_tank_shifting:
    cases: [still_tank]
    key: numerics.shifting
    values: ["true"]
  tolerance:
    cases: [solitary_rigid, solitary_porous]
    key: numerics.tolerance
    values: [1.0e-4, 1.0e-6]
  friction_explicit:
    cases: [solitary_porous]
    key: porous.grain_diameter
    values: [0.0002]
    overrides: ["numerics.drag=explicit"]
  courant:
    cases: [solitary_rigid]
    key: numerics.courant
    values: [0.1, 0.4, 1.0]
    overrides: ["numerics.dt=0", "numerics.dt_max=0.05"]
  courant_dam_break:
    cases: [dam_break]
    key: numerics.courant
    values: [0.1, 0.7]
  dr_dam_break:
    cases: [dam_break]
    key: numerics.dr
    values: [0.04, 0.02]
  wall_dr:
    cases: [solitary_wall]
    key: numerics.dr
    values: [0.04]
  runup_dr:
    cases: [runup]
    key: numerics.dr
    values: [0.04, 0.02]
  ppe_source:
    cases: [solitary_rigid, solitary_porous]
    key: numerics.density_weight
    values: [0.1, 1.0]
  kernel:
    cases: [solitary_rigid, solitary_porous]
    key: numerics.kernel
    values: [cubic, wendland]
  wall_contact:
    cases: [solitary_rigid, solitary_porous]
    key: numerics.wall_contact
    values: ["true", "false"]
  surface_divergence:
    cases: [solitary_rigid, solitary_porous]
    key: numerics.surface_divergence
    values: [1.5, 0]
  interior_divergence:
    cases: [solitary_rigid, solitary_porous]
    key: numerics.interior_divergence
    values: [1.9, 0]
  pressure_gradient:
    cases: [solitary_rigid, solitary_porous]
    key: numerics.pressure_gradient
    values: [corrected, symmetric]
  still_tank_gradient:
    cases: [still_tank]
    key: numerics.pressure_gradient
    values: [symmetric]
  long_run:
    cases: [solitary_rigid]
    key: numerics.t_end
    values: [2.0]
    overrides: ["output.interval=0.05", "output.times=[0.5, 1, 1.5, 2]"]
  pores_law:
    cases: [porous_dam_break]
    key: porous.law
    values: [paper]
    overrides: ["porous.alpha=0", "porous.beta=0"]
