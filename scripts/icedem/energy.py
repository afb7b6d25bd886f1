"""The energy budget of a run, by mechanism (docs/compute_ice_energy.md).

A deck puts ``compute ID all ice/energy`` and its stored energies in thermo, e.g.::

    compute diss all ice/energy
    compute erot all erotate/sphere
    thermo_style custom step ke c_erot evdwl ebond f_float f_grav c_diss[*]

and the budget, with W_in the work of whatever drives the scene, is

    W_in = delta(KE + KE_rot + U_contact + U_bond + U_buoyancy + U_gravity) + D_total.

``budget(columns, ...)`` forms it from columns (a thermo table from ``thermo_table(log)``, rows
sampled from a running ``lammps`` object with ``sample(lmp, ...)``, or any mapping of arrays) and
returns a ``Budget`` whose ``closure`` is W_in - delta(stored) - D_total at every row.
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field
from pathlib import Path
from typing import Callable, Mapping, Sequence

import numpy as np

# the order of compute ice/energy's vector (1-based in LAMMPS: c_ID[1] ... c_ID[8])
TERMS = ("normal_damping", "tangential", "plastic", "floe_slip", "bond_damping", "bond_break", "drag",
         "total")
# the usual stored-energy columns of a thermo table: kinetic, rotational, contact and bond energy
STORED = ("KinEng", "E_vdwl", "E_bond")


def thermo_table(log, table: int = -1) -> dict:
    """One thermo table of a LAMMPS log (a path or its text) as {column: array}, the last by
    default. Rows that are not all numbers (warnings in between) are skipped."""
    text = Path(log).read_text() if isinstance(log, Path) or (isinstance(log, str) and "\n" not in log
                                                              and Path(log).exists()) else str(log)
    tables = re.findall(r"^\s*Step .*?\n(?=Loop time)", text, flags=re.M | re.S)
    if not tables:
        raise ValueError("no thermo table in the log")
    lines = tables[table].strip().splitlines()
    keys = lines[0].split()
    rows = []
    for line in lines[1:]:
        fields = line.split()
        if len(fields) != len(keys):
            continue
        try:
            rows.append([float(v) for v in fields])
        except ValueError:
            continue
    data = np.array(rows, dtype=float).reshape(-1, len(keys))
    return {k: data[:, n] for n, k in enumerate(keys)}


def sample(lmp, compute: str, stored: Mapping[str, str]) -> dict:
    """One row from a running ``lammps`` object: the compute's 8 values (named by TERMS) and each
    stored energy, given as {name: thermo keyword or equal-style expression} (e.g.
    {"KinEng": "ke", "c_erot": "c_erot", "E_bond": "ebond"})."""
    row = {t: float(lmp.extract_compute(compute, 0, 1)[n]) for n, t in enumerate(TERMS)}
    for name, expr in stored.items():
        lmp.command(f"variable icedem_energy_tmp equal {expr}")
        row[name] = float(lmp.extract_variable("icedem_energy_tmp"))
    lmp.command("variable icedem_energy_tmp delete")
    return row


def rows_to_columns(rows: Sequence[Mapping[str, float]]) -> dict:
    """[{name: value}, ...] -> {name: array}."""
    return {k: np.array([r[k] for r in rows], dtype=float) for k in rows[0]}


@dataclass
class Budget:
    """The budget at every row: work in, the change of each stored energy since the first row,
    and each mechanism's dissipation since the first row (TERMS order, ``total`` their sum)."""

    work_in: np.ndarray
    stored: dict = field(default_factory=dict)
    dissipated: dict = field(default_factory=dict)

    @property
    def stored_change(self) -> np.ndarray:
        return sum(self.stored.values(), np.zeros_like(self.work_in))

    @property
    def closure(self) -> np.ndarray:
        """W_in - delta(stored) - D_total: zero for a budget that closes."""
        return self.work_in - self.stored_change - self.dissipated["total"]

    def scale(self) -> float:
        """The energy the closure is measured against: the largest of the work in, the total
        dissipated, and the largest change of any stored energy."""
        parts = [np.abs(self.work_in).max(), np.abs(self.dissipated["total"]).max()]
        parts += [np.abs(v).max() for v in self.stored.values()]
        return float(max(parts))

    def relative_error(self) -> float:
        """max |closure| over the rows, as a fraction of scale()."""
        s = self.scale()
        return float(np.abs(self.closure).max() / s) if s > 0 else 0.0


def budget(columns: Mapping[str, Sequence[float]], compute: str | None = "diss",
           stored: Sequence[str] = STORED,
           work_in: str | Sequence[float] | Callable[[Mapping], Sequence[float]] | None = None) -> Budget:
    """The budget from columns.

    compute: the ice/energy compute's ID, its columns named c_ID[1] ... c_ID[8] (a thermo table),
    or None where the columns are named by TERMS (rows from ``sample``). stored: the columns of
    the stored energies. work_in: the cumulative work of the drive since the first row, as a
    column name, an array, or a callable of the columns; None for a scene nothing drives.
    """
    def column(name):
        if name not in columns:
            raise KeyError(f"icedem.energy: no column '{name}' (have: {', '.join(columns)})")
        return np.asarray(columns[name], dtype=float)

    names = [f"c_{compute}[{n + 1}]" for n in range(len(TERMS))] if compute else list(TERMS)
    dissipated = {t: column(c) - column(c)[0] for t, c in zip(TERMS, names)}
    changes = {s: column(s) - column(s)[0] for s in stored}
    n = len(next(iter(dissipated.values())))
    if work_in is None:
        w = np.zeros(n)
    elif isinstance(work_in, str):
        w = column(work_in) - column(work_in)[0]
    elif callable(work_in):
        w = np.asarray(work_in(columns), dtype=float)
    else:
        w = np.asarray(work_in, dtype=float)
    if w.shape != (n,):
        raise ValueError(f"icedem.energy: work_in has {w.shape} values, the columns {n} rows")
    return Budget(work_in=w, stored=changes, dissipated=dissipated)
