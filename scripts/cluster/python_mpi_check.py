"""Which MPI library do the ``lammps`` module and mpi4py use in this Python? Prints one JSON object.

    build-cluster/lammps-python/bin/python scripts/cluster/python_mpi_check.py
    mpirun -np 2 build-cluster/lammps-python/bin/python scripts/cluster/python_mpi_check.py

It imports both, starts a LAMMPS instance on mpi4py's COMM_WORLD, and reports, from rank 0:
  * mpi4py: its version, MPI.Get_library_version() and the libmpi its extension links (ldd);
  * lammps: the module's file, the LAMMPS version, the MPI library LAMMPS itself reports
    (``info communication``), the libmpi its liblammps links (ldd);
  * the process: every liblammps and libmpi mapped into it after all that (/proc/self/maps),
    by real path; one of each means one LAMMPS and one MPI.
The exit status is 0 when mpi4py and LAMMPS name the same library and the process holds one
libmpi and one liblammps, else 1.
"""

import json
import os
import re
import subprocess
import sys
import tempfile


def ldd_libmpi(path):
    """Real path of the libmpi that the shared object at path resolves to (None when none)."""
    out = subprocess.run(["ldd", path], capture_output=True, text=True).stdout
    match = re.search(r"libmpi\.so\S* => (\S+)", out)
    return os.path.realpath(match.group(1)) if match else None


def mapped(pattern):
    with open("/proc/self/maps") as f:
        paths = {line.split()[-1] for line in f if len(line.split()) >= 6}
    return sorted({os.path.realpath(p) for p in paths if re.search(pattern, os.path.basename(p))})


def main():
    import mpi4py
    from mpi4py import MPI

    import lammps

    comm = MPI.COMM_WORLD
    lmp = lammps.lammps(cmdargs=["-nocite", "-log", "none", "-screen", "none"], comm=comm)
    with tempfile.TemporaryDirectory() as tmp:
        info = os.path.join(tmp, "info.txt")
        lmp.command(f"info communication out overwrite {info}")
        text = open(info).read() if comm.Get_rank() == 0 else ""
    lmp_mpi = re.search(r"^MPI version: (.*)$", text, flags=re.M)
    liblammps = mapped(r"^liblammps")
    report = {
        "python": sys.executable,
        "mpi4py_version": mpi4py.__version__,
        "mpi4py_file": mpi4py.__file__,
        "mpi4py_mpi_library": MPI.Get_library_version().replace("\0", "").strip(),
        "mpi4py_links": ldd_libmpi(MPI.__file__),
        "lammps_file": lammps.__file__,
        "lammps_version": lmp.version(),
        "lammps_has_mpi4py": bool(lmp.has_mpi4py),
        "lammps_ranks": lmp.extract_setting("world_size"),
        "world_ranks": comm.Get_size(),
        "lammps_mpi_library": lmp_mpi.group(1).strip() if lmp_mpi else None,
        "liblammps_links": ldd_libmpi(liblammps[0]) if len(liblammps) == 1 else None,
        "mapped_liblammps": liblammps,
        "mapped_libmpi": mapped(r"^libmpi\.so"),
    }
    lmp.close()
    if comm.Get_rank() != 0:
        return 0
    print(json.dumps(report, indent=1))
    mpi4py_first = report["mpi4py_mpi_library"].splitlines()[0]
    same = (report["lammps_mpi_library"] is not None
            and report["lammps_mpi_library"].splitlines()[0] == mpi4py_first
            and len(report["mapped_libmpi"]) == 1 and len(liblammps) == 1
            and report["mpi4py_links"] == report["liblammps_links"] == report["mapped_libmpi"][0])
    print(("same MPI library: " if same else "DIFFERENT MPI libraries: ") + mpi4py_first,
          file=sys.stderr)
    return 0 if same else 1


if __name__ == "__main__":
    sys.exit(main())
