"""Running input_decks/ridge_3d: one run (fresh or resumed from its restart file), the study's
realisations, and where each run stands.

A run lives in its own directory: ``ridge_force.txt`` (the force record, appended across
resumes), ``log.<n>.lammps`` (one log per sitting), ``ridge.<step>.lammpstrj`` (dumps, one file
per sitting), ``ridge.restart.chunk`` (the checkpoint written after every feed of new rows),
``ridge.restart.final``, ``in.ridge_3d`` (the deck as it was at the first sitting, which every
later sitting runs) and ``run.json`` (the variables, and the wall time of every sitting).
Calling :func:`run_one` again on that directory continues the run from its newest restart file.

The restart files, dumps and deck copy are not committed (a restart file is tens of MB, mostly
unused bond slots). A run that must go on, or be analysed, in another checkout is parked
(:func:`park`): they are compressed into ``parked/<name>.xz`` (about 1/150 of the restart
file), which is committed, and :func:`run_one` and the analysis unpark them (:func:`unpark`)
where the originals are missing or older. A file no sitting has changed since it was parked
is not compressed again, so parking again leaves git nothing new to store.
"""

from __future__ import annotations

import json
import lzma
import math
import os
import re
import shutil
import time
from dataclasses import dataclass
from pathlib import Path

from icedem import deck, lattice

DECK = deck.path("ridge_3d")
CHECKPOINTS = ("ridge.restart.final", "ridge.restart.chunk")
PARKED = "parked"
#: what a run needs, beyond its committed records, to resume and to be analysed
PARKED_PATTERNS = ("ridge.*.lammpstrj", "ridge_geo.*.lammpstrj", DECK.name)

# Sizes: floe length, length simulated at a time (the far end is fed in), ice pushed, output
# intervals (steps of the deck's default dt = 5e-5 s: 12500 steps = 0.1 m pushed). The 30 m
# simulated are 4.4 characteristic lengths (D/(rho_w g))^(1/4) = 6.8 m of the sheet: the fed-in
# far end is out of reach of the ridge's bending (results/README.md: the feed-in check).
SIZES = {
    "tiny": dict(sheet_len=14.0, active_len=8.0, delta=3.2, thermo_every=2000, dump_every=10000),
    "reduced": dict(sheet_len=40.0, active_len=30.0, delta=20.0, thermo_every=2000, dump_every=12500,
                    geo_every=125000),
    "full": dict(sheet_len=100.0, active_len=30.0, delta=60.0, thermo_every=2000, dump_every=12500,
                 geo_every=125000),
}

#: the study's realisations per ridge length (3 for L = 60 m, 2 each for 30 and 10 m)
REALISATIONS = {60.0: 3, 30.0: 2, 10.0: 2}
BASE_SEED = 2024


@dataclass
class DeckParams:
    """The deck variables the driver derives; the rest keep the deck's documented defaults."""

    h: float = 0.95
    a: float = 0.95
    E: float = 270e6
    nu: float = 0.3
    v: float = 0.16
    dt: float = 5e-5

    @classmethod
    def for_thickness(cls, h: float) -> "DeckParams":
        """The deck at another ice thickness h: the spacing a = h (Table 1: the beams' mean
        length is h), and the step scaled with the spacing, dt = 5e-5 s h / 0.95 m: a particle's
        mass goes as a² h and its bond and contact stiffnesses as E h (the plate's D makes W ∝ a),
        so the lattice's stability limits sqrt(m/k) go as a, and the deck's margin to them is
        kept."""
        if h <= 0:
            raise ValueError(f"the ice thickness must be positive, got {h}")
        base = cls()
        return cls(h=h, a=h, dt=base.dt * h / base.h)

    def section_width(self) -> float:
        """Beam width W that gives the hexagonal sheet the plate's bending stiffness (icedem.lattice)."""
        return lattice.sheet("hexagonal", 3, 4, self.a, self.h, self.E, self.nu).width


def seed_of(realisation: int) -> int:
    """The deck seed of realisation 1, 2, ... (jitter and edge profile)."""
    if realisation < 1:
        raise ValueError(f"realisations count from 1, got {realisation}")
    return BASE_SEED + 1000 * (realisation - 1)


