"""Every reproduction of issue 11 as a test: exit code 2, exactly one stderr line (naming the file,
entry or flag), no traceback, nothing written. Commands run in-process through the entry point;
each refusal comes before the expensive work (these cases take well under a second each)."""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path

import pytest

from ._files import GAIT, NETWORK, ROBOT, Inputs, copy_doc, error_line, run_cli, write_inputs

Args = Callable[[Inputs], list[object]]


def _robot(f: Inputs, key: str, value: object) -> Path:
    doc = copy_doc(ROBOT)
    doc[key] = value
    return f.edited(f"robot-{key}.yaml", doc)


def _gait(f: Inputs, section: str, key: str, value: object) -> Path:
    doc = copy_doc(GAIT)
    doc[section][key] = value
    return f.edited(f"gait-{section}-{key.replace('/', '-')}.json", doc, "json")


def _network_r(f: Inputs, value: object) -> Path:
    doc = copy_doc(NETWORK)
    doc["oscillators"][0]["R"] = value
    return f.edited("net-r.json", doc, "json")


def _recipe(f: Inputs, edit: Callable[[dict[str, object]], None]) -> Path:
    import yaml

    doc = yaml.safe_load(f.recipe.read_text(encoding="utf-8"))
    edit(doc)
    return f.edited("recipe-edited.yaml", doc)


