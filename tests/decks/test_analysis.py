"""Post-processing on synthetic data: K_Ic fit, parameter file, record analysis, MDAnalysis
readers and snapshots, and the --help of every command-line step."""

import json
import subprocess

import numpy as np
import pytest

from icedem import env, two_floe
from icedem.analysis import fit as fitmod
from icedem.analysis import readers, record, snapshots

PY = env.ROOT / "scripts" / "python-ice"


def test_fit_recovers_an_exact_power_law():
    h = np.array([0.5, 1.0, 1.5, 2.0, 3.0])
    res = fitmod.fit_kic(h, 2.5e5 * h ** 1.5)
    assert res["K_Ic"] == pytest.approx(2.5e5, rel=1e-12)
    assert res["K_Ic_stderr"] < 1e-9 * 2.5e5
    assert res["free_exponent"] == pytest.approx(1.5, abs=1e-10)


def test_fit_uncertainty_matches_the_scatter():
    rng = np.random.default_rng(1)
    h = np.linspace(0.5, 3.0, 6)
    ks = []
    errs = []
    for _ in range(400):
        f = 1e5 * h ** 1.5 + 1e4 * rng.standard_normal(len(h))  # equal scatter, as the fit assumes
        r = fitmod.fit_kic(h, f)
        ks.append(r["K_Ic"])
        errs.append(r["K_Ic_stderr"])
    # the standard error estimates the spread of K over repeated noisy sweeps; over 400 sweeps of
    # 6 points the mean estimate and the observed spread agree within 10 % (the sampling error
    # of a standard deviation from 400 samples is ~4 %, s^2 is unbiased, so compare its root mean)
    assert np.std(ks) == pytest.approx(np.sqrt(np.mean(np.square(errs))), rel=0.1)
    assert np.mean(ks) == pytest.approx(1e5, rel=0.01)


def test_linear_law_gives_exponent_one():
    h = np.array([0.5, 1.0, 2.0, 3.0])
    res = fitmod.fit_kic(h, 7e5 * h)
    assert res["free_exponent"] == pytest.approx(1.0, abs=1e-10)
    assert res["max_rel_residual"] > 0.05  # h^(3/2) does not fit a linear law


def test_params_file_round_trip_and_errors(tmp_path):
    fit = fitmod.fit_kic([1.0, 2.0], [1e5, 2.83e5])
    path = fitmod.write_params(tmp_path / "k.json", fit)
    assert fitmod.read_params(path)["K_Ic"] == pytest.approx(fit["K_Ic"])
    with pytest.raises(fitmod.ParamsError, match="does not exist"):
        fitmod.read_params(tmp_path / "missing.json")
    (tmp_path / "bad.json").write_text("{not json")
    with pytest.raises(fitmod.ParamsError, match="not valid JSON"):
        fitmod.read_params(tmp_path / "bad.json")
    (tmp_path / "neg.json").write_text(json.dumps({"format": fitmod.PARAMS_FORMAT, "K_Ic": -3}))
    with pytest.raises(fitmod.ParamsError, match="K_Ic must be a number > 0"):
        fitmod.read_params(tmp_path / "neg.json")
    (tmp_path / "fmt.json").write_text(json.dumps({"K_Ic": 3}))
    with pytest.raises(fitmod.ParamsError, match="format"):
        fitmod.read_params(tmp_path / "fmt.json")


def synthetic_record():
    d = np.linspace(0, 1.0, 201)
    f = np.where(d < 0.05, 0.0, np.where(d < 0.3, (d - 0.05) * 4e6, 2e5))
    nb = np.where(d < 0.25, 0, np.where(d < 0.3, 3, np.round((d - 0.3) * 100) + 3))
    zeros = np.zeros_like(d)
    return {"step": np.arange(len(d)) * 10.0, "disp_m": d, "Fpush_N_per_m": f, "Fhold_N_per_m": f,
            "nbroken": nb, "Win_J_per_m": np.cumsum(f) * 0.005, "Eelastic_J_per_m": zeros,
            "dEpot_J_per_m": zeros, "Ekin_J_per_m": zeros, "Ediss_J_per_m": zeros,
            "draftL_m": zeros + 0.8, "draftR_m": zeros + 0.8}


