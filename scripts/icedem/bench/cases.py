"""Which runs make up a benchmark invocation: scenes, variants, ranks, comparisons."""

import math
from dataclasses import dataclass, field

from . import scenes


@dataclass
class Case:
    id: str                 # unique, e.g. "sheet3d/ice-beam"
    scene: str              # "sheet3d", "sheet2d", "pile", ...
    label: str              # what it is, for the tables
    family: str             # "engine" (built-in LAMMPS style) or "icedem"
    kind: str               # "bond" or "pair": which section is the kernel
    deck: str               # bench deck text
    ranks: list = field(default_factory=lambda: [1])
    steps: int = 0
    how: str = ""           # how it is configured, for the doc


@dataclass
class Comparison:
    """A ratio between two cases measured in the same invocation."""
    name: str
    numerator: str          # case id
    denominator: str        # case id
    metric: str             # "kernel" (evaluations/s in the kernel's own section) or "loop"
    ranks: int = 1
    target: float = None    # the project's target for numerator/denominator, if any
    group: str = "ratio"    # "target", "feature" or "reference"
    note: str = ""


@dataclass
class Scene:
    name: str
    title: str
    prep: str               # preparation deck text (writes the data file)
    data_file: str
    natoms: int
    neighbour: str          # the neighbour-list settings, in words
    cases: list = field(default_factory=list)
    comparisons: list = field(default_factory=list)
    params: dict = field(default_factory=dict)


