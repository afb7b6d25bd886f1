"""The benchmark scenes, as LAMMPS input text.

Each scene has a preparation deck, run once per invocation, that writes a data file, and bench
decks that read it: so every variant of a scene (the engine's built-in style, the IceDEM style,
the IceDEM style with a feature switched off) starts from the same configuration. All decks use
``units si``, ``newton off`` and ``comm_modify vel yes``, as the pair styles require.

Counting (what "evaluations" means):
- bonds: ``compute nbond/atom`` summed over all atoms, divided by two, at the start and the end
  of the timed run (bond type > 0 only, so broken bonds are not counted). One bond evaluation is
  one bond computed once in one step; with ``newton_bond off`` a bond that crosses a processor
  boundary is computed by both owners, and that duplicate is counted as overhead, not work.
- contacts: ``compute contact/atom`` (pairs with r < r_i + r_j) summed and halved, at the start
  and the end of the timed run; the mean of the two times the steps is the contact evaluations.
  The neighbour pairs the pair style visits per step are reported too ("Total # of neighbors"
  after the run: a half list, newton off, so pairs with a ghost atom count on both ranks).
"""

import math
from dataclasses import dataclass, field

RHO_ICE = 917.0  # kg/m^3, ice density used by every scene


@dataclass
class SheetParams:
    """A single layer of equal spheres on a triangular lattice, periodic in x and y, each joined to
    its six nearest neighbours (three bonds per particle)."""
    scale: float = 1.0
    dimension: int = 3
    d: float = 1.0           # particle diameter = lattice spacing = bond length (m)
    E: float = 1.0e9         # Young's modulus (Pa)
    nu: float = 0.3          # Poisson ratio
    zeta: float = 0.1        # damping ratio of every mode
    strain_break: float = 0.2  # strengths set at 20 % strain: the break test runs, nothing breaks
    v_rms: float = 0.05      # random initial velocity (m/s), so every mode is exercised
    seed: int = 4811

    @property
    def nx(self):
        return max(4, round(100 * math.sqrt(self.scale)))

    @property
    def ny(self):
        return max(2, round(50 * math.sqrt(self.scale)))

    @property
    def natoms(self):
        return 2 * self.nx * self.ny

    # section of the default ice/beam bond: a circle of radius min(r_i, r_j) = d/2
    @property
    def R(self):
        return self.d / 2

    @property
    def A(self):
        return math.pi * self.R ** 2

    @property
    def I(self):
        return math.pi * self.R ** 4 / 4

    @property
    def J(self):
        return math.pi * self.R ** 4 / 2

    @property
    def G(self):
        return self.E / (2 * (1 + self.nu))

    @property
    def mass(self):
        if self.dimension == 2:
            # set density/disc: mass = rho * pi r^2 (per unit thickness)
            return RHO_ICE * math.pi * self.R ** 2
        return RHO_ICE * math.pi * self.d ** 3 / 6

    @property
    def inertia(self):
        return (0.5 if self.dimension == 2 else 0.4) * self.mass * self.R ** 2

    def bpm_coeffs(self):
        """bpm/rotational spring constants mapped from the beam: Kr = EA/L, Ks = 12EI/L^3
        (clamped-clamped Euler-Bernoulli transverse stiffness), Kt = GJ/L, Kb = EI/L; the critical
        values at strain_break; each damping coefficient 2*zeta*sqrt(K*m_eff) with m_eff = m/2 and
        I_eff = I_p/2."""
        L = self.d
        Kr = self.E * self.A / L
        Ks = 12 * self.E * self.I / L ** 3
        Kt = self.G * self.J / L
        Kb = self.E * self.I / L
        s = self.strain_break
        crit = (s * Kr * L, s * Ks * L, s * Kt, s * Kb)
        m_eff, i_eff = self.mass / 2, self.inertia / 2
        gam = (2 * self.zeta * math.sqrt(Kr * m_eff), 2 * self.zeta * math.sqrt(Ks * m_eff),
               2 * self.zeta * math.sqrt(Kt * i_eff), 2 * self.zeta * math.sqrt(Kb * i_eff))
        return dict(Kr=Kr, Ks=Ks, Kt=Kt, Kb=Kb, Fcr=crit[0], Fcs=crit[1], Tct=crit[2],
                    Tcb=crit[3], gr=gam[0], gs=gam[1], gt=gam[2], gb=gam[3])

    @property
    def sigma_t(self):
        return self.strain_break * self.E

    @property
    def tau_s(self):
        return self.strain_break * self.G

    @property
    def dt(self):
        """5 % of the shortest single-bond period estimate 2*pi*sqrt(m/K) over all modes."""
        c = self.bpm_coeffs()
        t = min(math.sqrt(self.mass / c["Kr"]), math.sqrt(self.mass / c["Ks"]),
                math.sqrt(self.inertia / c["Kt"]), math.sqrt(self.inertia / c["Kb"]))
        return float(f"{0.05 * t:.2e}")

    @property
    def skin(self):
        return 0.1 * self.d

    @property
    def comm_cutoff(self):
        return 2.0 * self.d