def test_record_analysis_finds_peak_and_stages():
    res = record.analyse(synthetic_record())
    assert res["F_peak"] == pytest.approx(1e6, rel=0.02)
    assert res["d_peak"] == pytest.approx(0.3, abs=0.006)
    assert res["F_post"] == pytest.approx(2e5)
    assert res["d_contact"] == pytest.approx(0.055, abs=0.006)
    assert res["d_first_break"] == pytest.approx(0.25, abs=0.006)
    assert res["d_peak"] < res["d_rubble"] < res["d_end"]
    pts = record.stage_points(res)
    assert list(pts) == ["elastic loading", "first failure", "rafting or ridging", "rubble"]
    assert res["d_contact"] <= pts["elastic loading"] < pts["first failure"]


def test_record_file_round_trip(tmp_path):
    rec = synthetic_record()
    keys = list(rec)
    rows = np.column_stack([rec[k] for k in keys])
    (tmp_path / "record.dat").write_text("# " + " ".join(keys) + "\n"
                                         + "\n".join(" ".join(f"{v:.10g}" for v in r) for r in rows))
    back = two_floe.read_record(tmp_path / "record.dat")
    np.testing.assert_allclose(back["Fpush_N_per_m"], rec["Fpush_N_per_m"], rtol=1e-9)


def write_dump(path, xy, radius, brk, steps):
    with open(path, "w") as fh:
        for s in steps:
            fh.write(f"ITEM: TIMESTEP\n{s}\nITEM: NUMBER OF ATOMS\n{len(xy)}\n")
            fh.write("ITEM: BOX BOUNDS ss ss pp\n-1 20\n-2 1\n-0.5 0.5\n")
            fh.write("ITEM: ATOMS id type mol x y z vx vy radius v_brk\n")
            for k in range(len(xy)):
                m = 1 if k < len(xy) // 2 else 2
                fh.write(f"{k + 1} {m} {m} {xy[k, 0] + 0.01 * s} {xy[k, 1]} 0 0 0 {radius} {brk[k]}\n")


def test_mdanalysis_readers_and_snapshot(tmp_path):
    params = {"h": 1.0, "nlayers": 3, "Lell": 0.25}
    data = two_floe.write_data_file(tmp_path / "floes.data", params)
    xy, mol, d, bonds = two_floe.lattice(params)
    u = readers.data_universe(data)
    ncol = 8  # round(0.25 ell / a), ell = 11.617 m, a = 2/(3 sqrt 3) m
    assert u.atoms.n_atoms == len(xy) == 2 * 3 * ncol
    # hexagonal lattice of 3 rows: ncol - 1 bonds along each row, 2 ncol - 1 between two rows
    assert len(u.bonds) == len(bonds) == 2 * (3 * (ncol - 1) + 2 * (2 * ncol - 1))
    np.testing.assert_allclose(np.sort(u.atoms.positions[:, 1]), np.sort(xy[:, 1]), atol=1e-5)
    dump = tmp_path / "dump.lammpstrj"
    brk = np.arange(len(xy)) % 3
    write_dump(dump, xy, 0.5 * d, brk, [0, 100])
    frames = list(readers.frames(readers.universe(dump, data, timestep=0.01)))
    assert [f["step"] for f in frames] == [0, 100]
    assert [f["time"] for f in frames] == [0.0, 1.0]
    # MDAnalysis moves the box corner to the origin; universe() puts LAMMPS coordinates back
    np.testing.assert_allclose(frames[1]["xy"][:, 0], xy[:, 0] + 1.0, atol=1e-4)
    np.testing.assert_allclose(frames[0]["v_brk"], brk)
    out = snapshots.render(data, dump, tmp_path / "snap.png", steps=[0, 100], titles=["a", "b"],
                           timestep=0.01)
    assert out.stat().st_size > 1000


@pytest.mark.parametrize("module", ["icedem.two_floe", "icedem.sweep", "icedem.floe_scale",
                                    "icedem.analysis.readers", "icedem.analysis.record",
                                    "icedem.analysis.fit", "icedem.analysis.snapshots"])
def test_every_step_has_help(module):
    proc = subprocess.run([str(PY), "-m", module, "--help"], capture_output=True, text=True,
                          timeout=60)
    assert proc.returncode == 0, proc.stderr
    assert "usage:" in proc.stdout
