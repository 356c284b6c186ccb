"""pytest plugin for the nbval run: execute cells with IPython history on.

nbval sends cells with ``store_history=False``; IPython then cannot see a cell's trailing
semicolon and prints the repr that Jupyter (and the stored baselines) suppress, e.g.
``<matplotlib.legend.Legend at 0x...>``. Executing with history makes nbval see exactly what
the book and ``make baseline`` see. Loaded by ``make nbval`` with ``-p nbval_history``.
"""

from __future__ import annotations

import nbval.kernel


def _execute_cell_input(self, cell_input, allow_stdin=None):
    return self.kc.execute(cell_input, store_history=True, allow_stdin=False, stop_on_error=False)


nbval.kernel.RunningKernel.execute_cell_input = _execute_cell_input
