"""The two-floe deck (input_decks/two_floe_2d) at a tiny size, and its sweep driver."""

import math
import re

import numpy as np
import pytest

from decks_util import TWO_FLOE_STYLES, require_styles, run_deck_file
from icedem import sweep, two_floe
from icedem.analysis import record as recmod

#: Tiny size: 2 rows through the thickness, floes one flexural length long (2 x 40 particles),
#: pushed 0.2 h at 0.2 m/s after a 0.2 s ramp: past the peak in ~1e4 steps.
TINY = {"nlayers": 2, "Lell": 1.0, "dpush": 0.2, "nout": 20, "vpush": 0.2, "tramp": 0.2}


@pytest.mark.parametrize("name,value,text", [
    ("h", -1.0, "ice thickness h must be > 0"),
    ("vpush", 0.0, "push speed vpush must be > 0"),
    ("nlayers", 1, "nlayers must be >= 2"),
    ("rho_i", 1100.0, "need 0 < rho_i < rho_w (ice must float)"),
    ("nclamp", 999, "the loading blocks (nclamp = 999 columns) must be shorter than the floe"),
    ("core", 0.5, "core must lie in (0, 0.5) particle diameters"),
    ("load", "twist", "load must be push or beam"),
])
def test_bad_deck_variable_stops_before_the_run(tmp_path, name, value, text):
    proc, log = run_deck_file(two_floe.DECK, tmp_path, {name: value})
    assert proc.returncode != 0
    assert f"ERROR: two_floe_2d: {text}" in log
    assert "Created" not in log  # stopped before any atom was made
    assert not (tmp_path / "record.dat").exists()


@pytest.mark.parametrize("name,value", [("h", -0.5), ("vpush", 0), ("dpush", -1), ("E", 0),
                                        ("nlayers", 2.5), ("h", "thick"), ("load", "pull"),
                                        ("core", 0.0), ("xsec", 1.5)])
def test_driver_rejects_bad_variables(name, value):
    with pytest.raises(two_floe.DeckError, match=f"variable {name}|must be a number"):
        two_floe.check_params({name: value})
    if name != "h":  # the sweep sets h itself; any other bad variable stops it before a run
        with pytest.raises(two_floe.DeckError):
            sweep.run_sweep([1.0, 2.0], {name: value}, "/nonexistent/never-made")


def test_driver_cli_bad_variable_exit_code(capsys):
    assert two_floe.main(["run", "--var", "h=-2"]) == 2
    assert "ice thickness h must be > 0" in capsys.readouterr().err


def test_deck_sizes_match_the_driver(tmp_path):
    """The deck's lattice (its own formulas, in LAMMPS) and the driver's (icedem.two_floe) agree:
    particle count, diameter, bond count and the bond modulus that gives the lattice the
    plane-strain modulus E/(1 - nu^2), which the driver finds from the same closed form. Runs
    before any IceDEM style is used."""
    require_styles(*TWO_FLOE_STYLES)
    for n in (2, 3):
        params = {"h": 1.3, "nlayers": n, "Lell": 0.5, "dpush": 1e-4, "tramp": 0.0}
        proc, log = run_deck_file(two_floe.DECK, tmp_path, params)
        summ = two_floe.read_summary(tmp_path / "summary.txt")
        xy, mol, a, bonds = two_floe.lattice(params)
        assert summ["ncol"] * n * 2 == len(xy)
        assert summ["d"] == pytest.approx(a, rel=1e-12)
        assert summ["nbonds"] == len(bonds)
        eb = float(re.search(r"bond modulus ([-+.0-9eE]+) Pa", log).group(1))
        assert eb == pytest.approx(two_floe.bond_modulus(2.0e9, 0.3, 0.1), rel=1e-5)
        # the lattice's modulus with that bond is the plane-strain modulus (per metre of depth)
        assert two_floe.lattice_modulus(eb * 0.1, 0.1) == pytest.approx(2.0e9 / 0.91, rel=1e-5)


@pytest.fixture(scope="module")
def tiny_runs(tmp_path_factory):
    require_styles(*TWO_FLOE_STYLES)
    out = tmp_path_factory.mktemp("two_floe")
    serial = two_floe.run_deck(dict(TINY, h=1.0), out / "np1", nprocs=1)
    par = two_floe.run_deck(dict(TINY, h=1.0), out / "np2", nprocs=2)
    return serial, par


def test_tiny_deck_serial_and_two_ranks(tiny_runs):
    serial, par = tiny_runs
    a = two_floe.read_record(serial / "record.dat")
    b = two_floe.read_record(par / "record.dat")
    assert len(a["step"]) == len(b["step"]) > 10
    res = recmod.analyse(a)
    # before the first bond breaks the runs follow the same trajectory; ranks only change the
    # order of force sums, so the pusher force agrees to round-off amplified over ~1e3 steps
    pre = a["nbroken"] == 0
    np.testing.assert_allclose(b["Fpush_N_per_m"][pre], a["Fpush_N_per_m"][pre],
                               rtol=1e-6, atol=1e-6 * max(1.0, res["F_peak"]))
    for wd in (serial, par):
        assert (wd / "initial.data").exists() and (wd / "summary.txt").exists()


