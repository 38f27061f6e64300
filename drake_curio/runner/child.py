"""``python -m drake_curio.runner.child PARENT COMMAND...``: run COMMAND as a
process that dies with its parent.

The local executor of ``drake-curio compare`` starts each job through this:
on Linux the process asks the kernel for SIGKILL when the process that
started it ends (``prctl(PR_SET_PDEATHSIG)``, kept across ``exec``), then
becomes COMMAND.  A compare killed with ``kill -9`` thus leaves no job behind
holding its run directory's lock, and running the compare again continues
the grid at once.  PARENT is the starting process's id: if it has already
ended when the request is made, the job does not start.
"""

from __future__ import annotations

import ctypes
import os
import signal
import sys

PR_SET_PDEATHSIG = 1
"""From <linux/prctl.h>."""


def main(argv: list[str]) -> int:
    parent, command = int(argv[0]), argv[1:]
    if sys.platform.startswith("linux"):
        ctypes.CDLL(None, use_errno=True).prctl(PR_SET_PDEATHSIG, signal.SIGKILL)
    if os.getppid() != parent:  # the parent ended before the request: nobody waits for this job
        return 1
    os.execvp(command[0], command)


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
