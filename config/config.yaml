# What `snakemake reproduce-all` runs; checked against workflow/schemas/config.schema.yaml.
# Each run (a case, or one point of a sweep) writes results/runs/<run>.nc.

cases:                       # run name: scene file
  solitary_rigid: data/scenes/solitary_rigid.toml
  solitary_porous: data/scenes/solitary_porous.toml
  solitary_exact: data/scenes/solitary_exact.toml   # the convergence case: the third-order wave
  solitary_wall: data/scenes/solitary_wall.toml     # the rigid case's wave against the right wall: its push (the loads page)
  still_tank: data/scenes/still_tank.toml
  darcy_column: data/scenes/darcy_column.toml
  dam_break_porous: data/scenes/dam_break_porous.toml
  dam_break_obstacle: data/scenes/dam_break_obstacle.toml
  porous_dam_break: data/scenes/porous_dam_break.toml   # Liu et al. (1999): against an experiment
  porous_filling: data/scenes/porous_filling.toml       # water into a dry porous box
  dam_break: data/scenes/dam_break.toml                 # the speed peer's dam break, against Martin & Moyce (1952)
  paddle_solitary: data/scenes/paddle_solitary.toml     # the rigid case's wave made by a piston paddle
  runup: data/scenes/runup.toml                         # run-up on a 1:19.85 beach, H/d = 0.04 (Synolakis 1987)
  runup_low:                 # H/d = 0.02, its crest L = arccosh(√20)/γ = 3.56 m before the toe
    scene: data/scenes/runup.toml
    overrides: ["initial.amplitude=0.004", "initial.crest_x=2.44"]
  still_beach: data/scenes/still_beach.toml             # the hydrostatic tank on the run-up case's beach

overrides: []                # --set values given to every run