def sheet_scene(dimension, scale, steps, warmup, ranks, have, workdir):
    p = scenes.SheetParams(scale=scale, dimension=dimension)
    name = f"sheet{dimension}d"
    data = str(workdir / f"{name}.data")
    sc = Scene(
        name=name,
        title=(f"{dimension}D bonded sheet: {p.natoms} particles on a triangular lattice, "
               f"{3 * p.natoms} bonds (six neighbours each)"),
        prep=scenes.sheet_prep(p, data), data_file=data, natoms=p.natoms,
        neighbour=(f"`neighbor {p.skin} bin`, `neigh_modify every 1 delay 0 check yes`, "
                   f"`pair_style none` (no pair list: the bond list is rebuilt on reneighbouring), "
                   f"`comm_modify vel yes cutoff {p.comm_cutoff}` (ghosts out to two bond lengths)"),
        params={k: getattr(p, k) for k in ("nx", "ny", "d", "E", "nu", "zeta", "strain_break",
                                            "v_rms", "dt", "R", "A", "I", "J", "mass", "inertia")})
    sc.params["bpm_coeffs"] = p.bpm_coeffs()
    sc.params["sigma_t"], sc.params["tau_s"] = p.sigma_t, p.tau_s
    all_ranks = ranks if dimension == 3 else [1]

    def bench(bond_text, extra=""):
        return scenes.sheet_bench(p, data, bond_text, warmup, steps, extra)

    bpm_how = ("bpm/rotational, `overlay/pair yes smooth no`, Kr = EA/L, Ks = 12EI/L^3, "
               "Kt = GJ/L, Kb = EI/L from the same E, nu and circular section as ice/beam; "
               "critical force/torque at 20 % strain; damping 2 zeta sqrt(K m_eff)")
    sc.cases.append(Case(f"{name}/bpm-rotational", name, "bpm/rotational, break yes", "engine",
                         "bond", bench(scenes.sheet_bond_bpm(p, True)), all_ranks, steps, bpm_how))
    if dimension == 3:
        sc.cases.append(Case(f"{name}/bpm-rotational-nobreak", name, "bpm/rotational, break no",
                             "engine", "bond", bench(scenes.sheet_bond_bpm(p, False)), [1], steps,
                             bpm_how + ", `break no`"))
    if have("bond", "ice/beam"):
        ice_how = (f"ice/beam `break yes`, `bond_coeff 1 E nu sigma_t tau_s zeta` with "
                   f"sigma_t = 0.2 E, tau_s = 0.2 G (20 % strain, as for bpm), default section "
                   f"(circle of radius min(r_i, r_j)), the other keywords at their defaults "
                   f"(timoshenko no, dtcheck yes)")
        sc.cases.append(Case(f"{name}/ice-beam", name, "ice/beam, break yes", "icedem", "bond",
                             bench(scenes.sheet_bond_ice(p, True)), all_ranks, steps, ice_how))
        sc.comparisons.append(Comparison(
            f"ice/beam / bpm/rotational, bond evaluations/s ({dimension}D sheet)",
            f"{name}/ice-beam", f"{name}/bpm-rotational", "kernel", 1,
            target=2.0 if dimension == 3 else None, group="target" if dimension == 3 else "reference"))
        if dimension == 3:
            sc.cases.append(Case(f"{name}/ice-beam-nobreak", name, "ice/beam, break no", "icedem",
                                 "bond", bench(scenes.sheet_bond_ice(p, False)), [1], steps,
                                 ice_how.replace("break yes", "break no")))
            sc.cases.append(Case(f"{name}/ice-beam-timoshenko", name,
                                 "ice/beam, break yes, timoshenko yes", "icedem", "bond",
                                 bench(scenes.sheet_bond_ice(p, True, timoshenko=True)), [1], steps,
                                 ice_how + ", `timoshenko yes`"))
            sc.comparisons += [
                Comparison("breaking (ice/beam break yes / break no), bond time",
                           f"{name}/ice-beam", f"{name}/ice-beam-nobreak", "cost", group="feature"),
                Comparison("Timoshenko shear (timoshenko yes / no, the default), bond time",
                           f"{name}/ice-beam-timoshenko", f"{name}/ice-beam", "cost",
                           group="feature"),
            ]
            if have("pair", "ice/contact"):
                contact = (f"pair_style ice/contact\npair_coeff * * {p.E:.6g} {p.nu} 0.3 2e6 0.3\n")
                sc.cases.append(Case(
                    f"{name}/ice-beam-contact", name, "ice/beam + ice/contact (bonded pairs skipped)",
                    "icedem", "bond",
                    scenes.sheet_bench(p, data, scenes.sheet_bond_ice(p, True), warmup, steps,
                                       pair_text=contact), [1], steps,
                    ice_how + "; plus `pair_style ice/contact`, `pair_coeff * * E nu 0.3 2e6 0.3`, "
                    "which skips the bonded neighbours (the project's rule for bonded pairs)"))
                sc.comparisons.append(Comparison(
                    "contacts in a bonded sheet (ice/contact skipping bonded pairs / no pair "
                    "style), loop time", f"{name}/ice-beam-contact", f"{name}/ice-beam", "loop",
                    group="feature"))
            grav = "fix grav all gravity 9.81 vector 0 0 -1\n"
            sc.cases.append(Case(f"{name}/ice-beam-gravity", name, "ice/beam + gravity", "icedem",
                                 "bond", bench(scenes.sheet_bond_ice(p, True), grav), [1], steps,
                                 ice_how + ", `fix gravity`"))
            if have("fix", "ice/buoyancy"):
                buoy = grav + "fix buoy all ice/buoyancy 1025.0 0.0\n"
                sc.cases.append(Case(f"{name}/ice-beam-buoyancy", name,
                                     "ice/beam + gravity + ice/buoyancy", "icedem", "bond",
                                     bench(scenes.sheet_bond_ice(p, True), buoy), [1], steps,
                                     "as ice/beam + gravity, plus `fix ice/buoyancy 1025 0.0`"))
                sc.comparisons.append(Comparison(
                    "buoyancy (ice/buoyancy on / off), loop time", f"{name}/ice-beam-buoyancy",
                    f"{name}/ice-beam-gravity", "loop", group="feature"))
                if have("fix", "ice/drag"):
                    drag = buoy + "fix drag all ice/drag 1025.0 1.0 0.0\n"
                    sc.cases.append(Case(f"{name}/ice-beam-drag", name,
                                         "ice/beam + gravity + buoyancy + ice/drag (form drag)",
                                         "icedem", "bond",
                                         bench(scenes.sheet_bond_ice(p, True), drag), [1], steps,
                                         "plus `fix ice/drag 1025 1.0 0.0`"))
                    drag_all = (buoy + "fix drag all ice/drag 1025.0 1.0 0.0 current 0.1 0.0 0.0 "
                                "air 1.3 1.5 10.0 0.0 0.0 skin 0.002 rotational 0.01\n")
                    sc.cases.append(Case(f"{name}/ice-beam-drag-all", name,
                                         "ice/beam + gravity + buoyancy + ice/drag (all terms)",
                                         "icedem", "bond",
                                         bench(scenes.sheet_bond_ice(p, True), drag_all), [1],
                                         steps, "plus `fix ice/drag 1025 1.0 0.0 current 0.1 0 0 "
                                         "air 1.3 1.5 10 0 0 skin 0.002 rotational 0.01`"))
                    sc.comparisons += [
                        Comparison("form drag (ice/drag on / off), loop time",
                                   f"{name}/ice-beam-drag", f"{name}/ice-beam-buoyancy", "loop",
                                   group="feature"),
                        Comparison("all drag terms (current, air, skin, rotational / form only), "
                                   "loop time", f"{name}/ice-beam-drag-all",
                                   f"{name}/ice-beam-drag", "loop", group="feature"),
                    ]
    if dimension == 3:
        sc.comparisons.append(Comparison("breaking (bpm/rotational break yes / break no), bond time",
                                         f"{name}/bpm-rotational", f"{name}/bpm-rotational-nobreak",
                                         "cost", group="reference"))
    return sc


