"""Deck builders and readers shared by the ice/contact and ice/floe tests."""

import math

import numpy as np

RHO_ICE = 900.0


def sphere_mass(radius, rho=RHO_ICE):
    return rho * 4.0 / 3.0 * math.pi * radius ** 3


def header(dimension=3, boundary="f f f", box="-5 5 -5 5 -5 5", ntypes=1, extra=""):
    """units si, newton off, ghost velocities: what both pair styles need."""
    return f"""
units si
dimension {dimension}
atom_style sphere
atom_modify map array
boundary {boundary}
newton off
comm_modify vel yes
region box block {box}
create_box {ntypes} box {extra}
"""


def pile_deck(steps=1000, pair="ice/contact", pair_args="rolling 0.05",
              coeff="1e7 0.3 0.5 2e5 0.3", nx=6, nz=7, write=None, restart_at=None,
              dump="pos.txt", start="start.txt"):
    """A rubble pile: nx*nx*nz spheres (r = 0.25 m) falling and colliding on a frozen layer.

    Spheres start just touching on a simple cubic lattice with scrambled velocities of about
    0.5 m/s (a formula of position, so every rank count gets the same start), periodic in x, y.
    """
    text = f"""
units si
dimension 3
atom_style sphere
atom_modify map array
boundary p p f
newton off
comm_modify vel yes
lattice sc 0.5
region box block 0 {nx} 0 {nx} -1 {nz + 6}
create_box 2 box
region base block 0 {nx} 0 {nx} -0.1 0.1
create_atoms 2 region base
region fill block 0 {nx} 0 {nx} 0.9 {nz + 0.1}
create_atoms 1 region fill
set group all diameter 0.5
set group all density {RHO_ICE}
group mobile type 1
variable vx atom 0.5*sin(13.0*x+7.0*y+3.0*z)
variable vy atom 0.5*cos(11.0*x+5.0*y+2.0*z)
variable vz atom 0.5*sin(5.0*x+17.0*y+11.0*z)
velocity mobile set v_vx v_vy v_vz
pair_style {pair} {pair_args}
pair_coeff * * {coeff}
neighbor 0.05 bin
neigh_modify every 1 delay 0 check yes
fix 1 mobile nve/sphere
fix g mobile gravity 9.81 vector 0 0 -1
timestep 2e-4
compute p all pair {pair}
thermo_style custom step ke c_p[1] c_p[2] c_p[3]
thermo 100
"""
    if restart_at is not None:
        text += f"run {restart_at}\nwrite_restart {write}\n"
        return text
    text += (f"write_dump all custom {start} id x y z modify sort id format float %.17g\n"
             f"run {steps}\nwrite_dump all custom {dump} id x y z vx vy vz modify sort id format float %.17g\n")
    return text


def restart_continue_deck(restart_file, steps, dump="pos.txt"):
    return f"""
newton off
read_restart {restart_file}
comm_modify vel yes
group mobile type 1
neighbor 0.05 bin
neigh_modify every 1 delay 0 check yes
fix 1 mobile nve/sphere
fix g mobile gravity 9.81 vector 0 0 -1
timestep 2e-4
compute p all pair ice/contact
thermo_style custom step ke c_p[1] c_p[2] c_p[3]
run {steps}
write_dump all custom {dump} id x y z vx vy vz modify sort id format float %.17g
"""


def read_dump(path):
    """Per-atom rows (id x y z vx vy vz) of a write_dump file, sorted by id."""
    lines = open(path).read().splitlines()
    start = next(k for k, line in enumerate(lines) if line.startswith("ITEM: ATOMS")) + 1
    data = np.array([[float(v) for v in line.split()] for line in lines[start:] if line.strip()])
    return data[np.argsort(data[:, 0])]


def match_atoms(start_a, final_a, start_b, final_b):
    """Rows of final_b reordered to the atoms of final_a: atom IDs from create_atoms depend on
    the rank count, so atoms are matched by their (lattice) start positions instead."""
    key = {tuple(np.round(row[1:], 6)): row[0] for row in start_b}
    id_b = np.array([key[tuple(np.round(row[1:], 6))] for row in start_a])
    index_b = {int(i): k for k, i in enumerate(final_b[:, 0])}
    rows = final_b[[index_b[int(i)] for i in id_b]]
    assert np.array_equal(start_a[:, 0], final_a[:, 0])
    return rows


