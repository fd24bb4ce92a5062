# Scenes (data/scenes/<case>.toml) that reproduce-all runs.
cases:
  - solitary_rigid
  - still_tank
