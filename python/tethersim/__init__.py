"""tethersim: robots pulling a block through tethers (Bullet), stepped and commanded from Python.

The classes and functions are the extension module tethersim._tethersim's,
re-exported here; their types are in __init__.pyi (PEP 561). help(tethersim.Simulation)
says what each method does, its units and frames.
"""
from tethersim._tethersim import (Error, InputError, Scenario, Simulation, SimulationFault, __version__, analyze,
                                  build_info, load, plan_attachments, schema)

__all__ = ["Error", "InputError", "Scenario", "Simulation", "SimulationFault", "__version__", "analyze", "build_info",
           "load", "plan_attachments", "schema"]

# The classes print as tethersim.Scenario, not as the extension's.
for _cls in (Scenario, Simulation):
    _cls.__module__ = __name__
del _cls