def test_floes_float_at_the_lattice_draft_before_contact(tiny_runs):
    rec = two_floe.read_record(tiny_runs[0] / "record.dat")
    res = recmod.analyse(rec)
    expect = two_floe.draft(1.0, 910.0, 1025.0)
    d = 1.0 / TINY["nlayers"]
    pre = rec["disp_m"] < res["d_contact"]
    assert pre.sum() >= 2
    # columns float exactly at h rho_i/rho_w and the push is horizontal: before contact the mean
    # heave stays within 1e-3 of a row spacing (what is left is bond sag under gravity)
    for key in ("draftL_m", "draftR_m"):
        assert np.max(np.abs(rec[key][pre] - expect)) < 1e-3 * d


def test_no_bond_breaks_before_contact(tiny_runs):
    rec = two_floe.read_record(tiny_runs[0] / "record.dat")
    res = recmod.analyse(rec)
    summ = two_floe.read_summary(tiny_runs[0] / "summary.txt")
    gap = two_floe.DEFAULTS["gap"] * summ["d"]
    # the floe starts at rest and moves with the pusher, so the floes touch when the push has
    # closed the gap; the held end feels it one elastic-wave crossing of the right floe (length
    # Lf, speed sqrt(E/rho_i)) later, within two record intervals
    c = math.sqrt(two_floe.DEFAULTS["E"] / two_floe.DEFAULTS["rho_i"])
    ddisp = np.max(np.diff(rec["disp_m"]))
    assert gap - ddisp <= res["d_contact"] <= gap + TINY["vpush"] * summ["Lf"] / c + 2 * ddisp
    assert res["broken_before_contact"] == 0
    assert np.all(rec["nbroken"][rec["disp_m"] <= max(gap, res["d_contact"])] == 0)
    assert rec["nbroken"][-1] > 0  # bonds do break later, so the check above is not empty


def test_tiny_deck_pushes_past_its_peak_within_the_overlap_bound(tiny_runs):
    """The push goes past the peak (the force falls below half of it), and the largest overlap
    that fix ice/guard measured over the run stays below the bound the core law promises
    (2 core particle diameters = 4 core radii, docs/pair_ice_contact.md)."""
    rec = two_floe.read_record(tiny_runs[0] / "record.dat")
    res = recmod.analyse(rec)
    summ = two_floe.read_summary(tiny_runs[0] / "summary.txt")
    assert res["d_peak"] < rec["disp_m"][-1]
    assert rec["Fpush_N_per_m"][-1] < 0.5 * res["F_peak"]
    assert summ["overlap_bound_r"] == pytest.approx(4 * two_floe.DEFAULTS["core"])
    assert rec["overlap_max_r"].max() == pytest.approx(summ["overlap_max_r"], rel=1e-5)  # %.6g
    assert 0 < summ["overlap_max_r"] < summ["overlap_bound_r"]


def test_energy_budget_closes_before_failure(tiny_runs):
    rec = two_floe.read_record(tiny_runs[0] / "record.dat")
    pre = (rec["nbroken"] == 0) & (rec["Win_J_per_m"] > 0)
    # dissipation (drag + damping) is a balance: it must not be negative beyond the round-off of
    # the running-average work integral (1e-3 of the work in)
    assert np.all(rec["Ediss_J_per_m"][pre] > -1e-3 * rec["Win_J_per_m"][pre].max())


MECHANISMS = ("Dcontact_damping_J_per_m", "Dcontact_tangential_J_per_m", "Dcrushing_J_per_m",
              "Dbond_damping_J_per_m", "Dbroken_bonds_J_per_m", "Ddrag_J_per_m")


def test_energy_budget_by_mechanism_closes_until_the_first_break(tiny_runs):
    """The record's balance (work in minus the change of elastic, potential and kinetic energy)
    against what compute ice/energy counts per mechanism. Before the first break the gap is
    velocity Verlet's own energy error, which does not grow: at most (omega dt)^2/4 of the
    stored elastic energy, omega dt = 2 dtfactor for the stiffest bond mode (dt = dtfactor x
    2/omega; docs/compute_ice_energy.md). Measured: 0.38 J against 207 J of work in, 0.013 of
    that bound. The crushing the push causes shows in its own term."""
    rec = two_floe.read_record(tiny_runs[0] / "record.dat")
    parts = sum(rec[m] for m in MECHANISMS)
    np.testing.assert_allclose(parts, rec["Dtotal_J_per_m"], rtol=1e-8, atol=1e-6)
    pre = rec["nbroken"] == 0
    assert pre.sum() > 10
    gap = rec["Ediss_J_per_m"] - rec["Dtotal_J_per_m"]
    omega_dt = 2 * two_floe.DEFAULTS["dtfactor"]
    assert np.abs(gap[pre]).max() <= omega_dt ** 2 / 4 * rec["Eelastic_J_per_m"][pre].max()
    assert rec["Dcrushing_J_per_m"][pre][-1] > 0.1 * rec["Win_J_per_m"][pre].max()


