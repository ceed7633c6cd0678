# SPDX-License-Identifier: Apache-2.0
"""One build at a time per folder: test workers and parallel commands may ask for the same runner."""

import contextlib
import fcntl


@contextlib.contextmanager
def build_lock(folder):
    folder.mkdir(parents=True, exist_ok=True)
    with open(folder / ".lock", "w") as fh:
        fcntl.flock(fh, fcntl.LOCK_EX)
        yield
