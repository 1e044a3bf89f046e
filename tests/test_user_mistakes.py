"""What a user tries: bad values, bad files, folders holding other files, inputs given as
outputs, unwritable places, over every sub-command.

Each row of :data:`MISTAKES` runs the command line in this process (the parser is the
one ``python -m matfly_core`` builds) inside a workspace holding a book, a small dataset,
damaged copies of its labels, a folder of the user's own files and a plain file. The
promise checked (README, "When something is wrong"): exit code 2, one line ``error: ...``
that names the bad value (the row's ``names``), no traceback, and every file of the
workspace byte for byte as it was before (hashed), nothing added.
"""
from __future__ import annotations

import hashlib
import json
import os
import shutil
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest

from matfly_core.cli import main
from matfly_core.common.io import write_marker

ROOT = Path(__file__).resolve().parents[1]

TRUTH_HEAD = "path,index,alpha,beta,x,y,w,h\n"


def _dataset(folder: Path, rows: int = 3, truth: str | None = None) -> None:
    import cv2
    (folder / "positives").mkdir(parents=True)
    (folder / "negatives").mkdir()
    img = np.full((24, 32, 3), 90, np.uint8)
    lines = []
    for k in range(rows):
        cv2.imwrite(str(folder / "positives" / f"{k:06d}.png"), img)
        cv2.imwrite(str(folder / "negatives" / f"{k:06d}.png"), img)
        lines.append(f"positives/{k:06d}.png,{k},0.0,1.2,4,4,10,8\n")
    (folder / "labels_truth.csv").write_text(TRUTH_HEAD + "".join(lines) if truth is None else truth)
    (folder / "negatives.txt").write_text("".join(f"negatives/{k:06d}.png\n" for k in range(rows)))
    (folder / "meta.json").write_text(json.dumps({"format": "test", "counts": {"positives": rows,
                                                                               "negatives": rows}}))
    write_marker(folder, "acquire")


@pytest.fixture(scope="module")
def workspace(tmp_path_factory) -> Path:
    ws = tmp_path_factory.mktemp("user")
    (ws / "book").mkdir()
    for name in ("00_world.ipynb", "README.md"):
        shutil.copy(ROOT / "book" / name, ws / "book" / name)
    shutil.copy(ROOT / "book" / "00_world.ipynb", ws / "nb.ipynb")
    _dataset(ws / "ds")
    _dataset(ws / "ds_empty", truth="")
    _dataset(ws / "ds_other", truth="a,b\n1,2\n")
    _dataset(ws / "ds_trunc", truth=TRUTH_HEAD + "positives/000000.png,0,0.0,1.2,4,4,10,8\n")
    _dataset(ws / "ds_cut", truth=TRUTH_HEAD + "positives/000000.png,0,0.0,1.2,4,4,10,8\npositives/000001.png,1,0.0")
    _dataset(ws / "ds_nan", truth=TRUTH_HEAD + "".join(f"positives/{k:06d}.png,{k},0,1,x,y,w,h\n" for k in range(3)))
    (ws / "mine" / "notes").mkdir(parents=True)               # the user's own files
    (ws / "mine" / "photo.txt").write_text("a photo")
    (ws / "mine" / "notes" / "todo.md").write_text("- buy milk")
    (ws / "afile").write_text("just a file")
    (ws / "study").mkdir()
    (ws / "study" / "report").write_text("a file where the report folder goes")
    return ws


def _hashes(root: Path) -> dict[str, str]:
    return {str(p.relative_to(root)): (hashlib.sha256(p.read_bytes()).hexdigest() if p.is_file() else "dir")
            for p in sorted(root.rglob("*"))}


