"""Fault injection on run folders: full disks, file size limits, unusable output roots, corrupt results, locks.

Every fault must end with a clear message naming the path and the cause, the exit code of the contract
(1 for a failed run with error.txt, 2 for an unusable output root given by the user), and nothing left in the run
folder but config.yaml, log.txt and error.txt (no .lock, no *.partial, no *.tmp).
"""

from __future__ import annotations

import errno
import json
import os
import shutil
import socket
import subprocess
import sys
from pathlib import Path

import pytest
from typer.testing import CliRunner

from bridgesim.cli import app
from bridgesim.config import load
from bridgesim.io import runs
from bridgesim.runner import execute, run_directory

KEPT = {runs.CONFIG, runs.LOG, runs.ERROR}


def _leftovers(directory: Path) -> set[str]:
    return {p.name for p in directory.iterdir()} - KEPT


def _history(girder_config, t_end: float = 60.0) -> Path:
    """A fast run whose run.h5 is a few hundred kB (a time history)."""
    return girder_config(analysis={"kind": "time_history", "output_every": 1},
                         solver={"kind": "rk4", "dt": 0.02, "t_end": t_end})


def _can_mount_tmpfs(tmp_path: Path) -> bool:
    probe = tmp_path / "probe"
    probe.mkdir()
    ok = subprocess.run(["mount", "-t", "tmpfs", "-o", "size=64k", "tmpfs", str(probe)], capture_output=True).returncode == 0
    if ok:
        subprocess.run(["umount", str(probe)], check=True)
    return ok


@pytest.fixture
def tmpfs(tmp_path):
    """Mount a small tmpfs (a real full disk or a real read-only file system); skip where mounting is not allowed."""
    if not _can_mount_tmpfs(tmp_path):
        pytest.skip("cannot mount a tmpfs here (needs root in a privileged container)")
    mounted: list[Path] = []

    def mount(size: str = "64k", readonly: bool = False) -> Path:
        d = tmp_path / f"fs{len(mounted)}"
        d.mkdir()
        opts = f"size={size}" + (",ro" if readonly else "")
        subprocess.run(["mount", "-t", "tmpfs", "-o", opts, "tmpfs", str(d)], check=True)
        mounted.append(d)
        return d

    yield mount
    for d in mounted:
        subprocess.run(["umount", "-l", str(d)], check=False)


@pytest.mark.parametrize("code", [errno.ENOSPC, errno.EFBIG])
def test_an_injected_full_disk_fails_the_run_cleanly(girder_config, monkeypatch, code):
    exp = load(girder_config())
    real_write = os.write

    def write(fd, data):
        if os.readlink(f"/proc/self/fd/{fd}").endswith(".partial"):
            raise OSError(code, os.strerror(code))
        return real_write(fd, data)

    monkeypatch.setattr(os, "write", write)
    out = execute(exp)
    assert out.status == "failed" and os.strerror(code) in out.error and "run.h5.partial" in out.error
    assert _leftovers(out.directory) == set()
    assert os.strerror(code) in (out.directory / runs.ERROR).read_text()


def test_a_disk_too_full_even_for_error_txt_still_reports_and_cleans_up(girder_config, monkeypatch):
    exp = load(girder_config())
    real_write = os.write
    monkeypatch.setattr(os, "write", lambda fd, data: (_ for _ in ()).throw(OSError(errno.ENOSPC, "No space left on device"))
                        if os.readlink(f"/proc/self/fd/{fd}").rsplit("/", 1)[-1].startswith(("run.h5", "error.txt"))
                        else real_write(fd, data))
    out = execute(exp)
    assert out.status == "failed" and "No space left on device" in out.error
    assert _leftovers(out.directory) == set() and not (out.directory / runs.ERROR).exists()


def test_a_real_file_size_limit_is_efbig_not_sigxfsz(girder_config, tmp_path):
    cfg = _history(girder_config)
    warm = subprocess.run([sys.executable, "-m", "bridgesim", "run", str(cfg), "-o", str(tmp_path / "warm")],
                          capture_output=True, text=True, timeout=300)  # numba's cache is written here, not under the limit
    assert warm.returncode == 0, warm.stderr
    r = subprocess.run(["bash", "-c", f'ulimit -f 40; exec "{sys.executable}" -m bridgesim run "{cfg}"'],
                       capture_output=True, text=True, timeout=300)
    assert r.returncode == 1, (r.returncode, r.stderr)
    assert "File too large" in r.stderr and "run.h5.partial" in r.stderr and "Traceback" not in r.stderr
    d = Path(r.stdout.strip().splitlines()[-1])
    assert _leftovers(d) == set() and "File too large" in (d / runs.ERROR).read_text()


