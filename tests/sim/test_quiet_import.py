"""Importing the simulation prints nothing: pybullet's C extension writes ``pybullet build time: ...``
to the terminal when it is imported, over the studio's screen (issue 25, item 4)."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

REPO = Path(__file__).resolve().parents[2]


def test_the_sim_and_its_scenes_import_without_the_banner() -> None:
    code = ("import sim.world, sim.camera\n"
            "from sim.domain_scene import scene_of\n"
            "scene_of('blocks'); scene_of('peg_transfer')\n"
            "print('imported')\n")
    done = subprocess.run([sys.executable, "-c", code], cwd=REPO, capture_output=True, text=True, timeout=120)
    assert done.returncode == 0, done.stderr
    assert done.stdout == "imported\n"
    assert "pybullet build time" not in done.stderr