# (command line, what the one line must name). Run in the workspace; "NEW" is a new folder.
MISTAKES = [
    # demo
    ("demo --out .", "current folder"),
    ("demo --out ..", "above"),
    ("demo --out mine", "'mine' holds files"),
    ("demo --out afile", "'afile' is a file"),
    ("demo --out afile/x", "afile"),
    ("demo --out /proc/x", "/proc/x"),
    ("demo --out NEW --width 100000000", "100000000"),
    ("demo --out NEW --frames 0", "0"),
    ("demo --out NEW --height abc", "abc"),
    ("demo --out NEW --frames 100000000", "100,000,000 frames"),
    # acquire
    ("acquire --out mine", "'mine' holds files"),
    ("acquire --out .", "current folder"),
    ("acquire --out NEW --workers 0", "0"),
    ("acquire --out NEW --workers -2", "-2"),
    ("acquire --out NEW --width 100000000", "100000000"),
    ("acquire --out NEW --alpha-steps 100000000", "frames"),
    ("acquire --out NEW --variation sunny", "sunny"),
    ("acquire", "--out"),
    ("acquire --out NEW --bogus 1", "--bogus"),
    # label, score-labels
    ("label ds_empty", "ds_empty/labels_truth.csv"),
    ("label ds_other", "column"),
    ("label ds_trunc", "has 1 rows"),
    ("label ds_cut", "line 3"),
    ("label ds_nan", "line 2"),
    ("label nowhere", "nowhere"),
    ("label ds --method magic", "magic"),
    ("label afile", "afile"),
    ("score-labels ds_empty", "is empty"),
    ("score-labels ds_other", "ds_other/labels_truth.csv"),
    ("score-labels ds_trunc", "1 rows"),
    ("score-labels ds --methods magic", "magic"),
    # train
    ("train ds --out mine", "'mine' is a folder"),
    ("train ds --out ds/haar.xml", "inside the input"),
    ("train ds --out mine/photo.txt", "mine/photo.txt"),
    ("train ds --out nb.ipynb", "nb.ipynb"),
    ("train ds_other --out NEW.xml", "column"),
    ("train ds_trunc --out NEW.xml", "1 rows"),
    ("train ds --stages 0 --out NEW.xml", "0"),
    ("train ds --feature sift --out NEW.xml", "sift"),
    ("train ds --out /proc/x.xml", "/proc/x.xml"),
    ("train nowhere --out NEW.xml", "nowhere"),
    # compare-detectors
    ("compare-detectors ds --out mine", "'mine' holds files"),
    ("compare-detectors ds --out ds", "is the input"),
    ("compare-detectors ds --out ds/cmp", "inside the input"),
    ("compare-detectors ds --out .", "current folder"),
    ("compare-detectors ds --out NEW --views -5", "-5"),
    ("compare-detectors ds --out NEW --runs haar:guess", "haar:guess"),
    ("compare-detectors ds_empty --out NEW", "is empty"),
    # score-detector
    ("score-detector --seeds 2,abc", "abc"),
    ("score-detector --out mine", "'mine' holds files"),
    ("score-detector --out .", "current folder"),
    ("score-detector --n 0", "0"),
    ("score-detector --conditions purple", "purple"),
    # fly
    ("fly --out mine", "'mine' holds files"),
    ("fly --out .", "current folder"),
    ("fly --out NEW --width 100000000", "100000000"),
    ("fly --out NEW --scenario chase", "chase"),
    ("fly --out NEW --duration soon", "soon"),
    ("fly --out NEW --car-color blurple", "blurple"),
    ("fly --out afile", "afile"),
    ("fly --out NEW --detector nowhere.xml", "nowhere.xml"),
    ("fly --out NEW --car-model nb.ipynb", "nb.ipynb"),
    ("fly --out NEW --record mp4", "'mp4'; allowed: rerun, rosbag"),
    ("fly --out mine --record rerun", "'mine' holds files"),
    # sweep, sweep-report
    ("sweep --grid scenario=nowhere --out NEW --dry-run", "nowhere"),
    ("sweep --grid scenario=chase --out NEW", "object_tracking"),
    ("sweep --grid seed=0..100000000 --out NEW --dry-run", "100000001"),
    ("sweep --grid seed=0..9999 --out NEW --dry-run", "--max-runs"),
    ("sweep --grid seed=0..1 --out NEW --max-runs 0", "0"),
    ("sweep --grid seed=0..1 --out afile/out", "afile"),
    ("sweep --grid seed=0..1 --out afile/out --dry-run", "afile"),
    ("sweep --grid seed=0..1 --out /proc/x", "/proc/x"),
    ("sweep --grid seed=0..1 --out .", "current folder"),
    ("sweep --grid seed=0..1 --out mine", "'mine' holds files"),
    ("sweep --grid colour=red --out NEW", "colour"),
    ("sweep --grid seed=0..1 --out NEW --record bag", "'bag'; allowed: rerun, rosbag"),
    ("sweep --grid record=mp4 --out NEW --dry-run", "'mp4'"),
    ("sweep --grid seed=0..1 --out ds", "acquire"),
    ("sweep-report mine", "mine"),
    ("sweep-report study", "study/report"),
    # bench
    ("bench --out mine", "'mine' holds files"),
    ("bench --out .", "current folder"),
    ("bench nothing --out NEW", "nothing"),
    # student, grade, site
    ("student --book book --out book", "is the input"),
    ("student --book book --out book/x", "inside the input"),
    ("student --book book --out .", "current folder"),
    ("student --book book --out mine", "'mine' holds files"),
    ("student --book nowhere --out NEW", "nowhere"),
    ("student --book book --out afile/x", "afile"),
    ("grade nb.ipynb --out nb.ipynb", "nb.ipynb"),
    ("grade nb.ipynb --out mine", "'mine' is a folder"),
    ("grade nb.ipynb --out mine/photo.txt", "mine/photo.txt"),
    ("grade nb.ipynb --out /proc/x", "/proc/x"),
    ("grade nowhere.ipynb", "nowhere.ipynb"),
    ("grade nb.ipynb --timeout -1", "-1"),
    ("site --book book --out book", "is the input"),
    ("site --book book --out /proc/x", "/proc/x"),
    ("site --book book --out NEW --cache afile/c", "afile/c"),
    ("site --book book --out mine", "'mine' holds files"),
    ("site --book book --out NEW --cache book", "book"),
    ("site --book book --out NEWSITE --cache NEWSITE/c", "NEWSITE/c"),
    # no command, an unknown one
    ("", "give a command"),
    ("levitate", "levitate"),
]