# ---------------------------------------------------------------------------------------------
# Benchmark (not a test): contact evaluations per second of ice/contact against the engine's
# pair_style granular (hooke + mindlin history friction) on the same dense pile.
#   scripts/python-ice tests/lammps/contact_util.py [steps] [repeats]

def bench_deck(style, steps, mu=0.5, sigma_p=1e5, newton="off"):
    """4000 spheres (r = 0.25 m) on an fcc lattice whose neighbour distance 0.495 m is below
    the diameter: every sphere is in 12 contacts (24000 in all), periodic, small velocities."""
    if style == "ice/contact":
        pair = (f"pair_style ice/contact\npair_coeff * * 1e7 0.3 {mu} {sigma_p} 0.3\n")
    else:
        # the same law: k_n = E R* = 1.25e6, eta_n = 2 zeta sqrt(k_n m*) = 3641, k_t = 0.8235 k_n
        pair = ("pair_style granular\n"
                f"pair_coeff * * hooke 1.25e6 3641 tangential mindlin 1.03e6 1.0 {mu}\n")
    return f"""
units si
atom_style sphere
atom_modify map array
boundary p p p
newton {newton}
comm_modify vel yes
lattice fcc 0.70
region box block 0 10 0 10 0 10
create_box 1 box
create_atoms 1 box
set group all diameter 0.5
set group all density 900
variable vx atom 0.05*sin(13.0*x+7.0*y+3.0*z)
variable vy atom 0.05*cos(11.0*x+5.0*y+2.0*z)
variable vz atom 0.05*sin(5.0*x+17.0*y+11.0*z)
velocity all set v_vx v_vy v_vz
{pair}
neighbor 0.02 bin
neigh_modify every 1 delay 0 check yes
fix 1 all nve/sphere
timestep 2e-4
run {steps}
"""


BENCH_CONTACTS = 24000


def bench(steps=500, repeats=3):
    """Min over repeats of the user CPU time of 'steps' steps minus that of a 0-step run (the
    machine is shared, so wall time is noise); returns {config: (seconds, Mcontact-evals/s)}."""
    import resource
    import tempfile

    from icedem import deck
    configs = {
        "ice/contact mu=0.5 sigma_p=1e5": ("ice/contact", 0.5, 1e5, "off"),
        "ice/contact mu=0.5 sigma_p=0": ("ice/contact", 0.5, 0, "off"),
        "ice/contact mu=0 sigma_p=1e5": ("ice/contact", 0.0, 1e5, "off"),
        "ice/contact mu=0 sigma_p=0": ("ice/contact", 0.0, 0, "off"),
        "granular hooke+mindlin newton off": ("granular", 0.5, 0, "off"),
        "granular hooke+mindlin newton on": ("granular", 0.5, 0, "on"),
    }

    def cpu(text):
        with tempfile.TemporaryDirectory() as tmp:
            before = resource.getrusage(resource.RUSAGE_CHILDREN).ru_utime
            deck.run("bench", tmp, text=text, log="none")
            return resource.getrusage(resource.RUSAGE_CHILDREN).ru_utime - before

    best = {}
    for _ in range(repeats):
        for name, (style, mu, sp, newton) in configs.items():
            t = cpu(bench_deck(style, steps, mu, sp, newton)) - cpu(bench_deck(style, 0, mu, sp, newton))
            best[name] = min(best.get(name, float("inf")), t)
    return {name: (t, BENCH_CONTACTS * steps / t / 1e6) for name, t in best.items()}


if __name__ == "__main__":
    import sys
    args = [int(a) for a in sys.argv[1:]]
    results = bench(*args)
    ref = results["granular hooke+mindlin newton off"][1]
    for name, (t, rate) in results.items():
        print(f"{name:40s} {t:7.3f} s  {rate:7.2f} M contact-evals/s  ratio to granular(newton off) {rate / ref:5.2f}")
