"""Floe-scale field: strain profile across the compression axis and localisation.

``python -m icedem.analysis.field DATA DUMP [--bands 10]``

The field is cut into bands across the compression axis (y). The strain of a band is the
change of its mean y-displacement across it over its height; the localisation index is the
largest band strain over the mean band strain (1: uniform; large: localised). With per-atom
failed-contact counts (column ``failed``, where the pair style gives it) the fraction of
failed contacts in the most deformed band is reported too.
"""

from __future__ import annotations

import argparse
import json
import sys

import numpy as np
from scipy.stats import binned_statistic


def band_strain(y0, dy, bands: int = 10):
    """Compressive strain of each band: -(d dy / d y) from the band-mean displacements.

    Empty bands (a coarse field cut finely) get NaN and are skipped by the gradient.
    """
    # band-mean position and displacement, so a uniform strain comes out exactly uniform
    (yc, mdy), _, number = binned_statistic(y0, [y0, dy], "mean", bins=bands,
                                            range=(y0.min(), y0.max()))
    idx = number - 1
    full = np.isfinite(yc)
    if full.sum() < 2:
        raise ValueError("band_strain needs at least two non-empty bands")
    centres = np.where(full, yc, np.nan)
    strain = np.full(bands, np.nan)
    strain[full] = -np.gradient(mdy[full], yc[full])
    return centres, strain, idx


def localisation(y0, dy, bands: int = 10, failed=None) -> dict:
    centres, strain, idx = band_strain(y0, dy, bands)
    mean = np.nanmean(np.abs(strain))
    k = int(np.nanargmax(strain))
    out = {"bands": bands, "localisation_index": float(np.nanmax(strain) / mean) if mean > 0 else 1.0,
           "most_deformed_band_y": float(centres[k]), "band_strain": strain.tolist()}
    if failed is not None and np.sum(failed) > 0:
        out["failed_fraction_in_band"] = float(np.sum(failed[idx == k]) / np.sum(failed))
    return out


def main(argv=None) -> int:
    from icedem.analysis import readers

    parser = argparse.ArgumentParser(prog="python -m icedem.analysis.field",
                                     description=__doc__.split("\n\n")[0])
    parser.add_argument("data", help="write_data file of the run (topology)")
    parser.add_argument("dump", help="custom dump of the run (log.lammps beside it gives dt)")
    parser.add_argument("--bands", type=int, default=10, help="horizontal bands (bands, default 10)")
    args = parser.parse_args(argv)
    frames = list(readers.frames(readers.universe(args.dump, args.data)))
    first, last = frames[0], frames[-1]
    res = localisation(first["xy"][:, 1], last["xy"][:, 1] - first["xy"][:, 1], args.bands,
                       last.get("failed"))
    print(json.dumps(res, indent=2))
    return 0


if __name__ == "__main__":
    sys.exit(main())
