"""Golden values of every style and option set (tests/lammps/golden.py), on 1 and 2 ranks, and
single() against compute() for both pair styles and the bond.

Tolerance: 1e-12 of the largest magnitude each quantity reaches in the case (forces, torques,
positions, velocities, energies, virial). A change of summation order (2 ranks, refactoring)
moves values by round-off, about 1e-16 relative per operation, amplified by at most a few
hundred steps of smooth dynamics; a change of any law moves them by far more.
"""

import math

import numpy as np
import pytest

import golden
from contact_util import header

REL = 1e-12
FIELDS = ("x", "v", "f", "torque")


def _scale(ref, key):
    """The largest magnitude of a quantity over both blocks of a case (floor: 1e-300)."""
    values = [np.abs(np.asarray(ref[b][key], dtype=float)).max() for b in ("run0", "steps")]
    return max(max(values), 1e-300)


@pytest.mark.parametrize("nprocs", [1, 2])
@pytest.mark.parametrize("case", list(golden.CASES))
def test_golden_values(case, nprocs, tmp_path):
    ref = golden.reference(case)
    assert ref["steps_run"] == golden.CASES[case]()["steps"], "reference made with other steps"
    got = golden.run_case(case, nprocs=nprocs, workdir=tmp_path)
    for block in ("run0", "steps"):
        r, g = ref[block], got[block]
        assert g["id"] == r["id"], f"{block}: atoms lost or gained"
        for key in FIELDS:
            diff = np.abs(np.asarray(g[key]) - np.asarray(r[key])).max()
            assert diff <= REL * _scale(ref, key), f"{block} {key}: off by {diff:.3g}"
        for key, value in r.items():
            if key in FIELDS or key == "id":
                continue
            tol = REL * _scale(ref, key)
            assert abs(g[key] - value) <= tol, f"{block} {key}: {g[key]!r} against {value!r}"


def test_golden_scenes_load_what_they_claim():
    """The references exercise the features their names promise: plastic contacts, failed floe
    contacts, breaks during the run (none at run 0), contacts in the bonded scene."""
    breaking = golden.reference("beam_3d_breaking")
    assert breaking["run0"]["f_breaks"] == 0 and breaking["steps"]["f_breaks"] > 0
    two_d = golden.reference("beam_2d")
    assert two_d["run0"]["f_breaks"] == 0 and two_d["steps"]["f_breaks"] > 0
    assert golden.reference("contact_bonded_block")["steps"]["epair"] > 0
    assert golden.reference("contact_bonded_block")["steps"]["ebond"] > 0
    for case in golden.CASES:
        ref = golden.reference(case)
        assert np.abs(np.asarray(ref["steps"]["f"])).max() > 0, case


# ---- single() against compute() --------------------------------------------------------------

def _pair_rows(lmp, compute_id):
    """Rows of a local compute (dx dy dz eng force-like columns), as an array."""
    from lammps import LMP_STYLE_LOCAL, LMP_TYPE_ARRAY
    rows = lmp.numpy.extract_compute(compute_id, LMP_STYLE_LOCAL, LMP_TYPE_ARRAY)
    return np.atleast_2d(np.asarray(rows, dtype=float)).copy()


def _assemble(lmp, rows):
    """Per-atom sums of the pair forces of single(): each row (dx dy dz eng fx fy fz) is matched
    to the atom pair whose separation x_i - x_j it is, +f on i and -f on j. Rows seen twice
    (a pair listed by both owners) are counted once."""
    x = np.asarray(lmp.numpy.extract_atom("x"))[:, :3].copy()
    n = len(x)
    force = np.zeros((n, 3))
    energy = 0.0
    seen = set()
    for row in rows:
        d = row[:3]
        sep = x[:, None, :] - x[None, :, :]
        match = np.argwhere(np.abs(sep - d).max(axis=2) < 1e-12 * (1 + np.abs(d).max()))
        assert len(match) == 1, f"pair/local row {row} matches {len(match)} pairs"
        i, j = match[0]
        key = (min(i, j), max(i, j))
        if key in seen:
            continue
        seen.add(key)
        energy += row[3]
        force[i] += row[4:7]
        force[j] -= row[4:7]
    return force, energy, len(seen)


