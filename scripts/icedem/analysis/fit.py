"""Fit the compressive strength against thickness: F_peak = K_Ic h^(3/2).

``python -m icedem.analysis.fit TABLE.csv [--params OUT.json]``; TABLE has columns h and F_peak
(as written by icedem.sweep). The fit is least squares through the origin in x = h^(3/2) (scipy.optimize.curve_fit):
K = sum(F x) / sum(x^2), with standard error s / sqrt(sum x^2), s^2 = sum(F - K x)^2 / (n - 1).
A free power law F = a h^b (least squares in log-log, n - 2 degrees of freedom) is given for
comparison.
"""

from __future__ import annotations

import argparse
import json
import math
import sys
from pathlib import Path

import numpy as np
from scipy.optimize import curve_fit

PARAMS_FORMAT = "icedem-kic-1"


def fit_kic(h, force) -> dict:
    h = np.asarray(h, dtype=float)
    f = np.asarray(force, dtype=float)
    if len(h) < 2 or np.any(h <= 0) or np.any(~np.isfinite(f)):
        raise ValueError("fit_kic needs >= 2 thicknesses > 0 and finite forces")
    (k,), kcov = curve_fit(lambda hh, kk: kk * hh ** 1.5, h, f, p0=[f[-1] / h[-1] ** 1.5])
    k, k_err = float(k), float(math.sqrt(kcov[0, 0]))
    b = loga = b_err = float("nan")
    if np.all(f > 0):
        (loga, b), cov = curve_fit(lambda lh, la, bb: la + bb * lh, np.log(h), np.log(f),
                                   p0=[0.0, 1.5])
        b_err = float(math.sqrt(cov[1, 1])) if len(h) > 2 else float("nan")
    rel = (f - k * h ** 1.5) / np.where(f != 0, f, 1.0)
    return {"K_Ic": k, "K_Ic_stderr": k_err, "n": int(len(h)),
            "max_rel_residual": float(np.max(np.abs(rel))),
            "free_exponent": float(b), "free_exponent_stderr": b_err,
            "free_prefactor": float(math.exp(loga)) if np.isfinite(loga) else float("nan")}


def write_params(path, fit: dict, extra: dict | None = None) -> Path:
    """Write the fit as the parameter file the floe-scale deck reads (JSON)."""
    doc = {"format": PARAMS_FORMAT, "K_Ic": fit["K_Ic"], "K_Ic_stderr": fit["K_Ic_stderr"],
           "units": "N m^-1 per m^(3/2): F_peak per metre of width = K_Ic h^(3/2)",
           "fit": fit}
    if extra:
        doc.update(extra)
    path = Path(path)
    path.write_text(json.dumps(doc, indent=2) + "\n")
    return path


class ParamsError(ValueError):
    """The K_Ic parameter file is missing or malformed."""


def read_params(path) -> dict:
    """Read and check a parameter file written by :func:`write_params`."""
    path = Path(path)
    if not path.is_file():
        raise ParamsError(f"K_Ic parameter file {path} does not exist "
                          "(run the two-floe sweep, python -m icedem.sweep, to make it)")
    try:
        doc = json.loads(path.read_text())
    except json.JSONDecodeError as exc:
        raise ParamsError(f"K_Ic parameter file {path} is not valid JSON: {exc}") from None
    if not isinstance(doc, dict) or doc.get("format") != PARAMS_FORMAT:
        raise ParamsError(f"K_Ic parameter file {path}: 'format' must be {PARAMS_FORMAT!r}")
    k = doc.get("K_Ic")
    if not isinstance(k, (int, float)) or not math.isfinite(k) or k <= 0:
        raise ParamsError(f"K_Ic parameter file {path}: K_Ic must be a number > 0, got {k!r}")
    return doc


def read_table(path):
    import csv

    with open(path) as fh:
        rows = list(csv.DictReader(fh))
    return (np.array([float(r["h"]) for r in rows]), np.array([float(r["F_peak"]) for r in rows]))


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(prog="python -m icedem.analysis.fit",
                                     description=__doc__.split("\n\n")[0])
    parser.add_argument("table", help="CSV with columns h and F_peak (sweep table)")
    parser.add_argument("--params", help="write the K_Ic parameter file here (JSON)")
    args = parser.parse_args(argv)
    h, f = read_table(args.table)
    fit = fit_kic(h, f)
    if args.params:
        write_params(args.params, fit)
    print(json.dumps(fit, indent=2))
    return 0


if __name__ == "__main__":
    sys.exit(main())
