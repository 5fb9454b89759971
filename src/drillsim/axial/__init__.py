"""The fast axial subsystem (4.3)-(4.5) of section 4: stability of its equilibrium,
the analytical approximation of its limit cycle and the regime prediction."""

from .stability import (CRITICAL_DELAY, CriticalDelay, characteristic_function,
                        characteristic_roots, critical_delay, is_equilibrium_stable,
                        spectral_abscissa)
from .approximation import (ApproxLimitCycle, ApproxOrbit, approx_limit_cycle,
                            approx_mean_friction, predict_axial_regime, predict_regime)

__all__ = ["CRITICAL_DELAY", "CriticalDelay", "characteristic_function",
           "characteristic_roots", "critical_delay", "is_equilibrium_stable",
           "spectral_abscissa", "ApproxLimitCycle", "ApproxOrbit", "approx_limit_cycle",
           "approx_mean_friction", "predict_axial_regime", "predict_regime"]
from .fast import FastResult, equilibrium_speed, fast_params, simulate_fast
from .shooting import LimitCycle, NoLimitCycle, limit_cycle

__all__ += ["FastResult", "equilibrium_speed", "fast_params", "simulate_fast", "LimitCycle",
            "NoLimitCycle", "limit_cycle"]
