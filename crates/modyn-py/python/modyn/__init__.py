"""modyn from Python: load a robot model and evaluate its dynamics on numpy arrays.

>>> import modyn
>>> arm = modyn.load("models/trttr-demining.toml")
>>> arm.dof
5

Every function wraps the Rust library's own (the numbers are the CLI's, bit for bit); errors in
a model file raise :class:`modyn.InputError` with the file, line and key the CLI reports.
"""

from ._modyn import ChainModel, InputError, load

__all__ = ["ChainModel", "InputError", "load"]
