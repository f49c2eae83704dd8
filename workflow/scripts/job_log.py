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


@contextmanager
def stop_without_equilibrium(logger: logging.Logger, params: dict):
    """A seal without a balanced gap (fem.NoEquilibrium) ends the job with one line naming the
    closing keys (`sealio.errors.no_equilibrium_message`), not a traceback."""
    # imported here: the shaft and figure jobs use this module without the film packages
    from fem import NoEquilibrium
    from sealio.errors import no_equilibrium_message

    try:
        yield
    except NoEquilibrium as error:
        logger.error("%s", no_equilibrium_message(error, params))
        sys.exit(1)


def log_film(logger: logging.Logger, result) -> None:
    """The film's figures of merit, and warnings where the model is stretched."""
    from fem.contact import SMOOTH_FILM_LIMIT
    from fem.film.roughness import VALID_FROM

    logger.info("%d unknowns, %d solver iterations; %s gap h0 = %.6g m after %d balance "
                "iterations, h_min / sigma = %.3g", result.unknowns, result.active_set_iterations,
                result.operating_gap, result.gap, result.balance_iterations,
                result.gap_to_roughness)
    logger.info("W %.6g N + F_c %.6g N = F_open %.6g N (F_close %.6g N); k_e %.6g N/m, "
                "c_e %.6g N s/m, k_nx3 %.6g N/m; leakage in/out %.6g / %.6g m3/s; cavitated %.3f",
                result.load, result.contact_load, result.opening_force, result.closing_force,
                result.stiffness, result.damping, result.contact_stiffness_combined,
                result.leakage_inner, result.leakage_outer, result.cavitation_fraction)
    if result.thermal_iterations:
        logger.info("face temperature max %.6g K, mean %.6g K; heat %.6g W: rotating ring "
                    "%.6g W, stationary ring %.6g W, leakage %.3g W; coning change %.3g rad; "
                    "k_e with the temperature following %.6g N/m; %d thermal iterations",
                    result.temperature_max, result.temperature_mean, result.heat_generated,
                    result.heat_rotating_ring, result.heat_stationary_ring, result.heat_leakage,
                    result.coning_change, result.quasi_static_stiffness,
                    result.thermal_iterations)
    if result.stiffness < 0.0:
        logger.warning("the film has a negative axial stiffness (k_e = %.6g N/m): the faces "
                       "diverge; the dynamics reports the static instability", result.stiffness)
    if result.film_parameter_min == result.film_parameter_min:  # the average flow model
        if result.film_parameter_min < VALID_FROM:
            logger.warning("h_min / sigma = %.3g < %g: below where Patir & Cheng's flow factors "
                           "are fitted (taken at %g there)", result.film_parameter_min,
                           VALID_FROM, VALID_FROM)
    elif result.gap_to_roughness < SMOOTH_FILM_LIMIT:
        logger.warning("h_min / sigma_s = %.3g < %g: the smooth-film Reynolds equation loses "
                       "validity here (roughness.model smooth: no flow factors)",
                       result.gap_to_roughness, SMOOTH_FILM_LIMIT)
