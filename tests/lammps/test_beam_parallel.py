"""ice/beam in parallel and across restarts (docs/bond_ice_beam.md, restart section).

The scene: an irregular (jittered hexagonal) 12 x 12 sheet from icedem.lattice, clamped on a ring
of radius 5 m and punched at its centre by a force that grows every step. Bonds break from about
step 200 to 280, with the bonds of the punched patch crossing the processor boundaries of 2 and 4
ranks (the domain is cut through the centre).
"""

import numpy as np
import pytest

from beam_util import read_dump_positions
from icedem import lattice

STEPS = 1000
HALF = 240    # restart step: inside the breaking window (breaks from step ~200 to ~280)


def _sheet(directory):
    s = lattice.sheet("irregular", 12, 12, 1.0, 0.5, 1.0e8, 0.3, seed=3)
    s.write_data(directory / "sheet.data")
    return s


def _deck(s, data, body):
    c = s.positions.mean(axis=0)
    return f"""
units si
dimension 3
boundary f f f
atom_style bpm/sphere
newton on off
comm_modify vel yes
{data}
neighbor 0.3 bin
pair_style zero 1.5
pair_coeff * *
special_bonds lj 1 1 1 coul 1 1 1
bond_style ice/beam break yes
{s.bond_coeff(sigma_t=2.0e5, tau_s=2.0e5, zeta=0.2)}
fix integrate all nve/bpm/sphere
variable r atom sqrt((x-{c[0]})^2+(y-{c[1]})^2)
variable redge atom v_r>5.0
group edge variable redge
variable rc atom v_r<0.8
group center variable rc
fix clamp edge setforce 0 0 0
variable F equal -150*step
fix push center addforce 0 0 v_F
fix br all ice/beam/breaks
timestep 1.5e-4
thermo_style custom step f_br pe ke
thermo 100
{body}
"""


FINAL = """
write_dump all custom final.dump id x y z modify format float %.17g sort id
dump brk all local 1 breaks.txt f_br[1] f_br[2] f_br[3]
dump_modify brk format float %.17g
run 0
print "NBROKEN $(f_br)"
"""


def _broken(run):
    text = (run.workdir / "breaks.txt").read_text().splitlines()
    start = max(i for i, line in enumerate(text) if line.startswith("ITEM: ENTRIES"))
    return sorted((int(float(a)), int(float(b)), int(float(c)))
                  for a, b, c in (line.split() for line in text[start + 1:] if line.strip()))


def _nbroken(run):
    return int(float(run.log.split("NBROKEN ")[-1].split()[0]))


@pytest.fixture(scope="module")
def sheet_dir(tmp_path_factory):
    d = tmp_path_factory.mktemp("beam-parallel")
    return d, _sheet(d)


def test_same_result_on_1_2_4_ranks(run_mpi, sheet_dir):
    """Positions after 1000 steps agree to 1e-10 relative (of the displacement scale) on 1, 2
    and 4 ranks, and so does the set of broken bonds (which bond, at which step)."""
    d, s = sheet_dir
    deck = _deck(s, f"read_data {d / 'sheet.data'}", f"run {STEPS}\n" + FINAL)
    runs = {n: run_mpi(deck, n, name="sheet") for n in (1, 2, 4)}
    ref = read_dump_positions(runs[1].workdir / "final.dump")
    disp = np.abs(ref[:, 1:] - s.positions).max()
    assert disp > 0.05                                 # the sheet really moved
    broken = _broken(runs[1])
    assert len(broken) >= 5                            # and really broke, during the run
    assert min(b[2] for b in broken) > 0
    assert _nbroken(runs[1]) == len(broken)
    for n in (2, 4):
        other = read_dump_positions(runs[n].workdir / "final.dump")
        assert np.array_equal(other[:, 0], ref[:, 0])
        err = np.abs(other[:, 1:] - ref[:, 1:]).max() / disp
        print(f"{n} ranks vs 1: max position difference / displacement = {err:.2e}, {len(broken)} breaks")
        assert err < 1e-10, (n, err)
        assert _broken(runs[n]) == broken, n
        assert _nbroken(runs[n]) == len(broken)


