"""Ctrl-C and SIGTERM in every command: one line on stderr, exit 130 / 143, within a second.

Python turns SIGINT into KeyboardInterrupt between two bytecodes, so a loop in Python stops at once; one
long call into C (python-flint's root isolation of a degree-600 polynomial runs for minutes) does not look
at signals until it returns. :func:`interruptible` runs such a call in a forked child process: the parent
waits in ``poll``, which a signal interrupts, and kills the child.
"""
from __future__ import annotations

import signal


class Terminated(KeyboardInterrupt):
    """SIGTERM, raised like Ctrl-C's KeyboardInterrupt (``signum`` says which)."""

    signum = signal.SIGTERM


def _raise_terminated(signum, frame):
    raise Terminated()


class handle_signals:
    """While inside: SIGINT raises KeyboardInterrupt and SIGTERM :class:`Terminated`, as in ``certify verify``:
    also when the command was started with them ignored (a background job of a shell script inherits an
    ignored SIGINT), so that ``kill -INT`` stops it the same way everywhere."""

    def __enter__(self):
        self.old = {}
        try:
            for sig, handler in ((signal.SIGINT, signal.default_int_handler), (signal.SIGTERM, _raise_terminated)):
                if signal.getsignal(sig) in (signal.SIG_DFL, signal.SIG_IGN, None, signal.default_int_handler):
                    self.old[sig] = signal.signal(sig, handler)
        except ValueError:  # not the main thread
            pass
        return self

    def __exit__(self, *exc):
        for sig, old in self.old.items():
            signal.signal(sig, old if old is not None else signal.SIG_DFL)
        return False


def exit_code(exc: KeyboardInterrupt) -> tuple[int, str]:
    """(exit code, signal name) of an interruption: (130, "SIGINT") or (143, "SIGTERM")."""
    signum = getattr(exc, "signum", signal.SIGINT)
    return 128 + int(signum), signal.Signals(signum).name


def _child(send, fn, args) -> None:
    signal.signal(signal.SIGINT, signal.SIG_IGN)  # the parent decides; it kills this process
    signal.signal(signal.SIGTERM, signal.SIG_DFL)
    try:
        send.send((True, fn(*args)))
    except BaseException as exc:  # handed to the parent, which raises it
        try:
            send.send((False, exc))
        except Exception:
            send.send((False, RuntimeError(f"{type(exc).__name__}: {exc}")))


def interruptible(fn, *args, tick=None, poll: float = 0.2):
    """``fn(*args)`` computed in a forked child process (its result and exceptions are pickled back), so
    that Ctrl-C / SIGTERM stop it within ``poll`` seconds even inside a long C call. ``tick()`` is called
    every ``poll`` seconds while waiting (progress). Where fork is not available, ``fn`` runs here."""
    import multiprocessing as mp

    try:
        ctx = mp.get_context("fork")
    except ValueError:
        return fn(*args)
    recv, send = ctx.Pipe(duplex=False)
    proc = ctx.Process(target=_child, args=(send, fn, args), daemon=True)
    proc.start()
    send.close()
    try:
        while not recv.poll(poll):
            if tick is not None:
                tick()
            if not proc.is_alive() and not recv.poll(0):
                from ..errors import CertifyError

                raise CertifyError(f"the worker process ended without an answer (exit code {proc.exitcode}; "
                                   "out of memory?)")
        ok, value = recv.recv()
    except BaseException:
        proc.kill()
        proc.join()
        raise
    finally:
        recv.close()
    proc.join()
    if ok:
        return value
    raise value
