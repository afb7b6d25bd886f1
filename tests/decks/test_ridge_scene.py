"""input_decks/ridge_3d's scene as the deck builds it (write_scene 1: the data file, no run), and
the deck's refusals of bad input.

The facts: the sheet's mass per plan area is rho_i h; the rigid floe's face, measured from its
particles, slopes at 30°; nothing overlaps at the start but bonded neighbours (which are not
contacts); the edge profile has the requested rms amplitude; the bonds are the first lattice
shell; the deck's default beam width gives the plate's D.
"""

import math

import numpy as np
import pytest
from scipy.spatial import cKDTree

from icedem import deck, lattice
from icedem.ridge import runs

RHO_I, RHO_W = 920.0, 1010.0


def build(tmp_path, **variables):
    """The deck's scene for ``variables`` (tiny sizes by default) as arrays from its data file."""
    base = dict(runs.variables_for(4.0, "tiny"), write_scene=1)
    base.update(variables)
    result = deck.run("ridge_3d", tmp_path, base, check=True)
    assert "scene written" in result.log
    text = (tmp_path / "ridge_scene.data").read_text().splitlines()
    start = text.index("Atoms # bpm/sphere") + 2
    atoms = []
    for line in text[start:]:
        if not line.strip():
            break
        atoms.append([float(v) for v in line.split()[:8]])
    atoms = np.array(atoms)
    bonds_at = text.index("Bonds") + 2
    bonds = []
    for line in text[bonds_at:]:
        if not line.strip():
            break
        bonds.append([int(v) for v in line.split()[2:4]])
    ids = atoms[:, 0].astype(int)
    index = {i: k for k, i in enumerate(ids)}
    bonds = np.array([[index[i], index[j]] for i, j in bonds])
    return {"type": atoms[:, 2].astype(int), "d": atoms[:, 3], "density": atoms[:, 4],
            "pos": atoms[:, 5:8], "bonds": bonds, "log": result.log}


@pytest.fixture(scope="module")
def scene(tmp_path_factory):
    return build(tmp_path_factory.mktemp("scene"))


def sheet_mass(s):
    d = s["d"][s["type"] == 1]
    return s["density"][s["type"] == 1] * math.pi / 6.0 * d**3


def test_mass_per_area_is_the_plates(scene):
    """Every sheet particle carries rho_i h times its share of the plan area between the side
    ice (the inner faces of the walls' particles), a per row."""
    t, pos, d = scene["type"], scene["pos"], scene["d"]
    wall_y = np.unique(np.round(pos[t == 3, 1], 9))
    assert len(wall_y) == 2
    r_wall = 0.5 * d[t == 3][0]
    width = (wall_y[1] - r_wall) - (wall_y[0] + r_wall)
    rows = len(np.unique(np.round(pos[t == 1, 1] / (0.5 * math.sqrt(3) * 0.95))))
    assert width == pytest.approx(4.0, abs=0.5 * math.sqrt(3) * 0.95)     # L rounded to whole rows
    m = sheet_mass(scene)
    assert np.allclose(m, m[0], rtol=1e-12)
    assert m[0] * rows / (0.95 * width) == pytest.approx(RHO_I * 0.95, rel=1e-9)


def test_rigid_face_slopes_at_30_degrees(scene):
    """A straight line through the centres of the face's fine particles, in the x-z plane."""
    t, pos, d = scene["type"], scene["pos"], scene["d"]
    face = (t == 2) & (d < 0.3 * 0.95)
    assert face.sum() > 50
    slope, _ = np.polyfit(pos[face, 0], pos[face, 2], 1)
    assert math.degrees(math.atan(-slope)) == pytest.approx(30.0, abs=2.0)
    # the face spans the floe's depth, 2h: from its top to its bottom
    assert pos[face, 2].max() - pos[face, 2].min() == pytest.approx(2 * 0.95 - d[face][0], abs=0.3)


def test_no_initial_overlaps(scene):
    """No two particles overlap, bonded neighbours aside (not contacts); frozen pairs aside."""
    t, pos, r = scene["type"], scene["pos"], 0.5 * scene["d"]
    pairs = cKDTree(pos).query_pairs(1.35 * 0.95, output_type="ndarray")
    ice = (t[pairs[:, 0]] == 1) | (t[pairs[:, 1]] == 1)
    pairs = pairs[ice]
    bonded = {tuple(sorted(b)) for b in scene["bonds"].tolist()}
    free = np.array([tuple(p) not in bonded for p in pairs.tolist()])
    gap = np.linalg.norm(pos[pairs[:, 0]] - pos[pairs[:, 1]], axis=1) - r[pairs[:, 0]] - r[pairs[:, 1]]
    assert gap[free].min() >= 0.0
    # the jittered diameter keeps bonded neighbours from overlapping too
    assert gap[~free].min() >= -1e-9


