"""One call in a fresh process of its own, killed after a hard time limit: a crash, a hang or
a blow-up of the call costs that process only.

The call travels as bytes (``pickle.dumps((fn, args))``) and so does its result, so the
process that starts the child (a pool worker, `gaitplan.workers`) unpickles neither: it
imports nothing of the call's modules (a planning run's MuJoCo, OMPL and Rerun), only the
child does.
"""

from __future__ import annotations

import multiprocessing
import pickle
import time
from dataclasses import dataclass

__all__ = ["Isolated", "call_payload", "outcome", "run_isolated"]


@dataclass(frozen=True)
class Isolated:
    """How an isolated call ended: its pickled ``(ok, value)`` message (None: the child died
    without one, or was killed), the child's exit code, whether the time limit killed it, and
    the wall time of the whole call, process start-up included (s)."""

    message: bytes | None
    exit_code: int | None
    timed_out: bool
    wall_time_s: float


def call_payload(fn, *args) -> bytes:
    """What `run_isolated` runs: ``fn(*args)``, pickled (`fn` importable by name)."""
    return pickle.dumps((fn, args))


def run_isolated(_state, payload: bytes, hard_timeout_s: float) -> Isolated:
    """Run the call in `payload` in a fresh spawned process, killed after `hard_timeout_s`
    (a pool's call: `_state` is the worker's, unused)."""
    ctx = multiprocessing.get_context("spawn")
    receive, send = ctx.Pipe(duplex=False)
    t0 = time.perf_counter()
    child = ctx.Process(target=_child_main, args=(payload, send))
    child.start()
    send.close()  # the child holds the only write end: its death ends `receive`
    try:
        if not receive.poll(hard_timeout_s):
            child.kill()
            child.join()
            return Isolated(None, child.exitcode, True, time.perf_counter() - t0)
        try:
            message = receive.recv_bytes()
        except EOFError:  # died without a word: a signal or os._exit
            message = None
    finally:
        receive.close()
    child.join()
    return Isolated(message, child.exitcode, False, time.perf_counter() - t0)


def outcome(isolated: Isolated) -> tuple[bool, object]:
    """The call's ``(True, result)`` or ``(False, "Type: message")``; ``(False, None)`` when
    the child sent nothing (see `Isolated.exit_code`, `Isolated.timed_out`)."""
    if isolated.message is None:
        return False, None
    return pickle.loads(isolated.message)


def _child_main(payload: bytes, send) -> None:
    try:
        fn, args = pickle.loads(payload)
        message = (True, fn(*args))
    except BaseException as exc:  # reported to the parent, which records the call as failed
        message = (False, f"{type(exc).__name__}: {exc}")
    send.send_bytes(pickle.dumps(message))
    send.close()
