"""ice/contact in parallel and across restarts (docs/pair_ice_contact.md).

A rubble pile of 288 spheres (36 frozen) with friction, plastic limit and rolling resistance,
1000 steps: the contact history is exercised (hundreds of contacts, many plastic or sliding).
"""

import numpy as np
import pytest

from contact_util import match_atoms, pile_deck, read_dump, restart_continue_deck

# Forces are summed in neighbour-list order, which differs between decompositions: the runs
# agree to round-off (~1e-13 m seen), so 1e-10 relative to the pile height is a safe bound that
# any real history or ghost bug (errors of order the overlap, 1e-3 m) breaks by far.
TOL = 1e-10


@pytest.fixture(scope="module")
def serial_reference(tmp_path_factory):
    from icedem import env
    work = tmp_path_factory.mktemp("pile1")
    lmp = env.lammps(quiet=True)
    lmp.commands_string(pile_deck(steps=1000, dump=str(work / "pos.txt"), start=str(work / "start.txt")))
    counts = [lmp.extract_compute("p", 0, 1)[k] for k in range(3)]
    lmp.close()
    return read_dump(work / "pos.txt"), counts, read_dump(work / "start.txt")


def test_pile_exercises_the_history(serial_reference):
    _, (ncontact, nplastic, nsliding), _ = serial_reference
    assert ncontact > 200 and nplastic > 20 and nsliding > 20


def test_pile_same_on_1_2_4_ranks(run_mpi):
    """All three runs go through mpirun (run_mpi only), so make test-cluster repeats this on the
    Open MPI build; 2 and 4 ranks are compared with 1 rank, atoms matched by start position."""
    serial = run_mpi(pile_deck(steps=1000), nprocs=1, name="pile")
    ref, start = read_dump(serial.workdir / "pos.txt"), read_dump(serial.workdir / "start.txt")
    scale = np.abs(ref[:, 1:4]).max()
    vscale = np.abs(ref[:, 4:7]).max()
    for nprocs in (2, 4):
        run = run_mpi(pile_deck(steps=1000), nprocs=nprocs, name="pile")
        got = match_atoms(start, ref, read_dump(run.workdir / "start.txt"), read_dump(run.workdir / "pos.txt"))
        assert np.abs(got[:, 1:4] - ref[:, 1:4]).max() <= TOL * scale, nprocs
        # a sliding contact's spring is reset to carry the Coulomb force alone, so a round-off
        # difference that flips one contact between sticking and sliding moves its spring by
        # gamma_t v_t / k_t: the velocities of this frictional pile part faster than its
        # positions (2.2e-8 of the largest velocity at 4 ranks after 1000 steps, 1.6e-10 with
        # the earlier reset -(f_t + gamma_t v_t)/k_t; docs/pair_ice_contact.md, "Friction")
        assert np.abs(got[:, 4:7] - ref[:, 4:7]).max() <= 1e-7 * vscale, nprocs


def test_restart_mid_run_reproduces_uninterrupted_run(tmp_path, serial_reference):
    """500 steps, write_restart, read_restart in a fresh instance, 500 more: the same state
    as 1000 steps straight, contact history included. Wiping the history at the restart
    instead changes the result far beyond the tolerance, so the check is sharp."""
    from icedem import env
    ref = serial_reference[0]
    restart = tmp_path / "pile.restart"
    lmp = env.lammps(quiet=True)
    lmp.commands_string(pile_deck(restart_at=500, write=str(restart)))
    lmp.close()

    results = {}
    for wipe in (False, True):
        lmp = env.lammps(quiet=True)
        dump = tmp_path / f"pos-{wipe}.txt"
        text = restart_continue_deck(str(restart), 500, dump=str(dump))
        head, tail = text.split("run 500\n")
        lmp.commands_string(head + "run 0\n")
        store = lmp.numpy.extract_fix("ICE_CONTACT_HISTORY", 1, 2)
        assert np.count_nonzero(store[:, 0]) > 100, "the restart carried no contact history"
        if wipe:
            store[:, :] = 0.0
        lmp.commands_string("run 500\n" + tail)
        lmp.close()
        results[wipe] = read_dump(dump)
    scale = np.abs(ref[:, 1:4]).max()
    assert np.abs(results[False][:, 1:4] - ref[:, 1:4]).max() <= TOL * scale
    assert np.abs(results[True][:, 1:4] - ref[:, 1:4]).max() > 1e3 * TOL * scale


def test_restart_keeps_pair_settings_and_coefficients(tmp_path, lmp):
    """Coefficients and keywords come back from the restart file; write_data writes them."""
    restart = tmp_path / "c.restart"
    lmp.commands_string(pile_deck(restart_at=0, write=str(restart), pair_args="rolling 0.07 maxpartner 9",
                                  coeff="2e7 0.25 0.45 3e5 0.2"))
    lmp.command("clear")
    lmp.commands_string(f"newton off\nread_restart {restart}\nwrite_data {tmp_path / 'c.data'} pair ij\n")
    text = (tmp_path / "c.data").read_text()
    assert "PairIJ Coeffs # ice/contact" in text
    row = next(line for line in text.splitlines() if line.startswith("1 1 "))
    assert [float(v) for v in row.split()[2:]] == [2e7, 0.25, 0.45, 3e5, 0.2]
    lmp.commands_string("comm_modify vel yes\nrun 0\n")
    width = lmp.numpy.extract_fix("ICE_CONTACT_HISTORY", 1, 2).shape[1]
    assert width == 9 * 7      # maxpartner 9 came back: 9 slots of tag + 6 values


def test_data_file_round_trip(tmp_path, lmp):
    """write_data (pair ii) then read_data reproduces the contact forces of the original run.

    Elastic, frictionless coefficients: a data file carries no contact history, so only then
    are the forces a function of the positions alone."""
    data = tmp_path / "p.data"
    lmp.commands_string(pile_deck(restart_at=200, write=str(tmp_path / "x.restart"),
                                  coeff="2e7 0.25 0 0 0"))
    lmp.commands_string("unfix g\nrun 0\n")
    n = lmp.extract_global("nlocal")
    f0 = lmp.numpy.extract_atom("f")[:n][np.argsort(lmp.numpy.extract_atom("id")[:n])].copy()
    lmp.command(f"write_data {data} pair ii")
    text = data.read_text()
    assert "Pair Coeffs # ice/contact" in text
    lmp.commands_string(f"""
clear
units si
atom_style sphere
atom_modify map array
newton off
comm_modify vel yes
boundary p p f
pair_style ice/contact
read_data {data}
neighbor 0.05 bin
run 0
""")
    n = lmp.extract_global("nlocal")
    f1 = lmp.numpy.extract_atom("f")[:n][np.argsort(lmp.numpy.extract_atom("id")[:n])]
    assert np.abs(f0).max() > 1.0, "no contact forces to compare"
    assert np.allclose(f1, f0, rtol=1e-12, atol=1e-9 * np.abs(f0).max())
