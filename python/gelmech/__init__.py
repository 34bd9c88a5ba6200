"""gelmech: contact mechanics and micromechanics of strongly attractive colloidal gels.

The C++ library's parts as submodules (docs/python.md):

* ``gelmech.theory``    the seed's micromechanical theory (Eq. 5-21), vectorised over NumPy arrays
* ``gelmech.analysis``  the consolidation measurements on particle arrays and curves
* ``gelmech.dem``       a DEM system with the seed's contact law; its state as NumPy views
* ``gelmech.protocol``  the consolidation experiment: scene, run, resume, results

Errors of the library keep its messages ("where: name = value must ...") and are raised as
``gelmech.InvalidArgument`` (a ``ValueError``) or ``gelmech.ComputationError`` (a ``RuntimeError``).
"""
import sys as _sys

from ._gelmech import (  # noqa: F401
    ComputationError,
    InvalidArgument,
    __version__,
    analysis,
    dem,
    protocol,
    theory,
)

# `import gelmech.theory` and `from gelmech.theory import ...` work like for any package.
for _name in ("theory", "analysis", "dem", "protocol"):
    _sys.modules[__name__ + "." + _name] = getattr(_sys.modules[__name__], _name)
del _name

__all__ = ["theory", "analysis", "dem", "protocol", "InvalidArgument", "ComputationError", "__version__"]