sweeps:
  interface_width:           # the paper's B, over the porous bed (dr = 0.01 m)
    cases: [solitary_porous]
    key: interface.width
    values: [0.0025, 0.005, 0.01, 0.02, 0.04]
  interface_model:           # Gui et al.'s averaged 4 dr layer, and no interface treatment
    cases: [solitary_porous]
    key: interface.model
    values: [averaged, none]
  dr:                        # particle spacing, both beds (shifting, as their scenes), adaptive Δt = 0.1 dr/u_max
    cases: [solitary_rigid, solitary_porous]
    key: numerics.dr
    values: [0.02, 0.0125, 0.01, 0.008, 0.006666666666666667, 0.005]   # whole fractions of the depths (scene
    # check); a/dr is whole at 0.02, 0.01, 0.02/3 and 0.005 m (the convergence page)
    overrides: ["numerics.dt=0"]
  convergence:               # the exact wave, with shifting: the method's own error (convergence page)
    cases: [solitary_exact]
    key: numerics.dr
    values: [0.02, 0.0125, 0.01, 0.008, 0.006666666666666667, 0.005]
    overrides: ["numerics.dt=0", "numerics.shifting=true"]
    proportional: {numerics.dt_max: 0.1}   # the step's cap 0.1 s/m × dr: Δt refined with dr (the convergence page)
  convergence_euler:         # the Euler equations' own wave (initial.theory = euler), with shifting
    cases: [solitary_exact]
    key: numerics.dr
    values: [0.02, 0.0125, 0.01, 0.008, 0.006666666666666667, 0.005]
    overrides: ["numerics.dt=0", "numerics.shifting=true", "initial.theory=euler"]
    proportional: {numerics.dt_max: 0.1}   # as the convergence sweep's
  convergence_euler_own_depth:  # the same with each free-surface particle at its own depth (the convergence page)
    cases: [solitary_exact]
    key: numerics.dr
    values: [0.02, 0.0125, 0.01, 0.008, 0.006666666666666667, 0.005]
    overrides: ["numerics.dt=0", "numerics.shifting=true", "initial.theory=euler", "numerics.surface_depth=own"]
    proportional: {numerics.dt_max: 0.1}   # as the convergence sweep's
  convergence_no_shifting:   # the same without shifting
    cases: [solitary_exact]
    key: numerics.dr
    values: [0.02, 0.0125, 0.01, 0.008, 0.006666666666666667, 0.005]
    overrides: ["numerics.dt=0", "numerics.shifting=false"]
    proportional: {numerics.dt_max: 0.1}   # as the convergence sweep's
  surface_depth:             # the rigid case with each free-surface particle at its own depth (the convergence
    cases: [solitary_rigid]  # page, against the Euler equations; Δt = 1 ms as the case's)
    key: numerics.dr
    values: [0.02, 0.01, 0.005]
    overrides: ["numerics.surface_depth=own"]
  dr_no_shifting:            # the paper's two cases' dr sweep without shifting
    cases: [solitary_rigid, solitary_porous]
    key: numerics.dr
    values: [0.02, 0.0125, 0.01, 0.008, 0.006666666666666667, 0.005]
    overrides: ["numerics.dt=0", "numerics.shifting=false"]
  tolerance:                 # relative residual of the pressure solve: what accuracy it buys
    cases: [solitary_rigid, solitary_porous]
    key: numerics.tolerance
    values: [1.0e-4, 1.0e-5, 1.0e-6]
  # The stability study (coarse particles, dr = 0.02 m: it is the stiffness, not the resolution,
  # that is under test). Failures are results: the stability page lists them.
  friction_exact:            # grains 5.5, 1, 0.5, 0.2 mm: k_p falls by orders of magnitude
    cases: [solitary_porous]
    key: porous.grain_diameter
    values: [0.0055, 0.001, 0.0005, 0.0002]
    overrides: ["numerics.dr=0.02", "numerics.drag=exact"]
  friction_explicit:
    cases: [solitary_porous]
    key: porous.grain_diameter
    values: [0.0055, 0.001, 0.0005, 0.0002]
    overrides: ["numerics.dr=0.02", "numerics.drag=explicit"]
  amplitude:                 # a/d = 0.1, 0.2, 0.3, 0.45, 0.6 (the solitary limit is about 0.78)
    cases: [solitary_rigid, solitary_porous]
    key: initial.amplitude
    values: [0.02, 0.04, 0.06, 0.09, 0.12]
    overrides: ["numerics.dr=0.02"]
  courant:                   # C in Δt = C dr/u_max
    cases: [solitary_rigid]
    key: numerics.courant
    values: [0.05, 0.1, 0.2, 0.4, 0.7, 1.0]
    overrides: ["numerics.dr=0.02", "numerics.dt=0", "numerics.dt_max=0.05"]
  courant_dam_break:         # C on the violent flow: the front against the measured one (cost page)
    cases: [dam_break]
    key: numerics.courant
    values: [0.1, 0.2, 0.4, 0.7, 1.0]
  dr_dam_break:
    cases: [dam_break]
    key: numerics.dr
    values: [0.04, 0.02, 0.01]
  wall_dr:                   # the wave against the wall over dr: how its push and run-up converge (the loads page)
    cases: [solitary_wall]
    key: numerics.dr
    values: [0.02, 0.005]
  runup_dr:                  # the run-up's spacing: H/dr = 0.8 and 1.6 at H/d = 0.04 (the run-up page)
    cases: [runup, runup_low]
    key: numerics.dr
    values: [0.01, 0.005]
  porosity:
    cases: [solitary_porous]
    key: porous.porosity
    values: [0.2, 0.39, 0.6, 0.9]
    overrides: ["numerics.dr=0.02"]
  # The stability study again without shifting (stability page, "Without shifting")
  friction_exact_no_shifting:
    cases: [solitary_porous]
    key: porous.grain_diameter
    values: [0.0055, 0.001, 0.0005, 0.0002]
    overrides: ["numerics.dr=0.02", "numerics.drag=exact", "numerics.shifting=false"]
  friction_explicit_no_shifting:
    cases: [solitary_porous]
    key: porous.grain_diameter
    values: [0.0055, 0.001, 0.0005, 0.0002]
    overrides: ["numerics.dr=0.02", "numerics.drag=explicit", "numerics.shifting=false"]
  amplitude_no_shifting:
    cases: [solitary_rigid, solitary_porous]
    key: initial.amplitude
    values: [0.02, 0.04, 0.06, 0.09, 0.12]
    overrides: ["numerics.dr=0.02", "numerics.shifting=false"]
  courant_no_shifting:
    cases: [solitary_rigid]
    key: numerics.courant
    values: [0.05, 0.1, 0.2, 0.4, 0.7, 1.0]
    overrides: ["numerics.dr=0.02", "numerics.dt=0", "numerics.dt_max=0.05", "numerics.shifting=false"]
  porosity_no_shifting:
    cases: [solitary_porous]
    key: porous.porosity
    values: [0.2, 0.39, 0.6, 0.9]
    overrides: ["numerics.dr=0.02", "numerics.shifting=false"]
  long_run_no_shifting:      # the long run exactly as below, without shifting
    cases: [solitary_rigid]
    key: numerics.shifting
    values: ["false"]
    overrides: ["numerics.dr=0.02", "numerics.t_end=10.0", "output.interval=0.05",
                "output.times=[0.5, 1, 1.5, 2, 2.5, 3, 3.5, 4, 4.5, 5, 5.5, 6, 6.5, 7, 7.5, 8, 8.5, 9, 9.5, 10]"]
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
    values: [0.02, 0.005]  # the case is at 0.01 m, the bar's spacing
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
    values: [0.02, 0.01, 0.005]
    overrides: ["initial.theory=euler", "initial.crest_x=0.8", "numerics.t_end=3.0", "output.times=[1, 2, 3]",
                "numerics.shifting=true", "tank.length=7.0"]
  still_tank_shifting:       # the hydrostatic tank with shifting
    cases: [still_tank]
    key: numerics.shifting
    values: ["true"]
  long_run:                  # 10 s, with reflections from the end wall
    cases: [solitary_rigid]
    key: numerics.t_end
    values: [10.0]
    overrides: ["numerics.dr=0.02", "output.interval=0.05",     # fields every 0.5 s: the level record
                "output.times=[0.5, 1, 1.5, 2, 2.5, 3, 3.5, 4, 4.5, 5, 5.5, 6, 6.5, 7, 7.5, 8, 8.5, 9, 9.5, 10]"]
  long_run_tolerance:        # the long run at two neighbouring settings: how robust is it?
    cases: [solitary_rigid]
    key: numerics.tolerance
    values: [1.0e-5]
    overrides: ["numerics.dr=0.02", "numerics.t_end=10.0", "output.interval=0.05", "output.times=[1, 5, 10]"]
  long_run_adaptive:
    cases: [solitary_rigid]
    key: numerics.dt
    values: [0]
    overrides: ["numerics.dr=0.02", "numerics.t_end=10.0", "output.interval=0.05", "output.times=[1, 5, 10]"]
  long_run_no_divergence_test:  # the long run exactly as above, with the free surface by (20) alone
    cases: [solitary_rigid]
    key: numerics.surface_divergence
    values: [0]
    overrides: ["numerics.dr=0.02", "numerics.t_end=10.0", "output.interval=0.05",
                "output.times=[0.5, 1, 1.5, 2, 2.5, 3, 3.5, 4, 4.5, 5, 5.5, 6, 6.5, 7, 7.5, 8, 8.5, 9, 9.5, 10]"]
  long_run_no_interior_test:  # the long run exactly as above, with (20) flagging inside the water too
    cases: [solitary_rigid]
    key: numerics.interior_divergence
    values: [0]
    overrides: ["numerics.dr=0.02", "numerics.t_end=10.0", "output.interval=0.05",
                "output.times=[0.5, 1, 1.5, 2, 2.5, 3, 3.5, 4, 4.5, 5, 5.5, 6, 6.5, 7, 7.5, 8, 8.5, 9, 9.5, 10]"]
  long_run_symmetric_gradient:  # the long run exactly as above, with the paper's symmetric gradient
    cases: [solitary_rigid]
    key: numerics.pressure_gradient
    values: [symmetric]
    overrides: ["numerics.dr=0.02", "numerics.t_end=10.0", "output.interval=0.05",
                "output.times=[0.5, 1, 1.5, 2, 2.5, 3, 3.5, 4, 4.5, 5, 5.5, 6, 6.5, 7, 7.5, 8, 8.5, 9, 9.5, 10]"]
  long_run_no_wall_contact:   # the long run exactly as above, without the wall_contact stage
    cases: [solitary_rigid]
    key: numerics.wall_contact
    values: ["false"]
    overrides: ["numerics.dr=0.02", "numerics.t_end=10.0", "output.interval=0.05",
                "output.times=[0.5, 1, 1.5, 2, 2.5, 3, 3.5, 4, 4.5, 5, 5.5, 6, 6.5, 7, 7.5, 8, 8.5, 9, 9.5, 10]"]
  dam_break_no_wall_contact:  # the dam break without the wall_contact stage
    cases: [dam_break_porous]
    key: numerics.wall_contact
    values: ["false"]
  # The impact on a solid block (dr = 0.01 m but where said): the block's height, the column's
  # height, the spacing, and the block without the wall_contact stage that holds fluid out of it
  obstacle_height:
    cases: [dam_break_obstacle]
    key: solids.y1
    values: [0.05, 0.1, 0.2, 0.3]
  column_height:
    cases: [dam_break_obstacle]
    key: water_blocks.y1
    values: [0.2, 0.4, 0.6]
  obstacle_dr:
    cases: [dam_break_obstacle]
    key: numerics.dr
    values: [0.01, 0.005]
  obstacle_no_wall_contact:
    cases: [dam_break_obstacle]
    key: numerics.wall_contact
    values: ["false"]
  obstacle_no_surface_collisions:   # the block's case without the surface_collisions stage
    cases: [dam_break_obstacle]
    key: numerics.surface_collisions
    values: ["false"]
  # Remedies: each default against its alternative, both beds (dr = 0.02 m but where said)
  ppe_source:                # α of the PPE source; 1 is the paper's (11), 0 the divergence source
    cases: [solitary_rigid, solitary_porous]
    key: numerics.density_weight
    values: [0.0, 0.1, 1.0]
    overrides: ["numerics.dr=0.02"]
  kernel:
    cases: [solitary_rigid, solitary_porous]
    key: numerics.kernel
    values: [cubic, wendland]
    overrides: ["numerics.dr=0.02"]
  wall_contact:
    cases: [solitary_rigid, solitary_porous]
    key: numerics.wall_contact
    values: ["true", "false"]
    overrides: ["numerics.dr=0.02"]
  surface_divergence:         # the ∇·r free-surface test beside (20); 0 turns it off
    cases: [solitary_rigid, solitary_porous]
    key: numerics.surface_divergence
    values: [1.5, 0]
    overrides: ["numerics.dr=0.02"]
  interior_divergence:        # the ∇·r interior test on (20); 0 turns it off. At the validation
    cases: [solitary_rigid, solitary_porous]   # spacing: at dr = 0.02 m (20) seldom flags inside
    key: numerics.interior_divergence
    values: [1.9, 0]
  shifting:                   # particle shifting (the paper scenes') against none
    cases: [solitary_rigid, solitary_porous]
    key: numerics.shifting
    values: ["true", "false"]
    overrides: ["numerics.dr=0.02"]
  pressure_gradient:          # the kernel-corrected gradient against the paper's symmetric one
    cases: [solitary_rigid, solitary_porous]
    key: numerics.pressure_gradient
    values: [corrected, symmetric]
    overrides: ["numerics.dr=0.02"]
  still_tank_gradient:        # the hydrostatic tank with the symmetric gradient
    cases: [still_tank]
    key: numerics.pressure_gradient
    values: [symmetric]
  # Against the experiment of Liu et al. (1999): spacing, friction law and coefficients
  pores_dr:                  # whole fractions of the 0.025 m of water that also divide the tank
    cases: [porous_dam_break]
    key: numerics.dr
    values: [0.0025]
  pores_beta:                # Engelund's quadratic coefficient, around the scene's 1.1 (van Gent's)
    cases: [porous_dam_break]
    key: porous.beta
    values: [1.5, 2.2]
  pores_alpha:               # Engelund's linear coefficient, around the scene's 3500: van Gent's 1000, and 5000
    cases: [porous_dam_break]
    key: porous.alpha
    values: [1000, 5000]
  pores_bed:                 # the bed's looser packing (the scene's N = 5): none, and a thicker layer
    cases: [porous_dam_break]
    key: porous.bed_decay
    values: [0, 2]
  pores_law:                 # the paper's (18)-(19) from the same grains
    cases: [porous_dam_break]
    key: porous.law
    values: [paper]
    overrides: ["porous.alpha=0", "porous.beta=0"]
