"""Run a case over its settings, fit its convergence order, find the cheapest setting per
error target."""

from __future__ import annotations

import math
import time
from dataclasses import dataclass

import numpy as np

#: relative errors below this are round-off: no order can be read from them
ROUNDOFF = 1e-12
TARGETS = (0.10, 0.05, 0.01)


@dataclass
class Point:
    setting: float
    value: float
    error: float        # |value / analytic - 1|, or |value - analytic| for absolute cases
    wall_s: float       # wall time of the run, engine start included


def sweep(case, workdir, log=print) -> list:
    points = []
    for k, setting in enumerate(case.settings):
        start = time.perf_counter()
        value = case.run(setting, workdir / case.name / f"s{k}")
        wall = time.perf_counter() - start
        error = abs(value - case.analytic) if case.absolute else abs(value / case.analytic - 1.0)
        points.append(Point(setting, value, error, wall))
        log(f"  {case.name}: {case.variable} = {setting:g}: error {error:.3e} ({wall:.2f} s)")
    return points


def fitted_order(points, asymptotic: float) -> float | None:
    """Least-squares slope of log(error) against log(setting), over the asymptotic settings
    (at most ``asymptotic``) whose errors are above round-off; None when fewer than two are."""
    usable = [(p.setting, p.error) for p in points if p.error > ROUNDOFF and
              p.setting <= asymptotic]
    if len(usable) < 2:
        return None
    x, y = np.log([u[0] for u in usable]), np.log([u[1] for u in usable])
    return float(np.polyfit(x, y, 1)[0])


def cheapest(points, target):
    """The coarsest setting (fewest steps: the cheapest) whose error is within ``target``, with
    every finer setting within it too; None if none."""
    best = None
    for p in sorted(points, key=lambda p: p.setting):
        if p.error > target:
            break
        best = p
    return best


def order_agrees(case, order) -> bool:
    """The observed order matches the expected one (exact cases: no error above round-off)."""
    if case.expected_order is None:
        return order is None
    return order is not None and abs(order - case.expected_order) <= case.order_tolerance


def summary(case, points) -> dict:
    order = fitted_order(points, case.asymptotic)
    return {"case": case.name, "title": case.title, "variable": case.variable,
            "quantity": case.quantity, "analytic": case.analytic, "critical_s": case.critical,
            "absolute": case.absolute, "asymptotic": case.asymptotic,
            "order_tolerance": case.order_tolerance,
            "expected_order": case.expected_order, "derivation": case.derivation,
            "observed_order": order, "agrees": order_agrees(case, order),
            "max_error": max(p.error for p in points),
            "points": [p.__dict__ for p in points],
            "cheapest": {f"{t:g}": (cheapest(points, t).setting if cheapest(points, t) else None)
                         for t in TARGETS}}
