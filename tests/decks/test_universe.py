"""icedem.analysis.readers.universe: dumps read through MDAnalysis in the deck's own coordinates
(MDAnalysis's LAMMPS dump reader moves each frame's box corner to the origin) and times in s."""

import numpy as np
import pytest

from icedem.analysis import readers

DT = 0.01

# boundary s s m: the box shrink-wraps around the atoms, so its corner moves every frame; the
# region is offset from the origin in every direction
DECK = """
units si
dimension 3
atom_style sphere
atom_modify map array
boundary {boundary}
region box block 3 9 -4 2 10 14
create_box 1 box
create_atoms 1 single 5.9 0.5 12 units box
create_atoms 1 single 7.0 -1.0 11 units box
create_atoms 1 single 4.0 1.0 13 units box
set group all diameter 0.5 density 900
velocity all set 0.3 -0.2 0.1
fix 1 all nve/sphere
timestep {dt}
write_data {dir}/u.data
dump d all custom 10 {dir}/u.dump id type mass x y z vx
dump_modify d sort id
run 50
"""


@pytest.mark.parametrize("boundary", ["s s m", "f f f"])
@pytest.mark.parametrize("with_data", [True, False])
def test_universe_positions_are_the_deck_positions(lmp, tmp_path, boundary, with_data):
    lmp.commands_string(DECK.format(boundary=boundary, dt=DT, dir=tmp_path))
    x_end = np.asarray(lmp.numpy.extract_atom("x"))[np.argsort(lmp.numpy.extract_atom("id"))]
    data = tmp_path / "u.data" if with_data else None
    u = readers.universe(tmp_path / "u.dump", data, timestep=DT)
    frames = list(readers.frames(u))
    assert [f["step"] for f in frames] == [0, 10, 20, 30, 40, 50]
    assert [f["time"] for f in frames] == pytest.approx([0.0, 0.1, 0.2, 0.3, 0.4, 0.5], rel=1e-12)
    # MDAnalysis keeps float32 positions: 2 ulp of |x| <= 14 m is 2e-6 m
    np.testing.assert_allclose(frames[-1]["xyz"], x_end[:, :3], rtol=0, atol=2e-6)
    np.testing.assert_allclose(frames[0]["xyz"][0], [5.9, 0.5, 12.0], rtol=0, atol=2e-6)
    # the atom moves at (0.3, -0.2, 0.1) m/s: 0.5 s later it is 0.15 m further along x
    assert frames[-1]["xyz"][0, 0] - frames[0]["xyz"][0, 0] == pytest.approx(0.15, abs=2e-6)
    assert frames[-1]["vx"][0] == pytest.approx(0.3)


def test_universe_reads_dt_from_the_log_beside_the_dump(make_lmp, tmp_path):
    lmp = make_lmp("-log", str(tmp_path / "log.lammps"))
    lmp.commands_string(DECK.format(boundary="s s m", dt=0.025, dir=tmp_path))
    lmp.close()
    u = readers.universe(tmp_path / "u.dump", tmp_path / "u.data")
    assert u.trajectory[-1].time == pytest.approx(50 * 0.025)


def test_universe_without_timestep_or_log_is_an_error(lmp, tmp_path):
    lmp.commands_string(DECK.format(boundary="s s m", dt=DT, dir=tmp_path))
    with pytest.raises(ValueError, match="pass timestep"):
        readers.universe(tmp_path / "u.dump")


def test_plain_mdanalysis_shifts_the_box_corner(lmp, tmp_path):
    """The reason for universe(): MDAnalysis alone reads z = 12 as 12 - zlo = 2 here."""
    import MDAnalysis as mda
    lmp.commands_string(DECK.format(boundary="f f f", dt=DT, dir=tmp_path))
    u = mda.Universe(str(tmp_path / "u.dump"), format="LAMMPSDUMP", topology_format="LAMMPSDUMP")
    assert u.trajectory[0].positions[0, 2] == pytest.approx(2.0, abs=1e-5)
