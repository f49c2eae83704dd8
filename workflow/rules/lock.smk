# A run killed with SIGKILL (the OOM killer, a closed terminal, a CI time-out) cannot remove
# Snakemake's lock, and every later run would stop with "Directory cannot be locked" until
# `snakemake --unlock`. So the main process of a run records its host and process id while it
# holds the lock; a later run on the same host removes a lock whose recorded owner is gone.
# A lock of a run still alive, or of a run on another host (a cluster job shares the folder), is
# left alone, and Snakemake's own check then refuses to start as usual.

import os
import socket

LOCK_OWNER = Path(".snakemake") / "sealdyn-lock-owner"
LOCKS = Path(".snakemake") / "locks"


def process_alive(pid):
    """True if a process with this id exists on this host."""
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except PermissionError:
        return True
    return True


def release_stale_lock():
    """Remove the lock files of a killed run of this workflow on this host, saying so."""
    try:
        host, pid = LOCK_OWNER.read_text().split()
        pid = int(pid)
    except (FileNotFoundError, ValueError):
        return
    if host != socket.gethostname() or process_alive(pid):
        return
    stale = sorted(LOCKS.glob("*.lock"))
    for lock in stale:
        lock.unlink(missing_ok=True)
    LOCK_OWNER.unlink(missing_ok=True)
    if stale:
        print(f"Removed the lock left by a killed run (process {pid}); continuing.", file=sys.stderr)


release_stale_lock()


onstart:
    LOCK_OWNER.write_text(f"{socket.gethostname()} {os.getpid()}\n")


onsuccess:
    LOCK_OWNER.unlink(missing_ok=True)


onerror:
    LOCK_OWNER.unlink(missing_ok=True)
