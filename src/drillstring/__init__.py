"""Drill-string model for coupled lateral-torsional vibrations with stochastic damping.

The package follows the dissertation's chain: parameters (:mod:`drillstring.config`)
-> finite-element model (:mod:`drillstring.fem`) -> modes (:mod:`drillstring.modal`)
-> damping (:mod:`drillstring.damping`) -> forces, reduced model, time integration and
regimes -> maps and Monte Carlo.
"""

__version__ = "0.1.0"

from .config import ConfigError, load_model, load_profile  # noqa: F401
from .fem import BucklingError, DrillString  # noqa: F401
from .modal import mac, modal_analysis  # noqa: F401
