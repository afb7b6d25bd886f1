"""The launcher's reach into LIGGGHTS (src_ice/liggghts/ice_private_access.h): each private
registry it writes to must be where the headers say, holding LIGGGHTS's own styles, and the
interposed bond factory must still make LIGGGHTS's own bond styles."""

import subprocess

from .liggghts_util import LAUNCHER


def test_registries_hold_the_engines_and_icedems_styles():
    proc = subprocess.run([str(LAUNCHER), "-ice-layout"], capture_output=True, text=True, timeout=60)
    lines = [line for line in proc.stdout.splitlines() if line.startswith("ice-liggghts layout:")]
    checks = [line for line in lines if line.endswith(": ok") or line.endswith(": FAILED")]
    assert proc.returncode == 0 and len(checks) == 10 and all(c.endswith(": ok") for c in checks), proc.stdout
    # LIGGGHTS 3.8 registers about a hundred fixes and forty computes; a map read at the wrong
    # offset would be empty or garbage
    summary = lines[-1].split(":")[1].split()
    assert int(summary[0]) > 50 and int(summary[2]) > 20, lines[-1]