def test_energy_budget_by_mechanism_closes_over_the_whole_push(tiny_runs):
    """Past the failure too: within Verlet's bound on the largest stored elastic energy, and
    below 1e-3 of the work in (4.8e-4 measured). Before a sliding spring carried the Coulomb
    force alone, one interfloe contact held spring energy against its dashpot and the gap was
    8e-3 of the work in (docs/pair_ice_contact.md, "Friction")."""
    rec = two_floe.read_record(tiny_runs[0] / "record.dat")
    gap = np.abs(rec["Ediss_J_per_m"] - rec["Dtotal_J_per_m"]).max()
    omega_dt = 2 * two_floe.DEFAULTS["dtfactor"]
    assert gap <= omega_dt ** 2 / 4 * rec["Eelastic_J_per_m"].max()
    assert gap <= 1e-3 * rec["Win_J_per_m"].max()
    # the tangential term no longer falls (it fell by 279 J/m then); what is left is a dip of
    # the dashpot's trapezoidal work at a stick-slip switch (0.075 J/m measured, of 235)
    tangential = rec["Dcontact_tangential_J_per_m"]
    assert np.diff(tangential).min() >= -1e-3 * tangential[-1]


@pytest.fixture(scope="module")
def tiny_sweep(tmp_path_factory):
    require_styles(*TWO_FLOE_STYLES)
    out = tmp_path_factory.mktemp("sweep")
    params = dict(TINY, ndump=200)
    results = sweep.run_sweep([0.5, 1.0, 2.0], params, out, jobs=2, progress=lambda s: None)
    fit = sweep.postprocess(results, out, params, progress=lambda s: None)
    return out, results, fit


def test_peak_force_rises_with_thickness(tiny_sweep):
    _, results, _ = tiny_sweep
    peaks = [r["F_peak"] for r in results]
    assert all(b > a for a, b in zip(peaks, peaks[1:])), peaks


def test_fitted_kic_in_the_justified_range(tiny_sweep):
    _, results, fit = tiny_sweep
    p = two_floe.DEFAULTS
    hs = np.array([r["h"] for r in results])
    x = hs ** 1.5
    # Bounds on each peak force per width: at least the bending failure of an edge-loaded beam
    # (eccentricity h/2: sigma_t = F/h + 6 F (h/2)/h^2 = 4 F/h, so F >= sigma_t h / 4; /10 for the
    # lattice's stress concentrations), at most every facing contact at its plastic cap
    # (sigma_p h) with a factor 3 for inertia. K_Ic = sum(F x)/sum(x^2) inherits the bounds.
    lo = np.sum(p["sigma_t"] * hs / 10 * x) / np.sum(x * x)
    hi = np.sum(3 * p["sigma_p"] * hs * x) / np.sum(x * x)
    assert lo < fit["K_Ic"] < hi, (lo, fit["K_Ic"], hi)
    assert fit["K_Ic_stderr"] < fit["K_Ic"]


def test_sweep_writes_its_files(tiny_sweep):
    out, results, _ = tiny_sweep
    for name in ("sweep.csv", "kic_params.json", "force_displacement.png",
                 "strength_thickness.png", "broken_bonds.png", "energy_budget.png"):
        assert (out / name).stat().st_size > 0, name
    assert any(out.glob("stages_h*.png"))
    from icedem.analysis import fit as fitmod
    doc = fitmod.read_params(out / "kic_params.json")
    assert math.isfinite(doc["K_Ic"]) and doc["K_Ic"] > 0


def test_dumps_open_in_mdanalysis_with_their_bonds(tmp_path):
    """With dumps on, the deck writes its intact bonds every frame (dump local, for OVITO); the
    data file and the particle dump open as one MDAnalysis Universe in the deck's coordinates."""
    from icedem.analysis import readers
    require_styles(*TWO_FLOE_STYLES)
    wd = two_floe.run_deck(dict(TINY, h=1.0, nframes=4), tmp_path / "dumps", nprocs=1)
    summary = two_floe.read_summary(wd / "summary.txt")
    counts = []
    with open(wd / "bonds.dump") as fh:
        for line in fh:
            if line.startswith("ITEM: NUMBER OF ENTRIES"):
                counts.append(int(next(fh)))
    # every bond once (not once per owner), and the broken ones gone by the last frame
    assert counts[0] == summary["nbonds"]
    rec = two_floe.read_record(wd / "record.dat")
    assert counts[-1] == summary["nbonds"] - rec["nbroken"][-1] < counts[0]
    u = readers.universe(wd / "dump.lammpstrj", wd / "initial.data")
    assert len(u.bonds) == summary["nbonds"]
    first = next(readers.frames(u))
    # true coordinates: the lowest row sits half a row spacing above the floe's bottom, at the
    # deck's draft below the water line y = 0 (plain MDAnalysis would put it at the box bottom,
    # shrink-wrapped and moving)
    s = 1.0 / TINY["nlayers"]
    assert first["xy"][:, 1].min() == pytest.approx(-summary["draft_expected"] + 0.5 * s, abs=0.01 * s)
