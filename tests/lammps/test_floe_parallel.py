"""pair_style ice/floe on 1 and 2 ranks, across restarts and data files."""

import numpy as np

from contact_util import match_atoms, read_dump
from floe_util import DT, E, K_IC, MU, NU, R, ZETA, field_deck, floe_deck


def test_floe_field_same_on_1_and_2_ranks(run_mpi):
    """Failures and ridging (radius and thickness change) agree on 1 and 2 ranks."""
    one = run_mpi(field_deck(1000), nprocs=1, name="field")
    two = run_mpi(field_deck(1000), nprocs=2, name="field")
    a = read_dump(one.workdir / "pos.txt")
    b = match_atoms(read_dump(one.workdir / "start.txt"), a, read_dump(two.workdir / "start.txt"),
                    read_dump(two.workdir / "pos.txt"))
    assert one.thermo()[-1]["c_p[2]"] > 0, "no contact failed: the test would not see ridging"
    assert np.abs(a[:, 6] - 1.0).max() > 1e-3, "no floe thickened"
    # round-off only (sums in different neighbour order): 1e-10 relative, as for the pile
    assert len(a) == len(b) == 24
    assert np.abs(a[:, 1:3] - b[:, 1:3]).max() <= 1e-10 * 594
    assert np.abs(a[:, 5:7] - b[:, 5:7]).max() <= 1e-10 * np.abs(a[:, 5:7]).max()


def test_floe_restart_mid_run_reproduces_uninterrupted_run(tmp_path):
    """The failed state, slip offsets, ridged radii and thicknesses survive write_restart /
    read_restart: 500 + 500 steps equal 1000 steps to round-off."""
    from icedem import env
    straight = field_deck(1000).replace("pos.txt", str(tmp_path / "a.txt")).replace(
        "start.txt", str(tmp_path / "s.txt"))
    lmp = env.lammps(quiet=True)
    lmp.commands_string(straight)
    assert lmp.extract_compute("p", 0, 1)[1] > 0
    lmp.close()
    first = field_deck(500).split("write_dump all custom pos.txt")[0].replace(
        "start.txt", str(tmp_path / "s2.txt"))
    lmp = env.lammps(quiet=True)
    lmp.commands_string(first + f"write_restart {tmp_path / 'f.restart'}\n")
    lmp.close()
    lmp = env.lammps(quiet=True)
    lmp.commands_string(f"""
newton off
read_restart {tmp_path / 'f.restart'}
comm_modify vel yes
fix th all property/atom d_thickness ghost yes
neighbor 2 bin
fix 1 all nve/sphere disc
timestep {DT}
compute p all pair ice/floe
run 500
write_dump all custom {tmp_path / 'b.txt'} id xu yu vx vy radius d_thickness modify sort id format float %.17g
""")
    lmp.close()
    a, b = read_dump(tmp_path / "a.txt"), read_dump(tmp_path / "b.txt")
    assert np.abs(a[:, 1:3] - b[:, 1:3]).max() <= 1e-10 * 594
    assert np.abs(a[:, 5:7] - b[:, 5:7]).max() <= 1e-12 * np.abs(a[:, 5:7]).max()


def test_floe_data_file_keeps_coefficients(lmp, tmp_path):
    lmp.commands_string(floe_deck(1.0, 2 * R) + f"run 0\nwrite_data {tmp_path / 'f.data'} pair ij\n")
    text = (tmp_path / "f.data").read_text()
    assert "PairIJ Coeffs # ice/floe" in text
    row = next(line for line in text.splitlines() if line.startswith("1 1 "))
    assert [float(v) for v in row.split()[2:]] == [E, NU, MU, K_IC, ZETA]
