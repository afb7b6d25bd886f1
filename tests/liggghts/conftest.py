"""tests/liggghts: IceDEM inside LIGGGHTS, through the launcher ice-liggghts (docs/liggghts.md).

Run by ``make test-liggghts``, which installs Debian's LIGGGHTS if it is missing, builds
build-liggghts/ice-liggghts and sets ICEDEM_LIGGGHTS to it. These tests never skip: a missing
launcher, package or Open MPI fails them. Outside ``make test-liggghts`` (``make test``, on a
machine that may have no LIGGGHTS) the directory is not collected at all. The directory is a
package (__init__.py), so this conftest does not take the module name of tests/conftest.py.
"""

import os
from pathlib import Path


def pytest_ignore_collect(collection_path, config):
    here = Path(__file__).resolve().parent
    inside = collection_path.resolve() == here or here in collection_path.resolve().parents
    return inside and not os.environ.get("ICEDEM_LIGGGHTS")