def test_a_real_full_disk_is_exit_1_not_a_segfault(girder_config, tmpfs):
    root = tmpfs("64k")
    r = subprocess.run([sys.executable, "-m", "bridgesim", "run", str(_history(girder_config)), "-o", str(root)],
                       capture_output=True, text=True, timeout=300)
    assert r.returncode == 1, (r.returncode, r.stderr)
    assert "No space left on device" in r.stderr and "Traceback" not in r.stderr
    (d,) = list(root.glob("t/*"))
    assert _leftovers(d) == set()


def test_a_read_only_output_root_is_exit_2_naming_it(girder_config, tmpfs):
    root = tmpfs("64k", readonly=True)
    res = CliRunner().invoke(app, ["run", str(girder_config()), "-o", str(root / "runs")])
    assert res.exit_code == 2 and "Read-only file system" in res.stderr and str(root) in res.stderr


@pytest.mark.parametrize("code", [errno.EROFS, errno.EACCES])
def test_an_injected_unwritable_output_root_is_exit_2(girder_config, monkeypatch, code):
    real = os.open

    def deny(path, *a, **k):
        if ".probe" in str(path):
            raise OSError(code, os.strerror(code), str(path))
        return real(path, *a, **k)

    monkeypatch.setattr(os, "open", deny)
    res = CliRunner().invoke(app, ["run", str(girder_config())])
    assert res.exit_code == 2 and os.strerror(code) in res.stderr
    assert res.exception is None or isinstance(res.exception, SystemExit)


@pytest.mark.parametrize("root", ["file", "/proc/bridgesim-no", "/sys/bridgesim-no"])
def test_an_output_root_that_is_a_file_or_a_pseudo_filesystem_is_exit_2(girder_config, tmp_path, root):
    if root == "file":
        root = str(tmp_path / "plain-file")
        Path(root).write_text("x")
    res = CliRunner().invoke(app, ["run", str(girder_config()), "-o", root])
    assert res.exit_code == 2, res.stderr
    assert res.stderr.startswith("error: cannot write run folders under ") and root in res.stderr