def pile_scene(scale, steps, warmup, ranks, have, workdir):
    p = scenes.PileParams(scale=scale)
    data = str(workdir / "pile.data")
    sc = Scene(
        name="pile",
        title=(f"Dense rubble pile: {p.n * p.n * p.layers} polydisperse spheres "
               f"(d = {p.d_min}-{p.d_max} m) settled on a frozen bed of {p.n * p.n}"),
        prep=scenes.pile_prep(p, data), data_file=data, natoms=p.natoms,
        neighbour=(f"`neighbor {p.skin} bin`, `neigh_modify every 1 delay 0 check yes`; the pair "
                   f"cutoff is the largest contact distance d_max, so the list holds pairs closer "
                   f"than d_max + skin"),
        params={k: getattr(p, k) for k in ("n", "layers", "d_min", "d_max", "E", "nu", "mu",
                                            "restitution", "zeta", "sigma_p", "dt",
                                            "settle_steps", "settle_dt", "settle_gamma")})

    def bench(pair_text):
        return scenes.pile_bench(p, data, pair_text, warmup, steps)

    gran_how = (f"granular `hooke {p.kn:.4g} {p.restitution} tangential linear_history "
                f"{p.kt:.4g} {math.sqrt(p.ktr):.4g} {p.mu} damping coeff_restitution`: the nearest "
                f"equivalent of ice/contact. Linear normal spring k_n = E R* = {p.kn:.4g} N/m for "
                f"two particles of the mean diameter (ice/contact takes R* per pair, so its "
                f"stiffness varies by +-11 % around this), linear tangential history spring "
                f"k_t = 2(1-nu)/(2-nu) k_n, tangential damping sqrt(k_t/k_n) times the normal "
                f"(ice/contact damps each with 2 zeta sqrt(k m*)), Coulomb cap mu = {p.mu}, "
                f"damping from restitution {p.restitution} (= damping ratio {p.zeta:.4f})")
    hertz_how = (f"granular `hertz/material {p.E:g} {p.restitution} {p.nu} tangential mindlin "
                 f"NULL 1.0 {p.mu} damping coeff_restitution`: Hertz normal force and Mindlin "
                 f"tangential stiffness from E and nu (the usual granular set-up, and the model "
                 f"the preparation deck settles the pile with)")
    sc.cases.append(Case("pile/granular", "pile", "granular hooke + linear_history friction",
                         "engine", "pair", bench(scenes.pile_pair_granular(p, True)), ranks, steps,
                         gran_how))
    sc.cases.append(Case("pile/granular-frictionless", "pile", "granular hooke, no friction",
                         "engine", "pair", bench(scenes.pile_pair_granular(p, False)), [1], steps,
                         "as above with `tangential linear_nohistory 0.0 0.0`"))
    sc.cases.append(Case("pile/granular-hertz", "pile", "granular hertz/material + mindlin",
                         "engine", "pair", bench(scenes.pile_pair_granular(p, True, hertz=True)),
                         [1], steps, hertz_how))
    sc.comparisons.append(Comparison("friction (granular linear_history / none), pair time",
                                     "pile/granular", "pile/granular-frictionless", "cost",
                                     group="reference"))
    sc.comparisons.append(Comparison("Hertz + Mindlin / Hooke + linear_history (granular), "
                                     "pair time", "pile/granular-hertz", "pile/granular", "cost",
                                     group="reference"))
    if have("pair", "ice/contact"):
        ice_how = (f"ice/contact `pair_coeff * * {p.E:g} {p.nu} {p.mu} {p.sigma_p:g} {p.zeta:.4f}` "
                   f"(same E, nu, mu; zeta from the same restitution; plastic limit sigma_p), "
                   f"keywords at their defaults")
        sc.cases.append(Case("pile/ice-contact", "pile", "ice/contact, friction + plastic limit",
                             "icedem", "pair", bench(scenes.pile_pair_ice(p)), ranks, steps,
                             ice_how))
        sc.cases.append(Case("pile/ice-contact-frictionless", "pile", "ice/contact, mu = 0",
                             "icedem", "pair", bench(scenes.pile_pair_ice(p, mu=0.0)), [1], steps,
                             ice_how + ", with mu = 0 (the style then takes its frictionless code path)"))
        sc.cases.append(Case("pile/ice-contact-elastic", "pile",
                             "ice/contact, no plastic limit (sigma_p = 0)", "icedem", "pair",
                             bench(scenes.pile_pair_ice(p, sigma_p=0.0)), [1], steps,
                             ice_how + ", with sigma_p = 0 (no limit: the plastic path is off)"))
        sc.cases.append(Case("pile/ice-contact-plain", "pile",
                             "ice/contact, mu = 0 and sigma_p = 0 (no history)", "icedem", "pair",
                             bench(scenes.pile_pair_ice(p, mu=0.0, sigma_p=0.0)), [1], steps,
                             ice_how + ", with mu = 0 and sigma_p = 0 (no contact history at all)"))
        sc.comparisons += [
            Comparison("ice/contact / granular hooke + linear_history, contact evaluations/s",
                       "pile/ice-contact", "pile/granular", "kernel", 1, target=1.0,
                       group="target"),
            Comparison("ice/contact / granular hertz/material + mindlin, contact evaluations/s",
                       "pile/ice-contact", "pile/granular-hertz", "kernel", 1,
                       group="reference"),
            Comparison("friction (ice/contact mu > 0 / mu = 0), pair time", "pile/ice-contact",
                       "pile/ice-contact-frictionless", "cost", group="feature"),
            Comparison("plasticity (ice/contact sigma_p > 0 / sigma_p = 0), pair time",
                       "pile/ice-contact", "pile/ice-contact-elastic", "cost", group="feature"),
            Comparison("friction and plasticity (both on / both off), pair time",
                       "pile/ice-contact", "pile/ice-contact-plain", "cost", group="feature"),
        ]
    return sc
