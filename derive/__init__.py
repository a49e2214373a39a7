"""flexmex's symbolic side: spacecraft spec, assumed modes, energies, the model, the check, emitters."""

__version__ = "0.1.0"
