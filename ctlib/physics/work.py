"""Mechanical work of one round of the carriage (paper eq:pass).

A round pulls the implement once along the span and steps both modules to the next strip:
``E_round = (F_d + F_i) L + F_s W``. The screening model (:mod:`ctlib.screening`) turns it into
energy per decare; the physics chapter compares the recovery credit and the kinetic energy of
the carriage with it.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray

from ctlib.params import ReferenceParams

__all__ = ["work_split"]


def work_split(params: ReferenceParams) -> dict[str, NDArray[np.float64]]:
    """Mechanical work of one round and its three terms (paper eq:pass).

    Parameters
    ----------
    params : ReferenceParams
        Parameter set (``draft_n``, ``transport_load_n``, ``reposition_force_n`` [N],
        ``span_m``, ``lateral_travel_m`` [m]); fields may be arrays.

    Returns
    -------
    dict
        ``draft_j`` = F_d L, ``transport_j`` = F_i L, ``reposition_j`` = F_s W and
        ``total_j``, each in joules.
    """
    draft_j = np.asarray(params.draft_n * params.span_m, dtype=float)
    transport_j = np.asarray(params.transport_load_n * params.span_m, dtype=float)
    reposition_j = np.asarray(params.reposition_force_n * params.lateral_travel_m, dtype=float)
    return {
        "draft_j": draft_j,
        "transport_j": transport_j,
        "reposition_j": reposition_j,
        "total_j": draft_j + transport_j + reposition_j,
    }
