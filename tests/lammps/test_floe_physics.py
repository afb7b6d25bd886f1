"""pair_style ice/floe inside LAMMPS: compressive failure at K_Ic h^1.5, the post-failure
slip surface, volume-conserving ridging, healing, parallel agreement (docs/pair_ice_floe.md)."""

import math

import numpy as np
import pytest

from conftest import lammps_error
from contact_util import header, match_atoms, read_dump

E = 1e9
NU = 0.3
MU = 0.5
K_IC = 1e6
ZETA = 0.3
RHO_W, RHO_I, G = 1025.0, 900.0, 9.81
R = 50.0
V = 1e-3
DT = 0.01


def floe_deck(h, x2, pair_args="", coeff=None, v=(-V, 0.0), extra="", y2=0.0):
    coeff = coeff or f"{E} {NU} {MU} {K_IC} {ZETA}"
    return header(dimension=2, boundary="f f p", box="-300 300 -300 300 -1 1") + f"""
fix th all property/atom d_thickness ghost yes
create_atoms 1 single 0 0 0
create_atoms 1 single {x2} {y2} 0
set type 1 diameter {2 * R}
set type 1 mass {RHO_I * math.pi * R * R * h}
set type 1 d_thickness {h}
group a id 1
group b id 2
pair_style ice/floe rho_w {RHO_W} rho_i {RHO_I} g {G} {pair_args}
pair_coeff 1 1 {coeff}
neighbor 1 bin
fix m b move linear {v[0]} {v[1]} 0
timestep {DT}
compute p all pair ice/floe
thermo_style custom step c_p[1] c_p[2] c_p[3]
{extra}
"""


def lens_area(r1, r2, d):
    if d >= r1 + r2:
        return 0.0
    x1 = (d * d + r1 * r1 - r2 * r2) / (2 * d)
    x2 = d - x1
    a = math.sqrt(max(0.0, r1 * r1 - x1 * x1))
    return r1 * r1 * math.acos(x1 / r1) + r2 * r2 * math.acos(x2 / r2) - d * a


def push(lmp, nsteps):
    """Step one at a time; per step: force on the frozen floe a, positions, failed count."""
    rows = []
    for _ in range(nsteps):
        lmp.command("run 1 pre no post no")
        x = lmp.numpy.extract_atom("x")
        f = lmp.numpy.extract_atom("f")[0]
        rows.append((-f[0], -f[1], x[1, 0] - x[0, 0], x[1, 1] - x[0, 1],
                     lmp.extract_compute("p", 0, 1)[1]))
    return np.array(rows)


@pytest.mark.parametrize("h,oblique", [(0.5, False), (1.0, False), (2.0, False), (1.0, True)])
def test_compressive_failure_at_threshold_then_slip_surface(lmp, h, oblique):
    """||f|| stays below K_Ic h^1.5 and fails when it reaches it: the largest intact force lies
    within one step's force increment (k_n |v| dt, the dashpot force being constant) below the
    threshold. After failure |f_n| <= sigma_n A_overlap and |f_t| <= mu |f_n|."""
    fc = K_IC * h ** 1.5
    kn = E * h
    vel = (-V * math.cos(0.5), -V * math.sin(0.5)) if oblique else (-V, 0.0)
    gap = 0.001
    x2, y2 = (2 * R + gap) * -vel[0] / V, (2 * R + gap) * -vel[1] / V
    lmp.commands_string(floe_deck(h, x2, v=vel, y2=y2) + "run 0\n")
    nsteps = int((fc / kn + gap) / V / DT) + 400
    rows = push(lmp, nsteps)
    fmag = np.hypot(rows[:, 0], rows[:, 1])
    failed = rows[:, 4]
    k = int(np.argmax(failed > 0))
    assert failed[k] == 1 and np.all(failed[k:] == 1), "the contact did not fail and stay failed"
    intact = fmag[:k]
    assert intact.max() < fc
    assert intact.max() > fc - 1.01 * kn * V * DT - 1e-9 * fc
    sigma_n = RHO_I * G * h * (1 - RHO_I / RHO_W)
    for fx, fy, dx, dy, _ in rows[k:]:
        d = math.hypot(dx, dy)
        n = np.array([dx, dy]) / d
        fvec = -np.array([fx, fy])          # force on b, along +n when compressive
        fn = fvec @ n
        ft = np.linalg.norm(fvec - fn * n)
        cap = sigma_n * lens_area(R, R, d)
        assert abs(fn) <= cap * (1 + 1e-9) + 1e-6
        assert ft <= MU * abs(fn) * (1 + 1e-9) + 1e-6
    # the post-failure load is far below the intact strength: the contact has weakened
    assert fmag[k:].max() < 0.1 * fc
    if oblique:
        assert np.max(np.abs(rows[:k, 1])) > 0.0      # friction carried load before failure