@pytest.mark.parametrize("line,names", MISTAKES, ids=[m[0] or "(none)" for m in MISTAKES])
def test_a_mistake_is_one_line_exit_2_and_costs_nothing(line, names, workspace, monkeypatch, capsys):
    monkeypatch.chdir(workspace)
    argv = [a.replace("NEWSITE", "new_site").replace("NEW", "new_out") for a in line.split()]
    names = names.replace("NEWSITE", "new_site")
    before = _hashes(workspace)
    code = main(argv)
    out, err = capsys.readouterr()
    lines = err.strip().splitlines()
    assert code == 2, (code, err)
    assert len(lines) == 1 and lines[0].startswith("error: "), err
    assert "Traceback" not in err
    assert names in lines[0], lines[0]
    assert _hashes(workspace) == before                       # nothing lost, nothing written


def test_the_real_command_line_has_no_traceback(workspace):
    """The same promise through ``python -m matfly_core`` (argparse's own error and a bad output place)."""
    for argv, names in ((["fly", "--width", "wide"], "wide"), (["demo", "--out", "."], "current folder")):
        before = _hashes(workspace)
        r = subprocess.run([sys.executable, "-m", "matfly_core", *argv], cwd=workspace, capture_output=True,
                           text=True, timeout=120, env=os.environ | {"PYTHONPATH": str(ROOT)})
        assert r.returncode == 2 and "Traceback" not in r.stderr
        assert len(r.stderr.strip().splitlines()) == 1 and names in r.stderr
        assert _hashes(workspace) == before


def test_force_replaces_a_folder_of_other_files_but_never_an_input(tmp_path, monkeypatch):
    from matfly_core.common.io import MARKER, check_output_dir, read_marker, staged_dir
    monkeypatch.chdir(tmp_path)
    (tmp_path / "mine").mkdir()
    (tmp_path / "mine" / "photo.txt").write_text("a photo")
    with pytest.raises(ValueError, match="photo.txt"):
        check_output_dir("mine", "fly")
    with staged_dir("mine", "fly", force=True) as tmp:            # the way out, asked for
        (tmp / "summary.json").write_text("{}")
    assert sorted(p.name for p in (tmp_path / "mine").iterdir()) == [MARKER, "summary.json"]
    assert read_marker(tmp_path / "mine")["command"] == "fly"
    check_output_dir("mine", "fly")                                # its own output: a rerun may replace it
    with pytest.raises(ValueError, match="output of `fly`"):
        check_output_dir("mine", "demo")
    (tmp_path / "book").mkdir()
    for out in ("book", "book/x", ".", str(tmp_path.parent)):
        with pytest.raises(ValueError):
            check_output_dir(out, "student", force=True, inputs=["book"])