def test_bonds_are_the_first_lattice_shell(scene):
    """Bonds join the pairs within 1.35 a and only those; no pair lies in the gap between the
    first shell (<= a + 2 sqrt(2) jitter a) and the second (>= sqrt(3) a - 2 sqrt(2) jitter a),
    and an interior particle has 6."""
    a, jitter = 0.95, 0.05
    sheet = np.nonzero(scene["type"] == 1)[0]
    pos = scene["pos"][sheet]
    pairs = cKDTree(pos).query_pairs(1.35 * a, output_type="ndarray")
    assert len(scene["bonds"]) == len(pairs)
    dist = np.linalg.norm(pos[pairs[:, 0]] - pos[pairs[:, 1]], axis=1)
    assert dist.max() <= a * (1 + 2 * math.sqrt(2) * jitter)
    second = cKDTree(pos).query_pairs(math.sqrt(3) * a * 0.8, output_type="ndarray")
    d2 = np.linalg.norm(pos[second[:, 0]] - pos[second[:, 1]], axis=1)
    assert not np.any((d2 > 1.35 * a) & (d2 < math.sqrt(3) * a - 2 * math.sqrt(2) * jitter * a))
    count = np.bincount(scene["bonds"].ravel(), minlength=scene["type"].size)[sheet]
    y, x = pos[:, 1], pos[:, 0]
    interior = (y > y.min() + 0.5) & (y < y.max() - 0.5) & (x > x.min() + 1.5) & (x < x.max() - 3.0)
    assert interior.sum() > 5 and np.all(count[interior] == 6)


def test_edge_profile_has_the_requested_amplitude(tmp_path):
    """Without jitter, the front particle of each row lies within one spacing a behind the
    profile, so the rms of the row fronts about their mean is the profile's rms amplitude up to
    that sampling (a/2); a straight edge (amplitude 0) has its row fronts within a/2."""
    a = 0.95
    for amp, sub in ((2.0, "rough"), (0.0, "straight")):
        s = build(tmp_path / sub, L=30.0, jitter=0.0, edge_amp=amp, edge_corr=3.0)
        pos = s["pos"][s["type"] == 1]
        rows = np.round(pos[:, 1], 6)
        fronts = np.array([pos[rows == y, 0].max() for y in np.unique(rows)])
        rms = fronts.std()
        assert rms == pytest.approx(amp, abs=0.5 * a)
        if amp == 0.0:
            assert np.ptp(fronts) <= 0.5 * a + 1e-9


def test_default_beam_width_gives_the_plates_bending_stiffness():
    """The deck's default W is the driver's (icedem.lattice) to 1e-3, and the hexagonal lattice
    with that section has the plate's D to 1e-3."""
    W = deck.defaults("ridge_3d")["W"]
    params = runs.DeckParams()
    assert W == pytest.approx(params.section_width(), rel=1e-3)
    E, nu, h, a = params.E, params.nu, params.h, params.a
    G = E / (2 * (1 + nu))
    EI, GJ = E * W * h**3 / 12, G * lattice.rect_torsion_constant(W, h)
    D_lattice = 2 / (math.sqrt(3) * a) * (9 / 8 * EI + 3 / 8 * GJ)
    assert D_lattice / lattice.plate_stiffness(E, nu, h) == pytest.approx(1.0, abs=1e-3)


@pytest.mark.parametrize("h", [0.5, 1.5])
def test_a_thickness_scales_the_lattice_and_its_step(h):
    """The thickness series' deck: a = h, dt/a and W/a as at the deck's 0.95 m (so every
    stability limit sqrt(m/k) keeps its ratio to dt), and the plate's D at the new h to 1e-3."""
    base, params = runs.DeckParams(), runs.DeckParams.for_thickness(h)
    assert (params.h, params.a) == (h, h)
    assert params.dt / params.a == pytest.approx(base.dt / base.a, rel=1e-12)
    W = params.section_width()
    assert W / params.a == pytest.approx(base.section_width() / base.a, rel=1e-6)
    G = params.E / (2 * (1 + params.nu))
    EI, GJ = params.E * W * h**3 / 12, G * lattice.rect_torsion_constant(W, h)
    D_lattice = 2 / (math.sqrt(3) * h) * (9 / 8 * EI + 3 / 8 * GJ)
    assert D_lattice / lattice.plate_stiffness(params.E, params.nu, h) == pytest.approx(1.0, abs=1e-3)
    with pytest.raises(ValueError, match="thickness must be positive"):
        runs.DeckParams.for_thickness(0.0)


@pytest.mark.parametrize("variables, message", [
    (dict(L=0.0), "h, a, L and sheet_len must be positive"),
    (dict(L=-3.0), "h, a, L and sheet_len must be positive"),
    (dict(sheet_len=3.0, active_len=3.0), "cannot feed delta"),
    (dict(depth=2.0), "too shallow for delta"),
    (dict(resume=1, restart_file="no_such.restart"), "restart file no_such.restart"),
    (dict(side="walls"), "side must be ice or periodic"),
])
def test_bad_input_stops_with_a_clear_message(tmp_path, variables, message):
    base = dict(runs.variables_for(4.0, "tiny"), **variables)
    result = deck.run("ridge_3d", tmp_path, base, check=False)
    assert result.returncode != 0
    errors = [line for line in result.log.splitlines() if line.startswith("ERROR: ridge_3d")]
    assert errors and message in errors[0]
