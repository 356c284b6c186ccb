"""ctlib: the models behind the CableTract living paper.

Every number, table and figure of the report is computed by this package at build time.
Sub-models live in their own modules (``params``, ``screening``, ``physics``, ``soil``,
``energy``, ``economics``, ``lca``, ``layout``, ``compaction``, ``uncertainty``,
``variants``, ``envelope`` ...); the chapter notebooks only call, plot, tabulate and glue.
"""

from __future__ import annotations

from ctlib.errors import ParameterError

__version__ = "0.1.0"

__all__ = ["ParameterError", "__version__"]