@dataclass
class PileParams:
    """Polydisperse spheres poured on a bed of frozen spheres, periodic in x and y, settled under
    gravity in the preparation deck (a dense rubble pile)."""
    scale: float = 1.0
    d_min: float = 0.8
    d_max: float = 1.0
    layers: int = 10
    E: float = 1.0e8
    nu: float = 0.3
    mu: float = 0.5
    restitution: float = 0.5
    sigma_p: float = 1.0e6   # plastic limit for the IceDEM contact (Pa)
    dt: float = 1.0e-4
    settle_steps: int = 2000
    settle_dt: float = 1.0e-3
    settle_gamma: float = 2000.0  # fix viscous during settling only (kg/s)
    seed: int = 5813

    @property
    def n(self):
        return max(3, round(32 * math.sqrt(self.scale)))

    @property
    def natoms(self):
        return self.n * self.n * (self.layers + 1)

    @property
    def zeta(self):
        """Damping ratio of a linear dashpot with this restitution: e = exp(-zeta*pi/sqrt(1-zeta^2))."""
        ln = math.log(self.restitution)
        return -ln / math.sqrt(math.pi ** 2 + ln ** 2)

    @property
    def skin(self):
        return 0.1 * self.d_max

    @property
    def r_star(self):
        """Effective radius R* = R/2 of two particles of the mean diameter."""
        return 0.5 * 0.5 * (0.5 * (self.d_min + self.d_max))

    @property
    def kn(self):
        """ice/contact's k_n = E R*, for the mean particle (granular hooke takes one k_n)."""
        return self.E * self.r_star

    @property
    def ktr(self):
        """k_t / k_n = 2(1 - nu)/(2 - nu), the ratio ice/contact uses."""
        return 2 * (1 - self.nu) / (2 - self.nu)

    @property
    def kt(self):
        return self.ktr * self.kn


def _head(dimension, atom_style, boundary):
    return f"""units si
dimension {dimension}
atom_style {atom_style}
boundary {boundary}
newton off
"""


# --------------------------------------------------------------------------- sheet

def sheet_prep(p: SheetParams, data_file):
    """Lattice, bonds to the six nearest neighbours, written to a data file."""
    zlo, zhi = (-2, 2) if p.dimension == 3 else (-0.5, 0.5)
    boundary = "p p f" if p.dimension == 3 else "p p p"
    density = "density" if p.dimension == 3 else "density/disc"
    return _head(p.dimension, "bpm/sphere", boundary) + f"""comm_modify vel yes cutoff {p.comm_cutoff}
special_bonds lj/coul 0 1 1
lattice custom {p.d} a1 1 0 0 a2 0 {math.sqrt(3):.16f} 0 a3 0 0 1 basis 0 0 0 basis 0.5 0.5 0
region box block 0 {p.nx} 0 {p.ny} {zlo} {zhi}
create_box 1 box bond/types 1 extra/bond/per/atom 6 extra/special/per/atom 8
region sheet block 0 {p.nx} 0 {p.ny} -0.1 0.1
create_atoms 1 region sheet
set group all diameter {p.d}
set group all {density} {RHO_ICE}
pair_style zero {1.2 * p.d}
pair_coeff * *
create_bonds many all all 1 {0.99 * p.d} {1.01 * p.d}
variable vx atom normal(0,{p.v_rms},{p.seed})
variable vy atom normal(0,{p.v_rms},{p.seed + 1})
variable vz atom normal(0,{p.v_rms},{p.seed + 2})
velocity all set v_vx v_vy {"v_vz" if p.dimension == 3 else "NULL"}
write_data {data_file} nocoeff
"""


def sheet_bond_bpm(p: SheetParams, breaking=True):
    c = p.bpm_coeffs()
    coeffs = " ".join(f"{c[k]:.6g}" for k in ("Kr", "Ks", "Kt", "Kb", "Fcr", "Fcs", "Tct", "Tcb",
                                                "gr", "gs", "gt", "gb"))
    brk = "yes" if breaking else "no"
    return f"bond_style bpm/rotational overlay/pair yes smooth no break {brk}\nbond_coeff 1 {coeffs}\n"


def sheet_bond_ice(p: SheetParams, breaking=True, timoshenko=None):
    words = [f"break {'yes' if breaking else 'no'}"]
    if timoshenko is not None:
        words.append(f"timoshenko {'yes' if timoshenko else 'no'}")
    return (f"bond_style ice/beam {' '.join(words)}\n"
            f"bond_coeff 1 {p.E:.6g} {p.nu} {p.sigma_t:.6g} {p.tau_s:.6g} {p.zeta}\n")