def _corrupt(kind: str, directory: Path, other: Path) -> None:
    f = directory / runs.RESULT
    if kind == "truncated":
        os.truncate(f, 5000)
    elif kind == "bit-flipped":
        data = bytearray(f.read_bytes())
        data[len(data) // 2] ^= 0x10
        f.write_bytes(bytes(data))
    elif kind == "foreign":  # another run's file, with its matching sidecar
        shutil.copy(other / runs.RESULT, f)
        shutil.copy(other / runs.CHECKSUM, directory / runs.CHECKSUM)
    elif kind == "no-sidecar-truncated":
        (directory / runs.CHECKSUM).unlink()
        os.truncate(f, 3000)


@pytest.mark.parametrize("kind", ["truncated", "bit-flipped", "foreign", "no-sidecar-truncated"])
def test_a_corrupt_run_h5_is_moved_aside_and_recomputed(girder_config, kind):
    exp = load(girder_config())
    other = execute(load(girder_config(), ["seed=99"])).directory
    first = execute(exp)
    _corrupt(kind, first.directory, other)
    assert not runs.is_complete(first.directory)
    again = execute(exp)
    assert again.status == "done" and any("moved it to run.h5.corrupt-" in m for m in again.messages)
    assert runs.is_complete(first.directory) and list(first.directory.glob("run.h5.corrupt-*"))


def test_a_complete_run_without_a_sidecar_is_still_reused(girder_config):
    exp = load(girder_config())
    d = execute(exp).directory
    (d / runs.CHECKSUM).unlink()  # written by an older bridgesim: verified by content
    assert execute(exp).status == "reused"


def _lock_of(pid: int, **extra) -> str:
    return json.dumps({"pid": pid, "start": runs._start_time(pid), "host": socket.gethostname(), **extra})


@pytest.mark.parametrize(("content", "taken"), [
    ("", False),                       # empty: not a lock bridgesim writes (refused, clear message)
    ("garbage", False),
    ("1", True),                       # pid-only (older versions), a live process that is not bridgesim
    ("99999999999999999999999", True),  # a pid too large for the OS: dead
    ("LIVE-WRONG-START", True),        # the pid runs, but it is another process than the one that locked
    ("LIVE", False),
    ("OTHER-HOST", False),             # cannot be checked from here: respected
])
def test_stale_and_foreign_locks(tmp_path, other_process, content, taken):
    d = tmp_path / "run"
    d.mkdir()
    pid = other_process.pid
    content = {"LIVE": _lock_of(pid), "LIVE-WRONG-START": json.dumps({"pid": pid, "start": "1", "host": socket.gethostname()}),
               "OTHER-HOST": json.dumps({"pid": pid, "start": "1", "host": "elsewhere.example"})}.get(content, content)
    (d / runs.LOCK).write_text(content)
    if taken:
        with runs.locked(d):
            assert json.loads((d / runs.LOCK).read_text())["pid"] == os.getpid()
        assert not (d / runs.LOCK).exists()
    else:
        with pytest.raises(runs.RunLocked, match=str(d)):
            with runs.locked(d):
                pass
        assert (d / runs.LOCK).read_text() == content  # a live or unreadable lock is never removed


def test_a_lock_that_is_a_directory_is_a_clear_error(tmp_path):
    d = tmp_path / "run"
    (d / runs.LOCK).mkdir(parents=True)
    with pytest.raises(runs.RunLocked, match="is a directory"):
        with runs.locked(d):
            pass


_RACER = """
import json, sys, time
from pathlib import Path
from bridgesim.io import runs
d, log = Path(sys.argv[1]), Path(sys.argv[2])
got = 0
deadline = time.time() + 60
while got < 3 and time.time() < deadline:
    try:
        with runs.locked(d):
            t0 = time.time(); time.sleep(0.05); t1 = time.time()
        with open(log, "a") as fh:
            fh.write(json.dumps([t0, t1]) + "\\n")
        got += 1
    except runs.RunLocked:
        time.sleep(0.001)
"""


def test_racing_writers_never_hold_the_lock_together(tmp_path):
    d = tmp_path / "run"
    log = tmp_path / "held.jsonl"
    procs = [subprocess.Popen([sys.executable, "-c", _RACER, str(d), str(log)]) for _ in range(4)]
    for p in procs:
        assert p.wait(timeout=120) == 0
    spans = sorted(json.loads(line) for line in log.read_text().splitlines())
    assert len(spans) == 12
    for (a0, a1), (b0, b1) in zip(spans, spans[1:]):
        assert b0 >= a1, "two processes held the lock at once"
    assert not (d / runs.LOCK).exists() and not list(d.glob(".lock.*"))


def test_a_lock_is_visible_only_with_its_owner_written(tmp_path, monkeypatch):
    d = tmp_path / "run"
    seen: list[str] = []
    real_link = os.link

    def link(src, dst, *a, **k):
        real_link(src, dst, *a, **k)
        seen.append(Path(dst).read_text())  # the moment the lock exists, it names its owner

    monkeypatch.setattr(os, "link", link)
    with runs.locked(d):
        pass
    assert json.loads(seen[0])["pid"] == os.getpid()
    assert json.loads(seen[0])["start"] == runs._start_time(os.getpid())


def test_a_live_writer_is_not_mistaken_for_stale_while_it_runs(girder_config, other_process):
    exp = load(girder_config())
    d = run_directory(exp)
    d.mkdir(parents=True)
    (d / runs.LOCK).write_text(_lock_of(other_process.pid))
    res = CliRunner().invoke(app, ["run", str(girder_config())])
    assert res.exit_code == 2 and f"being written by process {other_process.pid}" in res.stderr
    assert (d / runs.LOCK).exists()  # the lock stays until its owner goes


def test_without_hard_links_the_lock_falls_back_to_an_exclusive_create(tmp_path, monkeypatch):
    def no_links(*a, **k):
        raise OSError(errno.EPERM, "Operation not permitted")

    monkeypatch.setattr(os, "link", no_links)
    d = tmp_path / "run"
    with runs.locked(d):
        assert json.loads((d / runs.LOCK).read_text())["pid"] == os.getpid()
        with pytest.raises(runs.RunLocked):  # held by this process: a second holder is refused
            (d / runs.LOCK).write_text(_lock_of(os.getppid()))
            with runs.locked(d):
                pass
    assert json.loads((d / runs.LOCK).read_text())["pid"] == os.getppid()  # not ours any more: left alone