def test_ridging_conserves_ice_volume(lmp):
    """Three floes pressed together with 'ridging yes': sum(pi r^2 h) stays constant to 1e-10
    relative while the middle floe thickens and shrinks."""
    h = 1.0
    lmp.commands_string(header(dimension=2, boundary="f f p", box="-300 300 -300 300 -1 1") + f"""
fix th all property/atom d_thickness ghost yes
create_atoms 1 single -100.0 0 0
create_atoms 1 single 0 0 0
create_atoms 1 single 100.0 0 0
set type 1 diameter {2 * R}
set type 1 mass {RHO_I * math.pi * R * R * h}
set type 1 d_thickness {h}
group left id 1
group right id 3
pair_style ice/floe rho_w {RHO_W} rho_i {RHO_I} g {G} ridging yes
pair_coeff 1 1 {E} {NU} {MU} 1e4 {ZETA}
neighbor 1 bin
fix 1 all nve/sphere disc
fix ml left move linear 0.5 0 0
fix mr right move linear -0.5 0 0
timestep {DT}
compute p all pair ice/floe
thermo_style custom step c_p[1] c_p[2]
run 0
""")

    def volume():
        r = lmp.numpy.extract_atom("radius")[:3]
        t = lmp.numpy.extract_atom("d_thickness")[:3]
        return float(np.sum(math.pi * r * r * t)), r.copy(), t.copy()

    v0, r0, t0 = volume()
    lmp.command("run 3000")
    v1, r1, t1 = volume()
    assert lmp.extract_compute("p", 0, 1)[1] == 2, "the contacts did not fail"
    assert np.all(t1 > t0 * 1.01) and np.all(r1 < r0)
    assert abs(v1 / v0 - 1.0) < 1e-10


def test_healing_restores_the_intact_contact(lmp):
    """'heal tau': a failed contact held still is intact again after tau, not before."""
    h, tau = 1.0, 5.0
    lmp.commands_string(floe_deck(h, 2 * R - 1e-3, pair_args=f"heal {tau}",
                                  coeff=f"{E} {NU} {MU} 1e5 {ZETA}", v=(0.0, 0.0)) + "run 1\n")
    assert lmp.extract_compute("p", 0, 1)[1] == 1, "the contact should fail at once"
    lmp.command(f"run {int(0.5 * tau / DT)}")
    assert lmp.extract_compute("p", 0, 1)[1] == 1
    lmp.command(f"run {int(0.6 * tau / DT)}")
    assert lmp.extract_compute("p", 0, 1)[0] == 1 and lmp.extract_compute("p", 0, 1)[1] == 0


def test_intact_floe_contact_is_linear_in_e_h(lmp):
    """Before failure f = E h_min delta (Damsgaard et al. 2018 k_n = E h_min); single() agrees."""
    h = 0.7
    delta = 1e-4
    lmp.commands_string(floe_deck(h, 2 * R - delta, v=(0.0, 0.0),
                                  extra="compute pl all pair/local p1 p3 p5 cutoff radius\n")
                        + "run 0\n")
    f = lmp.numpy.extract_atom("f")
    assert f[1, 0] == pytest.approx(E * h * delta, rel=1e-9)
    local = lmp.numpy.extract_compute("pl", 2, 2)
    assert local[0] == pytest.approx([E * h * delta, delta, 0.0], rel=1e-9)


def field_deck(steps):
    """24 floes on a converging velocity field: failures, ridging across rank boundaries."""
    return header(dimension=2, boundary="p p p", box="0 594 0 396 -1 1") + f"""
fix th all property/atom d_thickness ghost yes
lattice sq 99.0
region fill block 0 5.5 0 3.5 -0.5 0.5
create_atoms 1 region fill
set type 1 diameter 100.0
set type 1 mass {RHO_I * math.pi * 2500.0}
set type 1 d_thickness 1.0
variable vx atom 0.2*sin(2*PI*x/594)
variable vy atom 0.15*cos(2*PI*y/396+1.0)
velocity all set v_vx v_vy 0
pair_style ice/floe rho_w {RHO_W} rho_i {RHO_I} g {G} ridging yes
pair_coeff 1 1 {E} {NU} {MU} 2e5 {ZETA}
neighbor 2 bin
write_dump all custom start.txt id x y z modify sort id format float %.17g
fix 1 all nve/sphere disc
timestep {DT}
compute p all pair ice/floe
thermo_style custom step c_p[1] c_p[2] c_p[3]
run {steps}
write_dump all custom pos.txt id xu yu vx vy radius d_thickness modify sort id format float %.17g
"""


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


