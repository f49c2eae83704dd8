"""Progress logging for the workflow scripts: one log file per job, a line per stage with its time.

Each script starts with `log = job_logger(snakemake)` and wraps its stages in
`with stage(log, "solve"):`; the lines go to the job's log file and to stderr, so a long run shows
its progress in the console as well. Warnings (e.g. modes above the Nyquist frequency) are logged.
"""

from __future__ import annotations

import logging
import sys
import time
import warnings
from contextlib import contextmanager


def job_logger(snakemake) -> logging.Logger:
    """A logger writing to the job's `log:` file and to stderr, named after the rule and wildcards."""
    label = snakemake.rule + "".join(f" {key}={value}" for key, value in snakemake.wildcards.items())
    logger = logging.getLogger("sealdyn.job")
    logger.setLevel(logging.INFO)
    formatter = logging.Formatter(f"%(asctime)s [{label}] %(levelname)s %(message)s")
    for handler in (logging.FileHandler(snakemake.log[0], mode="w"), logging.StreamHandler(sys.stderr)):
        handler.setFormatter(formatter)
        logger.addHandler(handler)
    # the message alone: the default format adds the line of Snakemake's temporary copy of the script
    warnings.showwarning = lambda message, category, *_: logger.warning("%s: %s", category.__name__, message)
    return logger


@contextmanager
def stage(logger: logging.Logger, name: str):
    """Log the start and the wall time of one stage; log the error (then re-raise) if it fails."""
    start = time.perf_counter()
    logger.info("%s ...", name)
    try:
        yield
    except Exception:
        logger.exception("%s failed after %.2f s", name, time.perf_counter() - start)
        raise
    logger.info("%s done in %.2f s", name, time.perf_counter() - start)
