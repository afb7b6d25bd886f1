"""pair_style ice/contact and ice/floe keep every keyword through write_restart / read_restart,
without re-issuing pair_style (docs/design.md, "Continued runs and restarts").

Each scene runs once straight and once through a restart file read back in a fresh instance; the
two must end bit for bit alike (one rank, the same arithmetic, except where a rebuilt neighbour list sums contacts in another
order: then to round-off). A control with the keyword at its
default shows that the scene depends on it, so a keyword lost on restart would fail the test.
"""

import math

import numpy as np
import pytest

from conftest import lammps_error
from contact_util import header, pile_deck, read_dump, restart_continue_deck


def _positions(lmp):
    n = lmp.extract_global("nlocal")
    ids = np.array(lmp.numpy.extract_atom("id")[:n])
    order = np.argsort(ids)
    return np.hstack([lmp.numpy.extract_atom(k)[:n][order] for k in ("x", "v", "omega")])


# ---- ice/contact --------------------------------------------------------------------------------

CONTACT_ARGS = "rolling 0.07 maxpartner 9 dtcheck no"


def _pile_final(make_lmp, tmp_path, name, pair_args, restart_at=None):
    dump = tmp_path / f"{name}.txt"
    if restart_at is None:
        make_lmp().commands_string(pile_deck(steps=200, nx=3, nz=3, pair_args=pair_args, dump=str(dump),
                                             start=str(tmp_path / f"{name}-start.txt")))
    else:
        restart = tmp_path / f"{name}.restart"
        make_lmp().commands_string(pile_deck(nx=3, nz=3, pair_args=pair_args, restart_at=restart_at,
                                             write=str(restart)))
        lmp = make_lmp()
        lmp.commands_string(restart_continue_deck(str(restart), 200 - restart_at, dump=str(dump)))
        assert lmp.numpy.extract_fix("ICE_CONTACT_HISTORY", 1, 2).shape[1] == 9 * 7    # maxpartner 9
    return read_dump(dump)


def test_contact_keywords_survive_restart(make_lmp, tmp_path):
    """A 3 x 3 x 3 rubble pile with friction, plastic limit and rolling resistance: 100 steps,
    restart, 100 steps equal 200 steps straight; without 'rolling' the run differs by far."""
    straight = _pile_final(make_lmp, tmp_path, "straight", CONTACT_ARGS)
    restarted = _pile_final(make_lmp, tmp_path, "restarted", CONTACT_ARGS, restart_at=100)
    control = _pile_final(make_lmp, tmp_path, "control", "maxpartner 9 dtcheck no")
    dev, dev_control = np.abs(restarted - straight).max(), np.abs(control - straight).max()
    print(f"ice/contact: restart vs straight {dev:.3e}; without rolling {dev_control:.3e}")
    # the restarted run builds its neighbour list afresh and sums contact forces in another order:
    # round-off (5e-14 m seen), growing in the chaotic pile; 1e-10 of the 4.5 m pile is far below
    # the control's departure
    assert dev <= 1e-10 * 4.5
    assert dev_control > 1e-6


def test_contact_dtcheck_no_survives_restart(make_lmp, tmp_path):
    """With 'dtcheck no' from the restart file a step above the critical contact step runs one
    step; the same restart written with the default stops."""
    restart = {}
    for args in ("", "dtcheck no"):
        restart[args] = tmp_path / f"dt{len(args)}.restart"
        make_lmp().commands_string(pile_deck(nx=3, nz=3, pair_args=args, restart_at=0, write=str(restart[args])))
    body = "comm_modify vel yes\ngroup mobile type 1\nfix 1 mobile nve/sphere\ntimestep 0.1\nrun 1\n"
    make_lmp().commands_string(f"newton off\nread_restart {restart['dtcheck no']}\n" + body)
    msg = lammps_error(make_lmp(), f"newton off\nread_restart {restart['']}\n" + body)
    assert "exceeds the critical contact step" in msg


def _discs(pair_args):
    """2D: two discs (r = 0.5 m) pressed together past the plastic limit, whose contact area
    depends on the 2D thickness."""
    return header(dimension=2, boundary="f f p", box="-3 3 -3 3 -0.5 0.5") + f"""
create_atoms 1 single -0.49 0 0
create_atoms 1 single 0.49 0 0
set type 1 diameter 1.0
set type 1 density/disc 900
pair_style ice/contact {pair_args}
pair_coeff 1 1 1e8 0.3 0.5 1e5 0.3
neighbor 0.1 bin
"""


