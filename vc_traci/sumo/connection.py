"""libsumo or traci, chosen in one place; SUMO binaries from the eclipse-sumo wheel."""

from __future__ import annotations

import os
import sys
from contextlib import contextmanager

from ..errors import VcTraciError


class SumoError(VcTraciError):
    """SUMO refused the scenario or stopped with an error."""


def ensure_sumo_home() -> None:
    """Point SUMO_HOME at the eclipse-sumo wheel if unset (only silences SUMO's warnings)."""
    if not os.environ.get("SUMO_HOME"):
        try:
            import sumo

            os.environ["SUMO_HOME"] = sumo.SUMO_HOME
        except ImportError:  # a system SUMO may still be on PATH
            pass


def sumo_version() -> str:
    """The libsumo version (``unknown`` when it cannot be told)."""
    try:
        import libsumo
    except ImportError:
        return "not installed"
    return str(getattr(libsumo, "__version__", None) or "unknown")


def sumo_binary(gui: bool = False) -> str:
    import sumolib

    ensure_sumo_home()
    return sumolib.checkBinary("sumo-gui" if gui else "sumo")


def api_module(gui: bool = False):
    """libsumo (in-process, fast) for batch runs; traci (socket) for sumo-gui."""
    if gui:
        import traci

        return traci
    import libsumo

    return libsumo


def sumo_errors(api) -> tuple[type[BaseException], ...]:
    """The exception types ``api`` raises for SUMO errors."""
    return (api.TraCIException, api.FatalTraCIError)


def check_display() -> None:
    """sumo-gui needs a display: say so at once instead of traci's 60 s of retries."""
    if sys.platform.startswith("linux") and not (
        os.environ.get("DISPLAY") or os.environ.get("WAYLAND_DISPLAY")
    ):
        raise SumoError(
            "--gui needs a display, and DISPLAY is not set: run without --gui (and write "
            '--sumo-args "--fcd-output fcd.xml" to replay it in sumo-gui), or under xvfb-run'
        )


def start(args: list[str], gui: bool = False):
    """Start SUMO with ``args`` (without the binary); return the API module to drive it."""
    api = api_module(gui)
    try:
        api.start([sumo_binary(gui), *args])
    except sumo_errors(api) as err:
        raise failure(api, args, err, "SUMO could not start", load_errors=True) from None
    return api


def _load_errors(args: list[str]) -> list[str]:
    """The ``Error:`` lines of SUMO loading ``args`` in a process of its own. A libsumo that
    fails to load writes its reason ("Invalid position for trainStop 'S01_E'.") to the
    console only (silenced during a run), not to its error log, and says "Process Error"."""
    import subprocess

    try:
        proc = subprocess.run(
            [sumo_binary(), *args, "--end", "0"], capture_output=True, text=True, timeout=120
        )
    except (OSError, subprocess.SubprocessError):
        return []
    text = proc.stderr + proc.stdout
    return [ln.split("Error:", 1)[1].strip() for ln in text.splitlines() if "Error:" in ln]


def signalling(api, args: list[str]) -> str:
    """The block system SUMO runs between trains it drives: ``moving_block`` when it runs with
    ``--railsignal-moving-block`` (on its command line or in the sumocfg), else
    ``fixed_block``. The same names as ``compare``'s modes."""
    try:
        moving = api.simulation.getOption("railsignal-moving-block") == "true"
    except (AttributeError, *sumo_errors(api)):  # an older SUMO without getOption
        given = [
            b for a, b in zip(args, args[1:], strict=False) if a == "--railsignal-moving-block"
        ]
        moving = bool(given) and given[-1].lower() in ("true", "1", "on", "yes", "x")
    return "moving_block" if moving else "fixed_block"


def failure(
    api, args: list[str], err: BaseException, what: str, load_errors: bool = False
) -> SumoError:
    """The error of a SUMO that failed (``api`` is closed), with SUMO's own reason when its
    error log has one, e.g. "Invalid vehicle id 'a b'. Contains invalid characters." beside
    the exception's "vehicle cannot be created"; ``load_errors``: SUMO failed to load its
    inputs, and its reason is asked of a SUMO of its own when the log has none."""
    detail = str(err).strip() or type(err).__name__
    reasons = [r for r in _logged_errors(api, args) if r != detail]
    if not reasons and load_errors:
        reasons = [r for r in _load_errors(args) if r != detail]
    if reasons:
        detail = f"{reasons[0]} ({detail})"
    return SumoError(f"{what}: {detail}")


def _logged_errors(api, args: list[str]) -> list[str]:
    """The ``Error:`` lines SUMO wrote to its ``--error-log`` while failing to start. libsumo
    flushes that log only on ``close``."""
    try:
        api.close()
    except Exception:  # noqa: BLE001 - nothing was running; the error at hand is the start's
        pass
    path = next((b for a, b in zip(args, args[1:], strict=False) if a == "--error-log"), None)
    if not path:
        return []
    try:
        with open(path, encoding="utf-8", errors="replace") as fh:
            lines = fh.read().splitlines()
    except OSError:
        return []
    return [ln.split("Error:", 1)[1].strip() for ln in lines if ln.startswith("Error:")]


@contextmanager
def console_silenced(enabled: bool = True):
    """Silence file descriptors 1 and 2 while an in-process (libsumo) SUMO runs; yield a text
    stream to the real stderr (for the progress bar).

    SUMO writes its messages to the log files named on its command line *and* to the console;
    its warnings would split the progress bar. Python exceptions still surface after the block.
    """
    if not enabled:
        yield sys.stderr
        return
    for stream in (sys.stdout, sys.stderr):
        stream.flush()
    saved = [os.dup(1), os.dup(2)]
    null = os.open(os.devnull, os.O_WRONLY)
    real_stderr = os.fdopen(os.dup(saved[1]), "w", buffering=1)
    try:
        os.dup2(null, 1)
        os.dup2(null, 2)
        yield real_stderr
    finally:
        for stream in (sys.stdout, sys.stderr):
            stream.flush()
        os.dup2(saved[0], 1)
        os.dup2(saved[1], 2)
        for fd in (*saved, null):
            os.close(fd)
        real_stderr.close()