def run_dir(root: Path, length: float, realisation: int) -> Path:
    return Path(root) / f"L{length:g}_r{realisation}"


def checkpoint(rundir: Path) -> Path | None:
    """The newest restart file of a run (final or chunk), or None."""
    found = [rundir / name for name in CHECKPOINTS if (rundir / name).exists()]
    return max(found, key=lambda p: p.stat().st_mtime) if found else None


def pushed_to(rundir: Path, target: float) -> bool:
    """Whether a run's force record has reached ``target`` of ice pushed (m)."""
    return delta_reached(rundir) >= float(target) - 1e-9


def _finished(rundir: Path) -> bool:
    meta_file = rundir / "run.json"
    if not meta_file.exists():
        return False
    target = json.loads(meta_file.read_text()).get("variables", {}).get("delta")
    return target is not None and pushed_to(rundir, target)


def resume_point(rundir: Path) -> Path | None:
    """The restart file a run goes on from (unparked first), or None for a fresh run."""
    if not (Path(rundir) / "run.json").exists():
        return None
    unpark(rundir)
    return checkpoint(rundir)


def park(rundir: Path) -> list:
    """Compress a run's dumps and deck copy, and an unfinished run's newest restart file, into
    ``rundir/parked/<name>.xz``, each stamped with its original's modification time, so that
    one parked since it last changed is skipped; drop parked restart files it no longer
    resumes from. Parked files newer than the originals (another checkout's) are unparked
    first. Returns the files written. Park a run only while none of its sittings runs: a file
    that changes while it is compressed is an error."""
    rundir = Path(rundir)
    unpark(rundir)
    newest = checkpoint(rundir)
    finished = _finished(rundir)
    sources = sorted({p for pattern in PARKED_PATTERNS for p in rundir.glob(pattern)})
    sources += [newest] if newest and not finished else []
    target = rundir / PARKED
    target.mkdir(exist_ok=True)
    written = []
    for src in sources:
        dest = target / f"{src.name}.xz"
        before = src.stat()
        if dest.exists() and dest.stat().st_mtime_ns == before.st_mtime_ns:
            continue
        partial = dest.with_name(dest.name + ".partial")
        with open(src, "rb") as fin, lzma.open(partial, "wb", preset=6) as fout:
            shutil.copyfileobj(fin, fout, 1 << 20)
        after = src.stat()
        if (after.st_mtime_ns, after.st_size) != (before.st_mtime_ns, before.st_size):
            partial.unlink()
            raise RuntimeError(f"{src} changed while it was parked: park a run only while none of its sittings runs")
        os.utime(partial, ns=(before.st_atime_ns, before.st_mtime_ns))
        partial.replace(dest)
        written.append(dest)
    for name in CHECKPOINTS:
        stale = target / f"{name}.xz"
        if stale.exists() and newest is not None and (finished or name != newest.name):
            stale.unlink()
    return written


def unpark(rundir: Path, restart: bool = True) -> list:
    """Decompress each of a run's parked files (``parked/<name>.xz``) whose original is missing
    (a fresh checkout) or older (another checkout went on with the run), with the parked
    file's modification time; without ``restart``, not the restart files (an analysis needs
    only the dumps). Returns the files restored."""
    rundir = Path(rundir)
    restored = []
    for src in sorted((rundir / PARKED).glob("*.xz")):
        dest = rundir / src.name[:-len(".xz")]
        stamp = src.stat()
        if (not restart and dest.name in CHECKPOINTS) or (dest.exists() and dest.stat().st_mtime_ns >= stamp.st_mtime_ns):
            continue
        partial = dest.with_name(dest.name + ".partial")
        with lzma.open(src, "rb") as fin, open(partial, "wb") as fout:
            shutil.copyfileobj(fin, fout, 1 << 20)
        os.utime(partial, ns=(stamp.st_atime_ns, stamp.st_mtime_ns))
        partial.replace(dest)
        restored.append(dest)
    return restored


