"""Robot files: built-ins load and match ROOMBOTS.md; each kind of bad file gets one line, exit 2."""

import math
import subprocess
import sys

import numpy as np
import pytest

from roombots.errors import DescriptionError
from roombots.robot.assembly import actuated_neighbours, assemble
from roombots.robot.loader import builtin_names, load_robot, parse_robot

GOOD = """
format: roombots-robot/1
name: two
modules: [A, B]
docks:
  - {a: A/X1, b: B/X0, rotation: 1}
"""

BAD = {
    "socket used twice": (
        "modules: [A, B, C]\ndocks:\n  - {a: A/X1, b: B/X0}\n  - {a: A/X1, b: C/X0}\n",
        "used twice"),
    "cells not adjacent": (
        "modules: [A, B, C]\ndocks:\n  - {a: A/X1, b: B/X0}\n  - {a: B/X1, b: C/X0}\n"
        "  - {a: C/X1, b: A/X0}\n", "not adjacent"),
    "two modules in one cell": (
        "modules: [A, B, C]\ndocks:\n  - {a: A/A/+y, b: B/X0}\n  - {a: A/B/+y, b: C/X0}\n"
        "initial_angles: {B/M0: -2.0943951023931953}\n", "are both in cell"),
    "unknown module": ("modules: [A, B]\ndocks:\n  - {a: A/X1, b: Q/X0}\n", "unknown module 'Q'"),
    "unknown joint": ("modules: [A, B]\ndocks:\n  - {a: A/X1, b: B/X0}\nactuated: [A/M7]\n",
                      "unknown joint"),
    "unknown face": ("modules: [A, B]\ndocks:\n  - {a: A/outer1/+w, b: B/X0}\n", "unknown face"),
    "not connected": ("modules: [A, B, C]\ndocks:\n  - {a: A/X1, b: B/X0}\n", "not connected"),
    "internal face": ("modules: [A, B]\ndocks:\n  - {a: A/A/+x, b: B/X0}\n", "internal"),
    "no active connector": ("modules: [A, B]\ndocks:\n  - {a: A/inner0/+y, b: B/inner1/-y}\n",
                            "active connector"),
    "bad rotation": ("modules: [A, B]\ndocks:\n  - {a: A/X1, b: B/X0, rotation: 5}\n", "rotation"),
    "bad angle": ("modules: [A, B]\ndocks:\n  - {a: A/X1, b: B/X0}\ninitial_angles: {A/M0: abc}\n",
                  "finite number"),
    "wrong format": ("FORMAT", "format"),
}


def _doc(body: str) -> str:
    if body == "FORMAT":
        return "format: roombots-robot/0\nname: x\nmodules: [A]\n"
    return "format: roombots-robot/1\nname: bad\n" + body


def test_good_file_parses():
    d = parse_robot(GOOD)
    assert d.modules == ("A", "B") and len(d.actuated) == 6


@pytest.mark.parametrize("case", sorted(BAD))
def test_bad_files_raise_one_line_errors(case, tmp_path):
    body, needle = BAD[case]
    path = tmp_path / f"{case.replace(' ', '_')}.yaml"
    path.write_text(_doc(body))
    with pytest.raises(DescriptionError) as info:
        load_robot(path)
    message = str(info.value)
    assert "\n" not in message and str(path) in message and needle in message


@pytest.mark.parametrize("case", ["socket used twice", "not connected", "two modules in one cell"])
def test_cli_exit_code_2_without_traceback(case, tmp_path):
    body, needle = BAD[case]
    path = tmp_path / "robot.yaml"
    path.write_text(_doc(body))
    proc = subprocess.run([sys.executable, "-m", "roombots.cli.main", "robot", "show", str(path)],
                          capture_output=True, text=True)
    assert proc.returncode == 2
    lines = proc.stderr.strip().splitlines()
    assert len(lines) == 1 and needle in lines[0] and "Traceback" not in proc.stderr


def test_all_builtins_load():
    for name in builtin_names():
        assert load_robot(name).name == name


def test_quad6_stands_on_four_legs_with_six_actuated_joints():
    d = load_robot("quad6")
    assert len(d.modules) == 6 and len(d.actuated) == 6
    a = assemble(d)
    for leg in ("L1", "R1", "L2", "R2"):
        top, bottom = a.cube_centre(leg, "A"), a.cube_centre(leg, "B")
        assert np.allclose(bottom, top - np.array([0, 0, 1]), atol=1e-9)
        assert math.isclose(d.initial_angle(f"{leg}/M0"), 2 * math.pi / 3)
    spine = [a.cube_centre(m, c) for m in ("S1", "S2") for c in ("A", "B")]
    assert all(np.isclose(p[2], 0.0) for p in spine)  # one cell above the leg bottoms
    assert set(d.actuated) == {"S1/M1", "S2/M1", "L1/M0", "R1/M0", "L2/M0", "R2/M0"}


def test_cpg_neighbours_follow_the_morphology():
    pairs = actuated_neighbours(load_robot("SRZ"))
    assert pairs == [("A/M0", "A/M1"), ("A/M1", "A/M2"), ("A/M2", "B/M0"), ("B/M0", "B/M1"),
                     ("B/M1", "B/M2")]
    quad = set(actuated_neighbours(load_robot("quad6")))
    assert ("S1/M1", "S2/M1") in quad and ("S1/M1", "L1/M0") in quad
    assert ("S1/M1", "L2/M0") not in quad  # the path passes the actuated S2/M1
