"""Z3 calls bounded in CPU time: Z3's own ``timeout`` counts wall seconds, which on a busy machine are not the
CPU seconds a claim's limit counts (:class:`.options.Budget`)."""
from __future__ import annotations

import threading
import time

import z3


class CpuWatch:
    """Interrupt Z3 (its default context) once this process has used ``seconds`` more CPU time, and again every
    few milliseconds after that until the block ends.  Give the Z3 calls inside a wall-clock timeout of
    :data:`.options.WALL_FACTOR` x ``seconds`` as a backstop; ``fired`` says whether the CPU limit struck."""

    def __init__(self, seconds: float):
        self.until = time.process_time() + seconds
        self.fired = False
        self._stop = threading.Event()

    def _watch(self) -> None:
        while not self._stop.wait(0.02):
            if time.process_time() >= self.until:
                self.fired = True
                z3.main_ctx().interrupt()

    def __enter__(self):
        self._thread = threading.Thread(target=self._watch, name="certify-cpu-watch", daemon=True)
        self._thread.start()
        return self

    def __exit__(self, *exc):
        self._stop.set()
        self._thread.join()
        return False
