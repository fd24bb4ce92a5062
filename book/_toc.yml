format: jb-book
root: intro
chapters:
  - file: model
  - file: validation
  - file: paddle
  - file: runup
  - file: loads
  - file: porous
  - file: experiment
  - file: flow
  - file: sensitivity
  - file: convergence
  - file: cost
  - file: stability
  - file: bars
  - file: reproduce