CPG = ("cpg", "run")
#: (case, arguments, what the one line must name)
CASES: list[tuple[str, Args, str]] = [
    # unreadable input
    ("robot show binary", lambda f: ["robot", "show", f.binary], "not a UTF-8 text file"),
    ("robot show folder", lambda f: ["robot", "show", f.folder], "is a directory"),
    ("gait eval binary", lambda f: ["gait", "eval", "PER", "--gait", f.binary], "not a UTF-8 text file"),
    ("gait eval folder", lambda f: ["gait", "eval", "PER", "--gait", f.folder], "is a directory"),
    ("cpg run binary", lambda f: [*CPG, f.binary, "--duration", "1", "--dt", "0.1", "-o", f.root / "o.csv"],
     "not a UTF-8 text file"),
    ("cpg run folder", lambda f: [*CPG, f.folder, "--duration", "1", "--dt", "0.1", "-o", f.root / "o.csv"],
     "is a directory"),
    ("reconfig run binary", lambda f: ["reconfig", "run", "--recipe", f.binary, "--type", "SRZ"],
     "not a UTF-8 text file"),
    ("reconfig run folder", lambda f: ["reconfig", "run", "--recipe", f.folder, "--type", "SRZ"], "is a directory"),
    ("reconfig animate binary", lambda f: ["reconfig", "animate", f.binary, "-o", f.root / "a.gif"],
     "not a UTF-8 text file"),
    ("reconfig animate folder", lambda f: ["reconfig", "animate", f.folder, "-o", f.root / "a.gif"], "is a directory"),
    ("reconfig animate empty", lambda f: ["reconfig", "animate", f.empty, "-o", f.root / "a.gif"], "empty"),
    ("reconfig animate non-trace", lambda f: ["reconfig", "animate", f.not_trace, "-o", f.root / "a.gif"],
     "trace"),
    # wrong container types
    ("robot docks 5", lambda f: ["robot", "show", _robot(f, "docks", 5)], "docks"),
    ("robot actuated [[1,2]]", lambda f: ["robot", "show", _robot(f, "actuated", [[1, 2]])], "actuated[0]"),
    ("recipe types 5", lambda f: ["reconfig", "run", "--recipe", _recipe(f, lambda d: d.update(types=5)),
                                  "--type", "SRZ"], "types"),
    ("recipe walls 5", lambda f: ["reconfig", "run", "--recipe",
                                  _recipe(f, lambda d: d["world"].update(walls=5)),  # type: ignore[attr-defined]
                                  "--type", "SRZ"], "world.walls"),
    # huge numbers
    ("400-digit initial angle", lambda f: ["robot", "show", _robot(f, "initial_angles", {"A/M0": 10**400})],
     "initial_angles.A/M0"),
    ("400-digit gait R", lambda f: ["gait", "eval", "PER", "--gait", _gait(f, "R", "A/M0", 10**400)], "R.A/M0"),
    ("400-digit network R", lambda f: [*CPG, _network_r(f, 10**400), "--duration", "1", "--dt", "0.1",
                                       "-o", f.root / "o.csv"], "oscillators[0].R"),
    ("gait duration 1e7", lambda f: ["gait", "eval", "PER", "--gait", _gait(f, "evaluation", "duration_s", 1e7)],
     "evaluation.duration_s"),
    ("cpg 1e9 s", lambda f: [*CPG, f.network, "--duration", "1e9", "--dt", "0.01", "-o", f.root / "o.csv"],
     "GiB"),
    ("cpg dt 1e-12", lambda f: [*CPG, f.network, "--duration", "1", "--dt", "1e-12", "-o", f.root / "o.csv"],
     "steps"),
    ("amplitude gain -10", lambda f: ["gait", "eval", "PER", "--gait",
                                      _gait(f, "evaluation", "amplitude_gain", -10)], "evaluation.amplitude_gain"),
    # output paths, checked before the work
    ("robot export /proc", lambda f: ["robot", "export", "PER", "-o", "/proc/x.xml"], "/proc/x.xml"),
    ("robot render /proc", lambda f: ["robot", "render", "PER", "-o", "/proc/x.png"], "/proc/x.png"),
    ("robot render .txt", lambda f: ["robot", "render", "PER", "-o", f.root / "x.txt"], ".png"),
    ("gait video /proc", lambda f: ["gait", "video", "PER", "--gait", f.gait, "-o", "/proc/x.mp4"], "/proc/x.mp4"),
    ("gait video frames /proc", lambda f: ["gait", "video", "PER", "--gait", f.gait, "-o", f.root / "v.mp4",
                                           "--frames", "/proc/s.png"], "/proc/s.png"),
    ("gait video .txt", lambda f: ["gait", "video", "PER", "--gait", f.gait, "-o", f.root / "v.txt"], ".mp4"),
    ("cpg figure7 save-network /proc", lambda f: ["cpg", "figure7", "-o", f.root / "f7.png", "--save-network",
                                                  "/proc/n.json"], "/proc/n.json"),
    ("reproduce fig9 .xyz", lambda f: ["reproduce", "fig9", "-o", f.root / "f.xyz"], ".png"),
    ("gait export /proc", lambda f: ["gait", "export", "--db", f.root / "none.db", "-o", "/proc/e.csv"],
     "/proc/e.csv"),
    ("gait random best /proc", lambda f: ["gait", "random", "PER", "-n", "2", "--seed", "1", "--duration", "0.1",
                                          "--best", "/proc/x.json"], "/proc/x.json"),
    ("reconfig run trace /proc", lambda f: ["reconfig", "run", "--recipe", "cube", "--type", "SRZ",
                                            "--trace", "/proc/t.jsonl"], "/proc/t.jsonl"),
    # CLI numbers
    ("optimize seed -1", lambda f: ["gait", "optimize", "PER", "--mode", "hybrid", "--seed", "-1",
                                    "--db", f.root / "o.db"], "--seed"),
    ("optimize seed 1e26", lambda f: ["gait", "optimize", "PER", "--mode", "hybrid", "--seed",
                                      "99999999999999999999999999", "--db", f.root / "o.db"], "--seed"),
    ("optimize threads -2", lambda f: ["gait", "optimize", "PER", "--mode", "hybrid", "--seed", "1",
                                       "--threads", "-2", "--db", f.root / "o.db"], "--threads"),
    ("bench reconfig sizes abc", lambda f: ["bench", "reconfig", "--sizes", "abc"], "--sizes"),
    ("bench reconfig sizes 0", lambda f: ["bench", "reconfig", "--sizes", "0"], "--sizes"),
    ("bench reconfig sizes -4", lambda f: ["bench", "reconfig", "--sizes", "-4"], "--sizes"),
    ("clouds show order x", lambda f: ["reconfig", "clouds", "show", "--type", "SRZ", "--from", "0,0,0,0,0,0",
                                       "--to", "1,0,0,0,0,0", "--order", "x"], "--order"),
    # accepted but wrong
    ("actuated []", lambda f: ["gait", "random", _robot(f, "actuated", []), "-n", "2", "--seed", "1",
                               "--duration", "0.1"], "actuated"),
    ("render angle nan", lambda f: ["robot", "render", "PER", "-o", f.root / "x.png", "--angle", "A/M0=nan"],
     "--angle"),
    ("floor friction -1", lambda f: ["gait", "eval", "PER", "--gait",
                                     _gait(f, "evaluation", "floor_friction", -1)], "evaluation.floor_friction"),
    ("gait R 1e300", lambda f: ["gait", "eval", "PER", "--gait", _gait(f, "R", "A/M0", 1e300)], "R.A/M0"),
    ("gait nu 1e300", lambda f: ["gait", "eval", "PER", "--gait", _gait(f, "evaluation", "nu_hz", 1e300)],
     "evaluation.nu_hz"),
    ("angle 1e300", lambda f: ["robot", "show", _robot(f, "initial_angles", {"A/M0": 1e300})],
     "initial_angles.A/M0"),
    ("unknown recipe key", lambda f: ["reconfig", "run", "--recipe", _recipe(f, lambda d: d.update(colour="red")),
                                      "--type", "SRZ"], "colour"),
    ("gait best of no database", lambda f: ["gait", "best", "--db", f.root / "empty.db", "-o", f.root / "b.json"],
     "empty.db"),
]


@pytest.mark.parametrize(("args", "names"), [pytest.param(a, n, id=c) for c, a, n in CASES])
def test_reproduction_is_one_line_and_exit_2(tmp_path: Path, args: Args, names: str) -> None:
    files = write_inputs(tmp_path)
    argv = args(files)
    before = {p for p in tmp_path.rglob("*")}
    line = error_line(run_cli(*argv))
    assert names in line
    assert {p for p in tmp_path.rglob("*")} == before, "a refused command wrote a file"
