"""Output files that appear only once they are complete.

A job killed half-way through writing must not leave a truncated file under a result name, where
the next run (and a reader) would take it for a finished one. The files are written into a hidden
temporary folder beside their final place (same file system) and renamed into place together at
the end. The folder is named after the first file, so the job that reruns after a killed run
clears what the killed one left.
"""

from __future__ import annotations

import os
import shutil
from contextlib import contextmanager
from pathlib import Path


@contextmanager
def staged_outputs(*paths):
    """Yield temporary paths with the same file names as `paths`; rename them into place on success.

    The names must be distinct: a writer that derives a companion file from a name (meshio's XDMF
    writer puts its data in `<stem>.h5`) finds it staged beside the file as in the final folder.
    """
    final = [Path(path) for path in paths]
    staging = final[0].parent / f".{final[0].name}.partial"
    shutil.rmtree(staging, ignore_errors=True)
    staging.mkdir(parents=True)
    try:
        staged = [staging / path.name for path in final]
        yield staged
        for source, target in zip(staged, final):
            os.replace(source, target)
    finally:
        shutil.rmtree(staging, ignore_errors=True)
