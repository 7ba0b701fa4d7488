"""Every command that writes checks its output location before its work (issue 13 items 7, 12)."""

from __future__ import annotations

import time
from pathlib import Path

import pytest

from fst_drake.cli.main import main
from tests.conftest import CAR, SCENARIOS


def _cannot_write(folder: Path) -> bool:
    try:
        probe = folder / ".probe"
        probe.write_text("x")
        probe.unlink()
        return False
    except OSError:
        return True


@pytest.fixture
def read_only(tmp_path):
    """A folder nobody running the tests can write into (read-only for a user; for root, which
    ignores permissions, a read-only file system such as /sys)."""
    ro = tmp_path / "ro"
    ro.mkdir()
    ro.chmod(0o555)
    try:
        if _cannot_write(ro):
            yield ro
        elif Path("/sys/fs").is_dir() and _cannot_write(Path("/sys/fs")):
            yield Path("/sys/fs")
        else:
            pytest.skip("no unwritable folder here")
    finally:
        ro.chmod(0o755)


COMMANDS = {
    "run": lambda out: ["run", str(SCENARIOS / "static.yaml"), "--out", str(out)],
    "view --html": lambda out: ["view", "no-such-run", "--html", str(out)],
    "loads": lambda out: ["loads", "no-such-run", "--out", str(out)],
    "loadcase": lambda out: ["loadcase", "--cases", str(CAR / "load_cases.yaml"), "--out", str(out)],
    "compare": lambda out: ["compare", "no-such-a", "no-such-b", "--out", str(out)],
    "kc": lambda out: ["kc", "--out", str(out)],
    "sweep": lambda out: [
        "sweep",
        str(SCENARIOS / "static.yaml"),
        "--vary",
        "time_step=0.001:0.002:2",
        "--out",
        str(out),
    ],
    "tire plot": lambda out: ["tire", "plot", str(CAR / "tires" / "fst05e_10in.tir"), "--out", str(out)],
}


@pytest.mark.parametrize("command", list(COMMANDS))
def test_an_unwritable_out_is_one_line_and_exit_2_before_the_work(command, read_only, capsys):
    out = read_only / "result"
    # Refused before any simulation, rig or solve: the command's own CPU time (not wall time, which
    # the machine's load stretches) stays at what reading its inputs costs, far under the work's.
    cpu0 = time.process_time()
    assert main(COMMANDS[command](out)) == 2
    assert time.process_time() - cpu0 < 5.0
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1 and err.startswith("fst-drake: ")
    assert str(out) in err and "expected a location that can be written" in err
    assert not out.exists()


def test_an_out_inside_a_file_is_refused(tmp_path, capsys):
    f = tmp_path / "a_file"
    f.write_text("")
    assert main(COMMANDS["loadcase"](f / "out")) == 2
    assert "not a folder" in capsys.readouterr().err


@pytest.mark.slow
def test_default_outputs_go_under_runs_in_the_working_directory(tmp_path, monkeypatch, capsys):
    """``tire plot`` wrote next to the .tir (into the package's models) and ``compare``/``loads``/
    ``loadcase`` into loads/: every default is runs/ in the working directory."""
    monkeypatch.chdir(tmp_path)
    assert main(["tire", "plot", str(CAR / "tires" / "fst05e_10in.tir")]) == 0
    made = [p for p in (tmp_path / "runs").iterdir()]
    assert len(made) == 1 and made[0].name.startswith("tire-fst05e_10in-") and any(made[0].glob("*.png"))
    assert not any((CAR / "tires").glob("*_plots"))
    assert main(["loadcase", "--az", "1.0", "--name", "static", "--no-plots", "--method", "design"]) == 0
    assert any(p.name.startswith("loadcase-") for p in (tmp_path / "runs").iterdir())
    assert not (tmp_path / "loads").exists()
