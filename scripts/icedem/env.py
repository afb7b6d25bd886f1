"""Find the engine, its MPI and the IceDEM plugin, and start LAMMPS with the plugin loaded.

The PyPI ``lammps`` wheel links ``libmpi.so.12`` from the ``mpich`` wheel, which sits in the
venv's ``lib/``. The dynamic loader reads ``LD_LIBRARY_PATH`` only at process start, so this
module loads that library by path first; after that ``import lammps`` works in any python of
the venv, with or without ``scripts/python-ice``.
"""

import ctypes
import os
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]


def repo_relative(value):
    """A path inside the repository as a path relative to its root (for reports that are
    committed); anything else unchanged."""
    if isinstance(value, (str, Path)):
        try:
            return str(Path(value).resolve().relative_to(ROOT))
        except ValueError:
            return value if isinstance(value, str) else str(value)
    return value


def build_dir() -> Path:
    """Directory holding icedemplugin.so (ICEDEM_BUILD, else <repo>/build)."""
    return Path(os.environ.get("ICEDEM_BUILD", ROOT / "build"))


def plugin_path() -> Path:
    path = build_dir() / "icedemplugin.so"
    if not path.exists():
        raise FileNotFoundError(f"IceDEM plugin not built: {path} is missing; run 'make build'")
    return path


def _preload_mpi() -> None:
    lib = Path(sys.prefix) / "lib" / "libmpi.so.12"
    if lib.exists():
        ctypes.CDLL(str(lib), mode=ctypes.RTLD_GLOBAL)


_preload_mpi()


def lammps(cmdargs=None, log: str = "none", quiet: bool = False, comm=None):
    """A ``lammps.lammps`` instance with the IceDEM styles registered.

    By default LAMMPS prints to the screen (thermo output shows, as in ``lmp``) and writes no
    log file; ``quiet=True`` silences the screen (tests, drivers that print their own progress).
    ``cmdargs`` are extra LAMMPS command-line arguments; ``comm`` an mpi4py communicator.
    """
    import lammps as lammps_module

    args = ["-nocite", "-log", log]
    if quiet:
        args += ["-screen", "none"]
    args += list(cmdargs or [])
    lmp = lammps_module.lammps(cmdargs=args, comm=comm)
    if not lmp.has_style("fix", "ice/buoyancy"):
        lmp.command(f"plugin load {plugin_path()}")
    return lmp
