"""What /proc says of running processes (Linux): the tests that stop a command once it has done some work."""
from __future__ import annotations

import os


def cpu_seconds(*pids: int) -> float:
    """CPU seconds (user + system) the processes ``pids`` have used so far; 0 for one that cannot be read."""
    total = 0
    for pid in pids:
        try:
            with open(f"/proc/{pid}/stat") as fh:
                fields = fh.read().rsplit(")", 1)[1].split()
        except OSError:
            continue
        total += int(fields[11]) + int(fields[12])  # utime, stime (fields 14 and 15 of proc(5))
    return total / os.sysconf("SC_CLK_TCK")
