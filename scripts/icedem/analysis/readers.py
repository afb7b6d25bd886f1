"""LAMMPS data and dump files of IceDEM decks as MDAnalysis Universes.

``python -m icedem.analysis.readers DATA [DUMP]`` prints what a data/dump pair holds.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import numpy as np

#: Atoms line of write_data for the styles the decks use (image flags may follow).
ATOM_STYLES = {
    "bpm/sphere": "id type resid diameter density x y z",
    "sphere": "id type diameter density x y z",
}


def _style_of(path) -> str:
    with open(path) as fh:
        for line in fh:
            if line.startswith("Atoms"):
                _, _, comment = line.partition("#")
                return comment.strip() or "bpm/sphere"
    raise ValueError(f"{path}: no Atoms section; is this a LAMMPS data file?")


def data_universe(path, **kwargs):
    """A LAMMPS data file (atom_style bpm/sphere or sphere) as an MDAnalysis Universe."""
    import MDAnalysis as mda

    style = _style_of(path)
    if style not in ATOM_STYLES:
        raise ValueError(f"{path}: atom style {style!r} not supported; "
                         f"known: {sorted(ATOM_STYLES)}")
    kwargs.setdefault("to_guess", ())    # masses follow from diameter and density, not element names
    return mda.Universe(str(path), format="DATA", atom_style=ATOM_STYLES[style], **kwargs)


def dump_columns(path) -> list:
    """Column names of the first frame of a LAMMPS custom dump."""
    with open(path) as fh:
        for line in fh:
            if line.startswith("ITEM: ATOMS"):
                return line.split()[2:]
    raise ValueError(f"{path}: no 'ITEM: ATOMS' line; is this a LAMMPS custom dump?")


def box_origins(dump) -> np.ndarray:
    """The lower box corner (xlo, ylo, zlo) of every frame of a LAMMPS dump, shape [frames, 3].

    For a triclinic box it is the corner of the tilted cell, the point LAMMPS measures
    coordinates from (xlo = xlo_bound - min(0, xy, xz, xy + xz), ylo = ylo_bound - min(0, yz)).
    """
    origins = []
    with open(dump) as fh:
        for line in fh:
            if not line.startswith("ITEM: BOX BOUNDS"):
                continue
            rows = [list(map(float, next(fh).split())) for _ in range(3)]
            if len(rows[0]) == 3:                                  # triclinic: lo hi tilt
                xy, xz, yz = rows[0][2], rows[1][2], rows[2][2]
                origins.append((rows[0][0] - min(0.0, xy, xz, xy + xz),
                                rows[1][0] - min(0.0, yz), rows[2][0]))
            else:
                origins.append((rows[0][0], rows[1][0], rows[2][0]))
    if not origins:
        raise ValueError(f"{dump}: no 'ITEM: BOX BOUNDS' line; is this a LAMMPS dump?")
    return np.array(origins)


def log_timestep(log) -> float:
    """The time step (s) last set in a LAMMPS log: its last echoed 'timestep dt' command
    (LAMMPS echoes input lines after variable substitution)."""
    found = None
    with open(log) as fh:
        for line in fh:
            words = line.split()
            if len(words) == 2 and words[0] == "timestep":
                try:
                    found = float(words[1])
                except ValueError:
                    continue
    if found is None:
        raise ValueError(f"{log}: no 'timestep' command echoed in this log")
    return found


class RestoreBoxOrigin:
    """On-the-fly MDAnalysis transformation: adds each frame's box origin back to the positions.

    MDAnalysis's LAMMPS dump reader moves every frame so that its box corner is at the origin
    (there is no switch for it); decks with shrink-wrapped or offset boxes then read shifted
    positions. With this transformation the Universe holds the coordinates LAMMPS wrote.
    """

    parallelizable = True

    def __init__(self, origins):
        self.origins = np.asarray(origins, dtype=np.float64)

    def __call__(self, ts):
        ts.positions = ts.positions + self.origins[ts.frame].astype(ts.positions.dtype)
        return ts


def universe(dump, data=None, timestep=None, **kwargs):
    """A LAMMPS custom dump as an MDAnalysis Universe, in the deck's true coordinates.

    * positions are those LAMMPS wrote (x y z, or xu yu zu), with each frame's box origin
      added back (see :class:`RestoreBoxOrigin`);
    * ``ts.time`` is in seconds: step times ``timestep`` (s). Without ``timestep`` the time step
      is read from ``log.lammps`` beside the dump (its last 'timestep' command);
    * ``data`` (a write_data file, atom_style bpm/sphere or sphere) gives the topology, bonds
      included; without it the dump is its own topology;
    * dump columns other than id, type and coordinates come in ``ts.data[name]``.
    """
    import MDAnalysis as mda

    dump = str(dump)
    cols = dump_columns(dump)
    if all(c in cols for c in ("x", "y", "z")):
        convention, coords = "unscaled", ("x", "y", "z")
    elif all(c in cols for c in ("xu", "yu", "zu")):
        convention, coords = "unwrapped", ("xu", "yu", "zu")
    else:
        raise ValueError(f"{dump}: the dump needs columns x y z or xu yu zu (has {cols})")
    if timestep is None:
        log = Path(dump).parent / "log.lammps"
        if not log.exists():
            raise ValueError(f"{dump}: pass timestep= (s), or keep the run's log.lammps beside it")
        timestep = log_timestep(log)
    extra = [c for c in cols if c not in ("id", "type") + coords]
    kwargs.setdefault("to_guess", ())    # no element names to guess masses from
    args = dict(format="LAMMPSDUMP", lammps_coordinate_convention=convention,
                additional_columns=extra, dt=float(timestep), **kwargs)
    if data is not None:
        style = _style_of(data)
        if style not in ATOM_STYLES:
            raise ValueError(f"{data}: atom style {style!r} not supported; "
                             f"known: {sorted(ATOM_STYLES)}")
        u = mda.Universe(str(data), dump, topology_format="DATA", atom_style=ATOM_STYLES[style],
                         **args)
    else:
        u = mda.Universe(dump, topology_format="LAMMPSDUMP", **args)
    u.trajectory.add_transformations(RestoreBoxOrigin(box_origins(dump)))
    return u


def frames(u):
    """Iterate over the frames of a :func:`universe` as dicts, atoms sorted by id: step,
    time (s), xyz [N,3] and xy [N,2] (true coordinates), ids, type, and the extra columns."""
    order = np.argsort(u.atoms.ids)
    for ts in u.trajectory:
        xyz = u.atoms.positions[order].astype(float)
        frame = {"step": int(ts.data["step"]), "time": float(ts.time), "xyz": xyz,
                 "xy": xyz[:, :2], "ids": u.atoms.ids[order],
                 "type": np.asarray(u.atoms.types[order]).astype(int)}
        for key, value in ts.data.items():
            if isinstance(value, np.ndarray) and value.shape[:1] == (len(order),):
                frame[key] = np.asarray(value)[order]
        yield frame


def describe(data, dump=None) -> str:
    u = universe(dump, data) if dump else data_universe(data)
    lines = [f"{data}: {u.atoms.n_atoms} atoms, {len(np.unique(u.atoms.types))} types, "
             f"{len(getattr(u, 'bonds', []))} bonds"]
    pos = u.atoms.positions
    lines.append(f"  x {pos[:, 0].min():.4g} .. {pos[:, 0].max():.4g}, "
                 f"y {pos[:, 1].min():.4g} .. {pos[:, 1].max():.4g}")
    if dump:
        lines.append(f"{dump}: {u.trajectory.n_frames} frames, columns {dump_columns(dump)}")
    return "\n".join(lines)


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(prog="python -m icedem.analysis.readers",
                                     description="Read an IceDEM data file (and dump) with "
                                                 "MDAnalysis and print what they hold.")
    parser.add_argument("data", help="LAMMPS data file (write_data of a deck)")
    parser.add_argument("dump", nargs="?", help="LAMMPS custom dump of the same atoms")
    args = parser.parse_args(argv)
    print(describe(args.data, args.dump))
    return 0


if __name__ == "__main__":
    sys.exit(main())