def sheet_bench(p: SheetParams, data_file, bond_text, warmup, steps, extra="",
                pair_text="pair_style none\n"):
    boundary = "p p f" if p.dimension == 3 else "p p p"
    nve = "fix integrate all nve/bpm/sphere" + (" disc" if p.dimension == 2 else "")
    return _head(p.dimension, "bpm/sphere", boundary) + f"""comm_modify vel yes cutoff {p.comm_cutoff}
special_bonds lj 1 1 1 coul 1 1 1
read_data {data_file}
neighbor {p.skin} bin
neigh_modify every 1 delay 0 check yes
{pair_text}{bond_text}{extra}{nve}
timestep {p.dt}
""" + _count_and_time("nbond/atom", 2, warmup, steps)


# --------------------------------------------------------------------------- pile

def pile_prep(p: PileParams, data_file):
    """A bed of frozen spheres (type 2) and layers of type-1 spheres above it, settled with the
    built-in granular model (Hertz + Mindlin friction) under gravity."""
    n, h = p.n, p.layers
    return _head(3, "sphere", "p p f") + f"""comm_modify vel yes
lattice sc 1.0
region box block 0 {n} 0 {n} 0 {h + 4}
create_box 2 box
region bed block 0 {n} 0 {n} 0 0.99
region fill block 0 {n} 0 {n} 1.5 {h + 1.5}
create_atoms 2 region bed
create_atoms 1 region fill
group bed type 2
group mobile type 1
variable dia atom {p.d_min}+{p.d_max - p.d_min}*random(0,1,{p.seed})
set group mobile diameter v_dia
set group bed diameter {p.d_max}
set group all density {RHO_ICE}
displace_atoms mobile random 0.05 0.05 0.0 {p.seed + 1} units box
neighbor {p.skin} bin
neigh_modify every 1 delay 0 check yes
pair_style granular
pair_coeff * * hertz/material {p.E:.6g} {p.restitution} {p.nu} tangential mindlin NULL 1.0 {p.mu} damping coeff_restitution
fix integrate mobile nve/sphere
fix grav mobile gravity 9.81 vector 0 0 -1
fix calm mobile viscous {p.settle_gamma}
timestep {p.settle_dt}
thermo {p.settle_steps // 6}
run {p.settle_steps}
unfix calm
write_data {data_file} nocoeff
"""


def pile_pair_granular(p: PileParams, friction=True, hertz=False):
    """The engine's granular pair: by default the nearest equivalent of ice/contact (a linear
    spring k_n = E R*, with R* of the mean particle, a linear tangential history spring
    k_t = 2(1-nu)/(2-nu) k_n with its damping sqrt(k_t/k_n) times the normal one, Coulomb cap
    mu, damping from the same restitution); ``hertz`` for hertz/material + mindlin."""
    if hertz:
        tang = (f"tangential mindlin NULL 1.0 {p.mu}" if friction
                else "tangential linear_nohistory 0.0 0.0")
        return ("pair_style granular\n"
                f"pair_coeff * * hertz/material {p.E:.6g} {p.restitution} {p.nu} {tang} "
                "damping coeff_restitution\n")
    tang = (f"tangential linear_history {p.kt:.6g} {math.sqrt(p.ktr):.6g} {p.mu}" if friction
            else "tangential linear_nohistory 0.0 0.0")
    return ("pair_style granular\n"
            f"pair_coeff * * hooke {p.kn:.6g} {p.restitution} {tang} damping coeff_restitution\n")


def pile_pair_ice(p: PileParams, mu=None, sigma_p=None, keywords=""):
    mu = p.mu if mu is None else mu
    sigma_p = p.sigma_p if sigma_p is None else sigma_p
    return (f"pair_style ice/contact {keywords}\n".replace(" \n", "\n")
            + f"pair_coeff * * {p.E:.6g} {p.nu} {mu} {sigma_p:.6g} {p.zeta:.6g}\n")


def pile_bench(p: PileParams, data_file, pair_text, warmup, steps, extra=""):
    return _head(3, "sphere", "p p f") + f"""comm_modify vel yes
read_data {data_file}
group bed type 2
group mobile type 1
neighbor {p.skin} bin
neigh_modify every 1 delay 0 check yes
{pair_text}{extra}fix integrate mobile nve/sphere
fix grav mobile gravity 9.81 vector 0 0 -1
timestep {p.dt}
""" + _count_and_time("contact/atom", 2, warmup, steps)


# --------------------------------------------------------------------------- common

def _count_and_time(count_style, per_item, warmup, steps):
    """Count the interactions, warm up, run the timed steps, count again.

    The counting computes run only in the ``run 0`` before and after, so the timed run pays
    nothing for them."""
    return f"""compute cnt all {count_style}
compute cntsum all reduce sum c_cnt
variable items equal c_cntsum/{per_item}
thermo_style custom step ke c_cntsum
thermo_modify norm no
run 0 post no
print "BENCH_COUNT0 ${{items}}"
run {warmup} post no
thermo_style custom step ke
run {steps}
thermo_style custom step ke c_cntsum
run 0 post no
print "BENCH_COUNT1 ${{items}}"
print "BENCH_DONE 1"
"""
