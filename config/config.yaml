# What `snakemake reproduce-all` runs; checked against workflow/schemas/config.schema.yaml.
# Each run (a case, or one point of a sweep) writes results/runs/<run>.nc.

cases:                       # run name: scene file
  solitary_rigid: data/scenes/solitary_rigid.toml
  solitary_porous: data/scenes/solitary_porous.toml
  still_tank: data/scenes/still_tank.toml
  darcy_column: data/scenes/darcy_column.toml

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
  dr:                        # particle spacing, both beds, adaptive Δt = 0.1 dr/u_max
    cases: [solitary_rigid, solitary_porous]
    key: numerics.dr
    values: [0.02, 0.015, 0.01, 0.0075, 0.005]
    overrides: ["numerics.dt=0"]
