"""Error against run time (``make accuracy``, ``python -m icedem.accuracy``).

Convergence studies of closed-form cases: each case is run at a range of time steps (from the
critical step down by 30x or more) or resolutions, its error against the analytic value and its
wall time are recorded, and the observed convergence order is set beside the one the scheme
predicts. ``--size smoke`` is a few minutes on 2 cores (CI); ``--size full`` writes
docs/accuracy.md with its figures and data.

* :mod:`~icedem.accuracy.cases`  the cases: their decks, analytic values and expected orders
* :mod:`~icedem.accuracy.study`  sweeps, fitted orders, cheapest setting per error target
* :mod:`~icedem.accuracy.report` tables, figures and the Markdown page
"""