def test_restart_in_the_middle_of_breaking(run_mpi, sheet_dir):
    """240 steps, write_restart, then 760 more from the restart file on 2 ranks, reproduce both a
    run of 240 + 760 steps without the restart and one uninterrupted run of 1000 steps to 1e-10
    relative (round-off of another decomposition), with the same broken bonds. Breaking is under
    way at step 240 and continues after it.

    Every 'run' starts by recomputing the forces of its first step; the damping forces then see
    the velocities of the last evaluation (the half step, fix ICE/VELOCITIES), as the running
    integrator did. With the full-step velocity instead the restart departed from the
    uninterrupted run by ~1e-6 of the displacement.
    """
    d, s = sheet_dir
    data = f"read_data {d / 'sheet.data'}"
    split = run_mpi(_deck(s, data, f"run {HALF}\nrun {STEPS - HALF}\n" + FINAL), 1, name="split")
    straight = run_mpi(_deck(s, data, f"run {STEPS}\n" + FINAL), 1, name="straight")
    first = run_mpi(_deck(s, data, f"run {HALF}\nwrite_restart half.restart\nprint \"NBROKEN $(f_br)\"\n"),
                    1, name="first")
    n_half = _nbroken(first)
    restart = first.workdir / "half.restart"
    second = run_mpi(_deck(s, f"read_restart {restart}", f"run {STEPS - HALF}\n" + FINAL), 2,
                     name="second")
    a = read_dump_positions(split.workdir / "final.dump")
    b = read_dump_positions(second.workdir / "final.dump")
    c = read_dump_positions(straight.workdir / "final.dump")
    disp = np.abs(a[:, 1:] - s.positions).max()
    print(f"restart vs split run: {np.abs(a[:, 1:] - b[:, 1:]).max() / disp:.2e}; "
          f"vs uninterrupted: {np.abs(c[:, 1:] - b[:, 1:]).max() / disp:.2e}")
    assert np.abs(a[:, 1:] - b[:, 1:]).max() / disp < 1e-10
    assert np.abs(c[:, 1:] - b[:, 1:]).max() / disp < 1e-10
    n_total = _nbroken(split)
    assert 0 < n_half < n_total, "breaking must be under way at the restart and go on after it"
    assert _nbroken(second) == n_total == _nbroken(straight)
    assert _broken(straight) == _broken(split)
    # the bonds broken after the restart are exactly the other run's breaks after the restart step
    late = [x for x in _broken(split) if x[2] > HALF]
    assert _broken(second) == late
    assert n_half + len(late) == n_total


def test_write_data_keeps_broken_bonds_out(lmp, tmp_path, sheet_dir):
    """write_data after breaking: the bond coefficients come back through read_data, and the
    bonds that broke are gone from the file (read_data re-references the rest at the state read:
    documented in docs/bond_ice_beam.md)."""
    d, s = sheet_dir
    deck = _deck(s, f"read_data {d / 'sheet.data'}", f"run 500\nwrite_data {tmp_path / 'out.data'}\n")
    lmp.commands_string(deck)
    nbroken = int(lmp.extract_fix("br", 0, 0))
    assert nbroken > 0
    text = (tmp_path / "out.data").read_text()
    assert "Bond Coeffs # ice/beam" in text
    coeff_line = text.split("Bond Coeffs # ice/beam")[1].strip().splitlines()[0]
    assert "section rect" in coeff_line
    nbonds = int(text.split(" bonds\n")[0].splitlines()[-1])
    bonds_section = text.split("\nBonds\n")[1].strip().splitlines()
    bonds_section = [line for line in bonds_section if line.strip() and line.split()[0].isdigit()]
    types = [int(line.split()[1]) for line in bonds_section]
    assert nbonds == len(s.bonds) - nbroken
    assert all(t == 1 for t in types)


def test_2d_beam_same_on_1_and_2_ranks(run_mpi):
    """2D: a 30-disc beam clamped at both ends under a growing central load breaks in bending;
    positions after 1000 steps on 1 and 2 ranks (cut through the middle) agree to 1e-10
    relative, with the same broken bonds."""
    from beam_util import chain_deck
    deck = chain_deck(30, 2, style_args="break yes", coeff="2e5 1e6 0.3") + """
group ends id 1 30
group mid id 15 16
fix clamp ends setforce 0 0 0
variable F equal -400*step
fix push mid addforce 0 v_F 0
fix br all ice/beam/breaks
timestep 2e-5
run 1000
""" + FINAL
    runs = {n: run_mpi(deck, n, name="beam2d") for n in (1, 2)}
    ref = read_dump_positions(runs[1].workdir / "final.dump")
    start = np.stack([np.arange(30.0), np.zeros(30)], axis=1)
    disp = np.abs(ref[:, 1:3] - start).max()
    broken = _broken(runs[1])
    assert disp > 0.01 and len(broken) >= 1
    other = read_dump_positions(runs[2].workdir / "final.dump")
    err = np.abs(other[:, 1:] - ref[:, 1:]).max() / disp
    print(f"2D: 2 ranks vs 1: {err:.2e}, {len(broken)} breaks")
    assert err < 1e-10
    assert _broken(runs[2]) == broken
