"""The drop_drift deck driven from Python on MPI ranks, one LAMMPS instance or several side by side.

Each instance is ``icedem.env.lammps(comm=...)`` on its own share of the ranks: with mpi4py,
MPI.COMM_WORLD is split into one communicator per ``--instance`` (ranks in contiguous blocks),
and each instance runs ``input_decks/drop_drift/in.drop_drift`` with its own deck variables in its
own directory ``OUT/instance-K``. After the run, rank 0 of each instance writes ``result.json``
there: the parameters, the ranks LAMMPS ran on, the MPI library, the final per-atom state at
full precision (gathered by atom ID through the module) and the analysis of
``icedem.drop_drift`` (the dump read through MDAnalysis; each block's immersion against its
analytic floating draft, its drift against the current).

    mpirun -np 2 python scripts/cluster/drop_drift_mpi.py --steps 2000 --out run
    srun python scripts/cluster/drop_drift_mpi.py --instance current=0.3 \\
        --instance current=0.6 rho_i=880          # two instances, half the ranks each
    python scripts/cluster/drop_drift_mpi.py      # serial; mpi4py is then optional

Run it with scripts/python-ice (ICEDEM_PYTHON selects the cluster build's venv), or with that
venv's python directly and ICEDEM_BUILD (or LAMMPS_PLUGIN_PATH) naming the plugin build of the
same LAMMPS (docs/install.md).
"""

import argparse
import json
import os
import sys
from pathlib import Path

import numpy as np

from icedem import deck, drop_drift, env

#: The deck's variables that an instance may set (input_decks/drop_drift/in.drop_drift).
DECK_VARIABLES = ("dt", "current", "wind", "rho_i", "rho_w", "cd")


def parse_instance(words):
    """['current=0.3', 'rho_i=880'] -> {'current': 0.3, 'rho_i': 880.0}, checked."""
    values = {}
    for word in words:
        key, sep, value = word.partition("=")
        if not sep or key not in DECK_VARIABLES:
            raise SystemExit(f"drop_drift_mpi: --instance wants NAME=VALUE with NAME one of "
                             f"{', '.join(DECK_VARIABLES)}; got {word!r}")
        try:
            values[key] = float(value)
        except ValueError:
            raise SystemExit(f"drop_drift_mpi: {key} must be a number, got {value!r}") from None
    return values


def world_and_split(ninstances):
    """(mpi4py MPI module or None, world communicator or None, instance index, its communicator)."""
    try:
        from mpi4py import MPI
    except ImportError:
        if ninstances > 1:
            raise SystemExit("drop_drift_mpi: several instances need mpi4py") from None
        return None, None, 0, None
    world = MPI.COMM_WORLD
    if world.Get_size() < ninstances:
        raise SystemExit(f"drop_drift_mpi: {ninstances} instances need at least {ninstances} "
                         f"ranks, got {world.Get_size()}")
    color = world.Get_rank() * ninstances // world.Get_size()
    return MPI, world, color, world.Split(color, world.Get_rank())


def run_instance(index, values, steps, every, comm, mpi):
    """Run the deck in the current directory on comm; return the result (on every rank)."""
    params = dict(drop_drift.DEFAULTS)
    params.update(values)
    cmdargs = ["-log", "log.lammps", "-var", "nsteps", str(steps), "-var", "every", str(every)]
    for key, value in values.items():
        cmdargs += ["-var", key, repr(value)]
    lmp = env.lammps(cmdargs=cmdargs, comm=comm, quiet=True)
    try:
        lmp.file(str(deck.path("drop_drift")))
        natoms = lmp.get_natoms()
        state = {name: np.array(lmp.gather_atoms(name, 1, count)).reshape(natoms, count).tolist()
                 for name, count in (("x", 3), ("v", 3), ("omega", 3), ("radius", 1))}
        result = {
            "instance": index,
            "params": params,
            "steps": int(lmp.get_thermo("step")),
            "lammps_version": lmp.version(),
            "lammps_ranks": lmp.extract_setting("world_size"),
            "world_ranks": mpi.COMM_WORLD.Get_size() if mpi else lmp.extract_setting("world_size"),
            "mpi_library": mpi.Get_library_version().replace("\0", "").splitlines()[0].strip() if mpi else None,
            "ke": lmp.extract_compute("ke", 0, 0),  # the deck's compute ke, global scalar
            "state": state,
        }
    finally:
        lmp.close()
    return result


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--steps", type=int, default=2000, help="time steps (default 2000, 20 s)")
    parser.add_argument("--every", type=int, default=100, help="dump interval (default 100)")
    parser.add_argument("--out", type=Path, default=Path("drop_drift_mpi"))
    parser.add_argument("--instance", nargs="+", action="append", metavar="NAME=VALUE",
                        help="one instance and its deck variables (repeatable; default: one "
                             "instance with the deck's defaults)")
    args = parser.parse_args(argv)
    instances = [parse_instance(words) for words in (args.instance or [[]])]

    out = args.out.resolve()  # before the chdir below
    mpi, world, index, comm = world_and_split(len(instances))
    rank = comm.Get_rank() if comm is not None else 0
    workdir = out / f"instance-{index}"
    if rank == 0:
        workdir.mkdir(parents=True, exist_ok=True)
    if comm is not None:
        comm.Barrier()
    os.chdir(workdir)  # the deck writes drop_drift.dump and log.lammps here
    result = run_instance(index, instances[index], args.steps, args.every, comm, mpi)
    if rank == 0:
        _, _, _, _, rows = drop_drift.analyse(workdir, result["params"])
        result["blocks"] = [{k: float(v) for k, v in row.items()} for row in rows]
        (workdir / "result.json").write_text(json.dumps(result, indent=1) + "\n")
    if comm is not None:
        comm.Free()
        world.Barrier()
    if (world.Get_rank() if world is not None else 0) == 0:
        for k, values in enumerate(instances):
            done = json.loads((out / f"instance-{k}" / "result.json").read_text())
            print(f"instance {k} ({values or 'deck defaults'}): {done['lammps_ranks']} of "
                  f"{done['world_ranks']} ranks, {done['steps']} steps, MPI: {done['mpi_library']}")
            for b in done["blocks"]:
                print(f"  r = {b['radius']:g} m: immersion/analytic draft {1 + b['draft_err_final']:.4f}, "
                      f"drift/current {b['drift_over_current']:.4f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