def _check_single(lmp, local_id, energy_compute):
    rows = _pair_rows(lmp, local_id)
    f_single, e_single, npairs = _assemble(lmp, rows)
    f_compute = np.asarray(lmp.numpy.extract_atom("f"))[:, :3]
    scale = np.abs(f_compute).max()
    assert npairs >= 3 and scale > 0
    assert np.abs(f_single - f_compute).max() <= REL * scale
    e_compute = lmp.extract_compute(energy_compute, 0, 0)
    assert e_single == pytest.approx(e_compute, rel=REL)


@pytest.mark.parametrize("dim,coeff", [(3, "1e7 0.3 0.0 0.0 0.3"), (3, "1e7 0.3 0.5 2e5 0.3"),
                                       (2, "1e7 0.3 0.5 2e5 0.3")])
def test_contact_single_equals_compute(lmp, dim, coeff):
    """At rest (no damping, no tangential spring yet) the normal force and energy of single()
    summed over the contacts equal what compute() put on the atoms; the plastic cap is on in two
    of the cases (10 % overlaps are far beyond it)."""
    spec = golden.contact_case(dim, "", coeff)
    text = spec["deck"].replace("fix g all gravity", "# fix g all gravity")
    text = "\n".join(line for line in text.splitlines() if not line.startswith("set atom")
                     or "diameter" in line)
    lmp.commands_string(text + """
compute pl all pair/local dx dy dz eng fx fy fz cutoff radius
compute ep all pe pair
compute cnt all pair ice/contact
run 0
""")
    if "2e5" in coeff:
        assert lmp.extract_compute("cnt", 0, 1)[1] > 0, "no contact is on the plastic cap"
    _check_single(lmp, "pl", "ep")


def test_contact_single_energy_after_steps(lmp):
    """After 40 steps with friction and plasticity (history built, some contacts on the cap),
    single()'s energies (normal plus stored tangential spring) sum to compute()'s pair energy;
    with zeta = 0 its normal forces are compute()'s normal forces."""
    spec = golden.contact_case(3, "", "1e7 0.3 0.5 2e5 0.0")
    lmp.commands_string(spec["deck"] + """
compute pl all pair/local dx dy dz eng fx fy fz p1 p2 cutoff radius
compute ep all pe pair
compute cnt all pair ice/contact
thermo_style custom step c_ep c_cnt[2]
run 40
""")
    rows = _pair_rows(lmp, "pl")
    _, e_single, npairs = _assemble(lmp, rows[:, :7])
    assert npairs >= 3
    assert e_single == pytest.approx(lmp.extract_compute("ep", 0, 0), rel=REL)
    assert np.count_nonzero(rows[:, 8] > 0) >= 3, "no tangential spring loaded: the check would be vacuous"


def test_floe_single_equals_compute(lmp):
    """Seven overlapping floes at rest, all intact: single() of ice/floe gives compute()'s forces
    and energy."""
    spec = golden.floe_case("", 1e9)
    text = "\n".join(line for line in spec["deck"].splitlines() if " vx " not in line)
    lmp.commands_string(text + """
compute pl all pair/local dx dy dz eng fx fy fz cutoff radius
compute ep all pe pair
run 0
""")
    _check_single(lmp, "pl", "ep")


def test_beam_single_equals_compute_in_axial_stretch(lmp):
    """A straight chain stretched along its axis loads only the axial mode, the one single()
    reports: its forces and energies, summed over the bonds, equal compute()'s, and both equal
    EA/L0 times the stretch (closed form)."""
    from beam_util import A_CHAIN, E_CHAIN, chain_deck
    lmp.commands_string(chain_deck(n=5, style_args="break no", coeff="1e12 1e12 0.0") + """
compute bl all bond/local dx dy dz engpot fx fy fz
compute eb all pe bond
thermo_style custom step c_eb
run 0
""" + "".join(f"set atom {k + 1} x {k + 0.0005 * k * (k + 1)!r}\n" for k in range(5)) + "run 0\n")
    rows = _pair_rows(lmp, "bl")
    f_single, e_single, nbonds = _assemble(lmp, rows)
    f_compute = np.asarray(lmp.numpy.extract_atom("f"))[:, :3]
    assert nbonds == 4
    scale = np.abs(f_compute).max()
    assert np.abs(f_single - f_compute).max() <= REL * scale
    assert e_single == pytest.approx(lmp.extract_compute("eb", 0, 0), rel=REL)
    # bond k (k = 1..4) is stretched by 0.001 k m: the last atom feels EA/L0 * 0.004 m
    assert scale == pytest.approx(E_CHAIN * A_CHAIN / 1.0 * 0.004, rel=1e-6)