def variables_for(length: float, size: str, realisation: int = 1, params: DeckParams | None = None,
                  extra: dict | None = None) -> dict:
    params = params or DeckParams()
    variables = dict(SIZES[size], L=length, h=params.h, a=params.a, E=params.E, nu=params.nu,
                     v=params.v, dt=params.dt, W=params.section_width(), seed=seed_of(realisation),
                     outdir=".")
    variables.update(extra or {})
    return variables


def run_one(rundir: Path, length: float, size: str, realisation: int = 1, nprocs: int = 1,
            params: DeckParams | None = None, extra: dict | None = None, nice: int = 0,
            fresh: bool = False, time_limit_min: float = 0.0) -> dict:
    """Run (or continue) one realisation into ``rundir``; returns its sitting's run.json entry
    (wall time, return code, the δ reached, and ``stopped`` where the time limit ended it).

    A directory with a restart file continues from it (``resume 1``) unless ``fresh``; the
    variables must then be those of its first sitting (checked against run.json).
    ``time_limit_min`` > 0: the sitting ends at a checkpoint before that many minutes of wall
    time, as :class:`CheckpointDeadline` decides, and the next call continues from there.
    """
    rundir = Path(rundir)
    rundir.mkdir(parents=True, exist_ok=True)
    variables = variables_for(length, size, realisation, params, extra)
    meta_file = rundir / "run.json"
    meta = json.loads(meta_file.read_text()) if meta_file.exists() and not fresh else None
    start = resume_point(rundir) if meta else None
    if meta and start is not None:
        changed = {k: (meta["variables"].get(k), v) for k, v in variables.items()
                   if k not in ("delta", "delta_stop") and str(meta["variables"].get(k)) != str(v)}
        if changed:
            raise ValueError(f"{rundir}: cannot resume with other variables than its first sitting: {changed}")
        variables.update(resume=1, restart_file=start.name)
    else:
        for old in list(rundir.glob("ridge.*")) + list(rundir.glob("ridge_*")) + list(rundir.glob("log.*")):
            old.unlink()
        shutil.rmtree(rundir / PARKED, ignore_errors=True)
        # the run keeps its own copy of the deck: a sitting resumed later runs the same input
        # (LAMMPS re-reads its input file at every loop of the deck's chunks)
        shutil.copyfile(DECK, rundir / DECK.name)
        meta = {"L": length, "size": size, "realisation": realisation, "nprocs": nprocs,
                "variables": variables, "sittings": []}
    sitting = len(meta["sittings"]) + 1
    log = f"log.{sitting}.lammps"
    meta["variables"]["delta"] = variables["delta"]
    entry = {"log": log, "wall_s": None, "returncode": None,
             "resumed_from": variables.get("restart_file"), "started": time.time()}
    if time_limit_min:
        entry["time_limit_min"] = time_limit_min
    meta["sittings"].append(entry)
    # written before the sitting too: a sitting that is killed leaves a run that resumes from
    # its chunk restart file (its wall time then stays unknown: null)
    meta_file.write_text(json.dumps(meta, indent=1))
    stop = CheckpointDeadline(rundir / CHECKPOINTS[1], time.time() + 60.0 * time_limit_min) if time_limit_min else None
    result = deck.run(rundir / DECK.name, rundir, variables, nprocs, check=False, log=log, nice=nice, stop=stop,
                      poll_s=CheckpointDeadline.POLL_S)
    entry.update(wall_s=result.wall_s, returncode=result.returncode, delta_reached=delta_reached(rundir))
    if result.stopped:
        entry["stopped"] = "time limit"
    meta_file.write_text(json.dumps(meta, indent=1))
    if result.failed:
        errors = [line for line in (result.log + result.stdout + result.stderr).splitlines()
                  if "ERROR" in line and not line.lstrip().startswith(("if ", "print "))]
        raise RuntimeError(f"ridge_3d failed for L = {length:g} m in {rundir}: "
                           f"{errors[-1] if errors else result.stderr[-2000:]}")
    return entry


