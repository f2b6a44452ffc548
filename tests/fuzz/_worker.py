"""A warm bridgesim process for the fuzz (started by :class:`_harness.Worker`; not a test module).

It imports the CLI once, caps its address space (``RLIMIT_AS``), warms the numba kernels by running the
configs named on the command line, and then serves one command per request: a JSON line on stdin
``{"argv": [...]}`` gives a JSON line ``{"code", "stdout", "stderr", "exception", "traceback"}`` on the file
descriptor named by ``BRIDGESIM_FUZZ_FD`` (stdout and stderr of the process go to a log file, so that
nothing a library prints can corrupt the answers).  The commands run through typer's ``CliRunner`` in this
process, so that a case costs no interpreter start-up or kernel compilation; a case that hangs or crashes
the process is the parent's to detect (it kills this process and starts another).
"""

from __future__ import annotations

import json
import os
import resource
import sys
import tempfile
import traceback


def _cap_memory() -> None:
    limit = int(os.environ.get("BRIDGESIM_FUZZ_MAX_AS", str(6 * 2**30)))
    if limit > 0:
        resource.setrlimit(resource.RLIMIT_AS, (limit, limit))
        # the work bounds must refuse what the cap would kill: a third of the cap for the arrays the runs
        # allocate (the interpreter, numba and the libraries take about 1 GiB of address space)
        os.environ.setdefault("BRIDGESIM_MAX_MEMORY", str(limit // 3))
    # likewise a run the hang detector would interrupt must be refused first: the estimates are on the fast side,
    # real runs took 1-4x them, so a quarter of the hang bound
    hang = float(os.environ.get("BRIDGESIM_FUZZ_HANG_S", "30"))
    os.environ.setdefault("BRIDGESIM_MAX_TIME", f"{hang / 4:g}s")


def _invoke(app, argv: list[str]) -> dict:
    from typer.testing import CliRunner

    res = CliRunner().invoke(app, argv)
    exc = res.exception
    tb = None
    if exc is not None and not isinstance(exc, SystemExit):
        tb = "".join(traceback.format_exception(type(exc), exc, exc.__traceback__))
    return {"code": res.exit_code, "stdout": res.stdout, "stderr": res.stderr,
            "exception": None if exc is None or isinstance(exc, SystemExit) else repr(exc)[:2000],
            "traceback": tb}


def main() -> None:
    out = os.fdopen(int(os.environ["BRIDGESIM_FUZZ_FD"]), "w", buffering=1)
    _cap_memory()
    from bridgesim.cli import app

    with tempfile.TemporaryDirectory(prefix="fuzz-warm-") as tmp:
        for cfg in sys.argv[1:]:  # compile (or load from the cache) every kernel the cases use
            r = _invoke(app, ["run", cfg, "--out", tmp, "--force"])
            if r["code"] != 0:
                out.write(json.dumps({"ready": False, "warmup": cfg, **r}) + "\n")
                return
    out.write(json.dumps({"ready": True}) + "\n")
    for line in sys.stdin:
        req = json.loads(line)
        try:
            ans = _invoke(app, req["argv"])
        except BaseException as exc:  # noqa: BLE001 - CliRunner itself failed: report it, keep serving
            ans = {"code": None, "stdout": "", "stderr": "", "exception": repr(exc)[:2000],
                   "traceback": traceback.format_exc()}
        out.write(json.dumps(ans) + "\n")


if __name__ == "__main__":
    main()