def test_contact_thickness_survives_restart(make_lmp, tmp_path):
    """The 2D keyword 'thickness 0.3' comes back: the capped normal force after read_restart
    equals the one before, and differs from the default thickness (2 min(r_i, r_j))."""
    restart = tmp_path / "discs.restart"
    before = make_lmp()
    before.commands_string(_discs("thickness 0.3") + f"run 0\nwrite_restart {restart}\n")
    f_before = before.numpy.extract_atom("f")[:2].copy()
    after = make_lmp()
    after.commands_string(f"newton off\nread_restart {restart}\ncomm_modify vel yes\nrun 0\n")
    f_after = after.numpy.extract_atom("f")[:2]
    default = make_lmp()
    default.commands_string(_discs("") + "run 0\n")
    f_default = default.numpy.extract_atom("f")[:2]
    print(f"2D contact force: {f_before[0, 0]:.6g} N/m before, {f_after[0, 0]:.6g} after the restart, "
          f"{f_default[0, 0]:.6g} with the default thickness")
    assert abs(f_before[0, 0]) > 0.0
    assert np.array_equal(f_after, f_before)
    assert abs(f_default[0, 0] - f_before[0, 0]) > 0.1 * abs(f_before[0, 0])


# ---- ice/floe -----------------------------------------------------------------------------------

R = 50.0
H = 1.0
FLOE_ARGS = "rho_w 1025 rho_i 900 g 9.81 ridging yes heal 2.0 maxpartner 7 dtcheck no"


def _floes(pair_args):
    """Two 50 m floes meeting obliquely at 0.1 m/s: they touch after about 25 steps, the
    contact fails at once and then slides as a ridging, healing slip surface."""
    return header(dimension=2, boundary="f f p", box="-300 300 -300 300 -1 1") + f"""
fix th all property/atom d_thickness ghost yes
create_atoms 1 single 0 0 0
create_atoms 1 single {2 * R - 0.1} 5 0
set type 1 diameter {2 * R}
set type 1 mass {900 * math.pi * R * R * H}
set type 1 d_thickness {H}
group b id 2
velocity b set -0.1 0 0
pair_style ice/floe {pair_args}
pair_coeff 1 1 1e9 0.3 0.5 1e6 0.3
""" + FLOE_RUN


FLOE_RUN = """
neighbor 1 bin
fix 1 all nve/sphere disc
fix 2 all enforce2d
timestep 0.01
compute p all pair ice/floe
thermo_style custom step c_p[1] c_p[2]
"""


def _floe_state(lmp):
    n = lmp.extract_global("nlocal")
    order = np.argsort(np.array(lmp.numpy.extract_atom("id")[:n]))
    radius = np.array(lmp.numpy.extract_atom("radius")[:n])[order]
    return np.hstack([_positions(lmp), radius[:, None]])


@pytest.mark.parametrize("args", [FLOE_ARGS, FLOE_ARGS.replace("heal 2.0", "soften no width 0.1 exponent 1.2")])
def test_floe_keywords_survive_restart(make_lmp, tmp_path, args):
    """100 steps, restart, 100 steps equal 200 steps straight, with the contact failed before
    the restart; with the defaults of ridging, heal (and soften, width, exponent) instead the run
    differs by far."""
    straight = make_lmp()
    straight.commands_string(_floes(args) + "run 200\n")
    ref = _floe_state(straight)

    restart = tmp_path / "floes.restart"
    first = make_lmp()
    first.commands_string(_floes(args) + f"run 100\nwrite_restart {restart}\n")
    assert first.extract_compute("p", 0, 1)[1] == 1.0, "the contact must have failed before the restart"
    second = make_lmp()
    second.commands_string(f"newton off\nread_restart {restart}\ncomm_modify vel yes\n"
                           "fix th all property/atom d_thickness ghost yes\n" + FLOE_RUN + "run 100\n")
    got = _floe_state(second)
    control = make_lmp()
    control.commands_string(_floes("rho_w 1025 rho_i 900 g 9.81 maxpartner 7 dtcheck no") + "run 200\n")
    dev, dev_control = np.abs(got - ref).max(), np.abs(_floe_state(control) - ref).max()
    print(f"ice/floe: restart vs straight {dev:.3e}; without ridging and heal {dev_control:.3e}")
    assert dev == 0.0
    assert dev_control > 1e-6
    assert second.numpy.extract_fix("ICE_FLOE_HISTORY", 1, 2).shape[1] == 7 * 9    # maxpartner 7
