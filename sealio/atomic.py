"""Output files that appear only once they are complete.

A job killed half-way through writing must not leave a truncated file under a result name, where
the next run (and a reader) would take it for a finished one. The files are written into a hidden
folder beside their final place (same file system, so the rename is atomic), flushed to disk and
renamed into place together at the end. The folder is named after the first file, so the writer
that reruns after a killed run (even one killed with SIGKILL, which no handler sees) clears what
the killed one left.
"""

from __future__ import annotations

import os
import shutil
from contextlib import contextmanager
from pathlib import Path


def staging_folder(path) -> Path:
    """The hidden folder where the files of a write led by `path` are staged: `.<name>.partial`."""
    path = Path(path)
    return path.parent / f".{path.name}.partial"


@contextmanager
def staged_outputs(*paths):
    """Yield temporary paths with the same file names as `paths`; rename them into place on success.

    On an exception nothing at `paths` changes. The names must be distinct: a writer that derives a
    companion file from a name (meshio's XDMF writer puts its data in `<stem>.h5`) finds it staged
    beside the file as in the final folder.
    """
    final = [Path(path) for path in paths]
    staging = staging_folder(final[0])
    shutil.rmtree(staging, ignore_errors=True)
    staging.mkdir(parents=True)
    try:
        staged = [staging / path.name for path in final]
        yield staged
        for source in staged:
            with open(source, "rb+") as stream:
                os.fsync(stream.fileno())
        for source, target in zip(staged, final):
            os.replace(source, target)
    finally:
        shutil.rmtree(staging, ignore_errors=True)