@pytest.mark.parametrize("args,text", [
    ("", "needs the hydrostatic parameters"),
    ("rho_w 1025 rho_i 900", "needs the hydrostatic parameters"),
    ("rho_w 1025 rho_i 1100 g 9.81", "must be below the water density"),
    ("rho_w -1 rho_i 900 g 9.81", "rho_w must be > 0, got -1"),
    ("rho_w 1025 rho_i 900 g 9.81 heal -1", "heal time tau must be >= 0"),
    ("rho_w 1025 rho_i 900 g 9.81 ridging", "keyword 'ridging' needs a value"),
    ("rho_w 1025 rho_i 900 g 9.81 bogus 1", "unknown keyword 'bogus'"),
])
def test_bad_pair_style_floe(lmp, args, text):
    lmp.commands_string(header(dimension=2, boundary="f f p", box="-300 300 -300 300 -1 1"))
    assert text in lammps_error(lmp, f"pair_style ice/floe {args}\n")


@pytest.mark.parametrize("coeff,text", [
    ("1 1 1e9 0.3 0.5 1e6", "pair_coeff needs 7 arguments 'I J E nu mu K_Ic zeta', got 6"),
    ("1 1 -1e9 0.3 0.5 1e6 0.3", "Young's modulus E must be > 0"),
    ("1 1 1e9 0.3 0.5 -1e6 0.3", "fracture toughness K_Ic must be >= 0"),
    ("1 1 1e9 0.3 -0.5 1e6 0.3", "friction coefficient mu must be >= 0"),
])
def test_bad_pair_coeff_floe(lmp, coeff, text):
    lmp.commands_string(header(dimension=2, boundary="f f p", box="-300 300 -300 300 -1 1")
                        + f"pair_style ice/floe rho_w {RHO_W} rho_i {RHO_I} g {G}\n")
    assert text in lammps_error(lmp, f"pair_coeff {coeff}\n")


def test_missing_thickness_is_an_error(lmp):
    text = floe_deck(1.0, 2 * R).replace("fix th all property/atom d_thickness ghost yes\n", "")
    text = text.replace("set type 1 d_thickness 1.0\n", "")
    msg = lammps_error(lmp, text + "run 0\n")
    assert "needs the per-atom floe thickness" in msg and "d_thickness" in msg


def test_zero_thickness_is_an_error(lmp):
    msg = lammps_error(lmp, floe_deck(1.0, 2 * R).replace("set type 1 d_thickness 1.0\n", "")
                       + "run 0\n")
    assert "every floe needs d_thickness > 0" in msg


def test_floe_needs_2d(lmp):
    lmp.commands_string(header() + """
fix th all property/atom d_thickness ghost yes
create_atoms 1 single 0 0 0
set type 1 diameter 1.0
set type 1 density 900
set type 1 d_thickness 1.0
pair_style ice/floe rho_w 1025 rho_i 900 g 9.81
pair_coeff 1 1 1e9 0.3 0.5 1e6 0.3
""")
    assert "is for 2D runs only" in lammps_error(lmp, "run 0\n")


def test_floe_needs_newton_off(lmp):
    text = floe_deck(1.0, 2 * R).replace("newton off", "newton on")
    assert "requires newton_pair off" in lammps_error(lmp, text + "run 0\n")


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


def test_floe_time_step_check(lmp):
    """k_n = E h = 1e9 N/m on 7e6 kg floes: dt_crit = 2/omega ~ 0.07 s; dt = 1 s is refused."""
    text = floe_deck(1.0, 2 * R).replace(f"timestep {DT}", "timestep 1.0")
    msg = lammps_error(lmp, text + "run 0\n")
    assert "exceeds the critical contact step" in msg and "dtcheck no" in msg


def test_floe_data_file_keeps_coefficients(lmp, tmp_path):
    lmp.commands_string(floe_deck(1.0, 2 * R) + f"run 0\nwrite_data {tmp_path / 'f.data'} pair ij\n")
    text = (tmp_path / "f.data").read_text()
    assert "PairIJ Coeffs # ice/floe" in text
    row = next(line for line in text.splitlines() if line.startswith("1 1 "))
    assert [float(v) for v in row.split()[2:]] == [E, NU, MU, K_IC, ZETA]
