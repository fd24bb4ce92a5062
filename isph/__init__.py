"""isph: incompressible SPH for free-surface waves over rigid and porous beds.

Reproduces Sheibani-Fard & Zounemat-Kermani, "Coupled numerical simulation of free-surface wave
flow and flow in a porous medium with SPH" (equation numbers in docstrings are that paper's).
"""

__version__ = "0.1.0"
