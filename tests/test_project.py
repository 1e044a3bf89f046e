"""The project's own promises: pinned requirements, the CLI's error contract."""
import re
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]


def test_every_requirement_is_pinned():
    for name in ("environment.txt", "environment-bench.txt", "environment-bench-nodeps.txt"):
        for line in (ROOT / name).read_text().splitlines():
            line = line.strip()
            if not line or line.startswith("#") or line == "-e .":
                continue
            assert re.fullmatch(r"[A-Za-z0-9_.\-\[\]]+==[0-9][0-9A-Za-z.\-+]*", line), f"{name}: not pinned: {line}"
    assert "-e ." in (ROOT / "environment.txt").read_text().splitlines()
    assert "opencv-contrib-python-headless==" in (ROOT / "environment.txt").read_text()


def _cli(*args):
    return subprocess.run([sys.executable, "-m", "matfly_core", *args], capture_output=True, text=True,
                          cwd=ROOT, timeout=120)


def test_cli_help_lists_commands():
    r = _cli("--help")
    assert r.returncode == 0
    assert "bench" in r.stdout


def test_cli_bad_input_is_one_clear_line():
    r = _cli("bench", "no-such-suite", "--out", str(ROOT / "runs" / "test-bench"))
    assert r.returncode == 2
    assert "unknown bench suite 'no-such-suite'" in r.stderr
    assert "Traceback" not in r.stderr


# every command that writes, with an output place that cannot be written: one line, exit 2,
# before any work (the dataset folder of train/compare need not even exist for this check)
WRITERS = [
    ["demo", "--out", "{bad}"],
    ["fly", "--duration", "1", "--out", "{bad}"],
    ["acquire", "--out", "{bad}"],
    ["label", "{bad}"],
    ["score-labels", "{bad}"],
    ["train", "{tmp}/dataset", "--out", "{bad}/haar.xml"],
    ["compare-detectors", "{tmp}/dataset", "--out", "{bad}"],
    ["bench", "fly", "--out", "{bad}"],
    ["score-real", "--dashcam", "--out", "{bad}"],
]


@pytest.mark.parametrize("argv", WRITERS, ids=lambda a: a[0])
@pytest.mark.parametrize("where", ["proc", "file"])
def test_an_unwritable_output_is_one_line_and_exit_2(argv, where, tmp_path, capsys):
    from matfly_core.cli import main
    if where == "proc":
        if not Path("/proc").is_dir():
            pytest.skip("no /proc on this system")
        bad = "/proc/matfly-out"                 # /proc takes no new entries, even from root
    else:
        (tmp_path / "a_file").write_text("x")
        bad = str(tmp_path / "a_file" / "out")    # under a file: no folder can be made
    before = sorted(p.name for p in tmp_path.iterdir())
    assert main([a.format(bad=bad, tmp=tmp_path) for a in argv]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and err[0].startswith("error: cannot write the ") and bad in err[0], err
    assert sorted(p.name for p in tmp_path.iterdir()) == before           # nothing written
    assert not Path(bad).exists()


def test_check_writable_leaves_nothing_behind(tmp_path):
    from matfly_core.common.io import check_writable
    out = tmp_path / "new" / "deeper"
    assert check_writable(out) == out and check_writable(out, replace=True) == out
    assert list(tmp_path.iterdir()) == []            # the probe folder is gone, nothing made