class CheckpointDeadline:
    """When to end a sitting before a wall-time ``deadline`` (seconds of ``clock``) without
    losing work, polled every ``POLL_S`` while it runs: a checkpoint (``path``, the chunk
    restart file, which LAMMPS writes in place) counts once it is new and has stayed unchanged
    for ``SETTLE_S``. At each one the sitting ends if the next chunk, taken as 1.5 times the
    last one, would end past the deadline. Past the deadline it ends at once if it has written
    a checkpoint (losing at most the chunk since), or else at its first."""

    POLL_S = 1.0
    SETTLE_S = 5.0

    def __init__(self, path: Path, deadline: float, clock=time.time):
        self.path, self.deadline, self.clock = Path(path), deadline, clock
        self.accepted = self.current = self._stamp()       # a previous sitting's file, if any
        self.current_since = -math.inf
        self.since = clock()                               # the sitting's start, then each checkpoint
        self.written = False

    def _stamp(self):
        try:
            st = self.path.stat()
        except FileNotFoundError:
            return None
        return (st.st_mtime, st.st_size)

    def __call__(self) -> bool:
        now, stamp = self.clock(), self._stamp()
        if stamp != self.current:
            self.current, self.current_since = stamp, now
        steady = now - self.current_since >= self.SETTLE_S
        if steady and stamp is not None and stamp != self.accepted:
            chunk_s, self.since, self.accepted, self.written = stamp[0] - self.since, stamp[0], stamp, True
            if now + 1.5 * chunk_s > self.deadline:
                return True
        return now > self.deadline and self.written and steady


def delta_reached(rundir: Path) -> float:
    """The ice pushed of the last force record of a run (m), 0 before any."""
    from icedem.ridge.records import read_force

    try:
        return float(read_force(rundir)["delta"][-1])
    except (OSError, IndexError, ValueError):
        return 0.0


PROGRESS_TIME = re.compile(r"^ridge_3d: progress: .*; ([0-9.]+) min so far", re.M)


def wall_time(rundir: Path, meta: dict) -> float:
    """Wall seconds of a run's sittings: as timed, or for a sitting that was killed or still
    runs the time of its log's last progress line (its push up to its last chunk, from the end
    of its scene build; not its start-up, nor its work past that chunk), 0 before one."""
    total = 0.0
    for sitting in meta["sittings"]:
        if sitting["wall_s"] is not None:
            total += sitting["wall_s"]
            continue
        log = Path(rundir) / sitting["log"]
        found = PROGRESS_TIME.findall(log.read_text(errors="replace")) if log.exists() else []
        total += 60.0 * float(found[-1]) if found else 0.0
    return total


def cpu_time(rundir: Path) -> float:
    """CPU seconds of a run's sittings over all its ranks, summed from its logs: each run's loop
    time times its CPU use (the ranks' mean) times its MPI tasks (LAMMPS's "Loop time of T" and
    "P% CPU use with N MPI tasks" lines). Unlike the wall time it does not grow when other work
    shares the machine's cores."""
    total = 0.0
    for log in sorted(rundir.glob("log.*.lammps")):
        loop = None
        for line in log.read_text(errors="replace").splitlines():
            if line.startswith("Loop time of "):
                loop = float(line.split()[3])
            elif "% CPU use with" in line and loop is not None:
                words = line.split()
                total += loop * float(words[0].rstrip("%")) / 100.0 * int(words[words.index("MPI") - 1])
                loop = None
    return total


def status(root: Path) -> list:
    """Where each run under ``root`` stands: delta reached of delta, wall time, checkpoint."""
    rows = []
    for meta_file in sorted(Path(root).glob("*/run.json")):
        meta = json.loads(meta_file.read_text())
        rundir = meta_file.parent
        reached = delta_reached(rundir)
        wall = wall_time(rundir, meta)
        target = float(meta["variables"]["delta"])
        cp = checkpoint(rundir)
        parked = [p.name for p in (rundir / PARKED).glob("ridge.restart.*.xz")]
        rows.append({"run": rundir.name, "L": meta["L"], "realisation": meta["realisation"],
                     "delta_reached": reached, "delta": target, "wall_s": wall,
                     "checkpoint": cp.name if cp else None, "parked": parked[0] if parked else None,
                     "eta_s": wall * (target - reached) / reached if reached > 0 else None})
    return rows