def test_a_writer_killed_by_a_signal_leaves_no_temporary(tmp_path):
    """SIGTERM / SIGINT mid-write: the temporary sibling is removed and the old folder stays
    as it was; SIGKILL cannot be caught, so the next writer to the same place removes the
    temporary of the dead process."""
    from matfly_core.common.io import staged_dir
    script = ("import sys, time\n"
              "import matfly_core.cli as cli\n"
              "from matfly_core.common.io import staged_dir\n"
              "def slow(args):\n"
              "    with staged_dir(args.out, 'fly') as tmp:\n"
              "        (tmp / 'half.bin').write_bytes(b'x' * 1000)\n"
              "        print('writing', flush=True)\n"
              "        time.sleep(60)\n"
              "def build():\n"
              "    p = cli.OneLineParser(prog='slow')\n"
              "    s = p.add_subparsers().add_parser('slow')\n"
              "    s.add_argument('--out')\n"
              "    s.set_defaults(func=slow)\n"
              "    return p\n"
              "cli.build_parser = build\n"
              "sys.exit(cli.main(['slow', '--out', sys.argv[1]]))\n")
    for sig in (signal.SIGTERM, signal.SIGINT, signal.SIGKILL):
        out = tmp_path / f"flight_{sig.name}"
        out.mkdir()
        (out / ".matfly-output.json").write_text('{"command": "fly", "version": "0"}')
        (out / "summary.json").write_text("old run")
        # the child takes SIGINT as a terminal would give it: a test run started in the
        # background of a shell inherits SIGINT ignored, and Python then keeps it ignored
        proc = subprocess.Popen([sys.executable, "-c", script, str(out)], stdout=subprocess.PIPE, text=True,
                                env=os.environ | {"PYTHONPATH": str(ROOT)},
                                preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_DFL))
        assert proc.stdout.readline().strip() == "writing"
        assert len(list(tmp_path.glob(f".{out.name}.tmp-*"))) == 1
        proc.send_signal(sig)
        proc.wait(timeout=30)
        left = list(tmp_path.glob(f".{out.name}.tmp-*"))
        assert (out / "summary.json").read_text() == "old run"      # the old folder as it was
        if sig == signal.SIGKILL:
            assert len(left) == 1                                    # nothing can run in a killed process
            with staged_dir(out, "fly") as tmp:                      # the next writer sweeps it away
                (tmp / "summary.json").write_text("new run")
            assert not list(tmp_path.glob(f".{out.name}.*"))
            assert (out / "summary.json").read_text() == "new run"
        else:
            assert proc.returncode in (130, 128 + signal.SIGTERM), proc.returncode
            assert left == []


def test_scores_json_is_valid_json_when_a_rate_is_undefined(tmp_path):
    """A rate over no frames (nothing found: no wrong-box rate) is null, never NaN."""
    from matfly_core.common.io import json_text
    text = json_text({"wrong_rate": float("nan"), "n": np.int64(3), "iou": [np.float64("inf"), 0.5]})
    assert json.loads(text) == {"wrong_rate": None, "n": 3, "iou": [None, 0.5]}
    assert "NaN" not in text and "Infinity" not in text


def test_a_file_writer_killed_outright_leaves_a_temporary_the_next_write_removes(tmp_path):
    """A file is written to ``.NAME.tmp-PID-*`` and renamed; a process killed by SIGKILL
    mid-write leaves that file, and the next write of the same file removes it (its pid is
    gone); a live process's temporary is left alone."""
    from matfly_core.common.io import atomic_write_text
    proc = subprocess.Popen([sys.executable, "-c",
                             "import sys, time\n"
                             "from matfly_core.common.io import atomic_write_with\n"
                             "def slow(tmp):\n"
                             "    open(tmp, 'w').write('half')\n"
                             "    print('writing', flush=True)\n"
                             "    time.sleep(60)\n"
                             "atomic_write_with(sys.argv[1], slow)\n", str(tmp_path / "scores.json")],
                            stdout=subprocess.PIPE, text=True, env=os.environ | {"PYTHONPATH": str(ROOT)})
    assert proc.stdout.readline().strip() == "writing"
    proc.kill()
    proc.wait(timeout=30)
    assert len(list(tmp_path.glob(".scores.json.tmp-*"))) == 1
    atomic_write_text(tmp_path / "scores.json", "{}")
    assert sorted(p.name for p in tmp_path.iterdir()) == ["scores.json"]
