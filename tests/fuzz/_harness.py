"""Parent side of the fuzz's warm worker (:mod:`_worker`): send a command, wait at most a bound, restart on a hang.

A hang detector, not a timing test: the bound is generous (``HANG_S``), and a command past it is interrupted
(SIGTERM, then SIGKILL after a grace period) and reported as a hang; the worker is then restarted.
"""

from __future__ import annotations

import json
import os
import select
import signal
import subprocess
import sys
import tempfile
import time
from dataclasses import dataclass
from pathlib import Path

WORKER = Path(__file__).with_name("_worker.py")
#: a hang detector: a case past this many seconds is a failure (a generous bound, not a speed test)
HANG_S = float(os.environ.get("BRIDGESIM_FUZZ_HANG_S", "30"))
#: start-up and warm-up of the worker (imports, numba kernels compiled or loaded from the cache)
WARMUP_S = 600.0
#: after SIGTERM, how long a hung command may take to clean up and answer before SIGKILL
GRACE_S = 5.0


@dataclass
class Answer:
    code: int | None  #: exit code; None when the command did not finish (hang or crash)
    stdout: str
    stderr: str
    exception: str | None  #: an exception that escaped the CLI (a traceback), or why the worker gave no answer
    traceback: str | None
    elapsed: float
    hang: bool = False
    crash: bool = False


class Worker:
    """One warm ``_worker.py`` process; ``run(argv)`` returns an :class:`Answer`."""

    def __init__(self, warmup: list[str]):
        self.warmup = list(warmup)
        self.proc: subprocess.Popen | None = None
        self.restarts = 0
        self.log = Path(tempfile.mkstemp(prefix="fuzz-worker-", suffix=".log")[1])

    def _start(self) -> None:
        r, w = os.pipe()
        env = {**os.environ, "BRIDGESIM_FUZZ_FD": str(w), "OMP_NUM_THREADS": "1", "OPENBLAS_NUM_THREADS": "1",
               "MKL_NUM_THREADS": "1", "PYTHONWARNINGS": "default"}
        with open(self.log, "ab") as log:
            self.proc = subprocess.Popen([sys.executable, str(WORKER), *self.warmup], stdin=subprocess.PIPE,
                                         stdout=log, stderr=log, pass_fds=(w,), env=env, text=True,
                                         start_new_session=True)
        os.close(w)
        self._r = os.fdopen(r, "r")
        ready = self._read(WARMUP_S)
        if ready is None or not json.loads(ready).get("ready"):
            tail = self.log.read_text(errors="replace")[-3000:]
            self.close()
            raise RuntimeError(f"the fuzz worker did not start: {ready!r}\n{tail}")

    def _read(self, timeout: float) -> str | None:
        ready, _, _ = select.select([self._r], [], [], timeout)
        if not ready:
            return None
        line = self._r.readline()
        return line or None

    def close(self) -> None:
        if self.proc is not None:
            if self.proc.poll() is None:
                os.killpg(self.proc.pid, signal.SIGKILL)
            self.proc.wait()
            self.proc = None
            self._r.close()

    def run(self, argv: list[str], bound: float = HANG_S) -> Answer:
        if self.proc is None or self.proc.poll() is not None:
            if self.proc is not None:
                self.close()
                self.restarts += 1
            self._start()
        t0 = time.monotonic()
        try:
            self.proc.stdin.write(json.dumps({"argv": argv}) + "\n")
            self.proc.stdin.flush()
        except BrokenPipeError:
            pass
        line = self._read(bound)
        elapsed = time.monotonic() - t0
        if line is not None:
            a = json.loads(line)
            return Answer(a["code"], a["stdout"], a["stderr"], a["exception"], a["traceback"], elapsed)
        if self.proc.poll() is not None:  # it died: a segfault, the kernel's OOM killer, os._exit ...
            rc = self.proc.returncode
            self.close()
            self.restarts += 1
            return Answer(None, "", "", f"the worker process died (returncode {rc})", None, elapsed, crash=True)
        # a hang: interrupt it as a user would (SIGTERM), let it clean up, then kill it
        os.kill(self.proc.pid, signal.SIGTERM)
        line = self._read(GRACE_S)
        elapsed = time.monotonic() - t0
        a = json.loads(line) if line else {}
        self.close()
        self.restarts += 1
        return Answer(a.get("code"), a.get("stdout", ""), a.get("stderr", ""),
                      f"no answer within {bound:g} s (a hang); after SIGTERM: exit {a.get('code')}",
                      a.get("traceback"), elapsed, hang=True)
