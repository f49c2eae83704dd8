"""Snakemake job `dynamics`: the 11-DOF response at one speed -> dynamics/<n>rpm.h5.

The film file of the same speed gives the film element (its contact model, k_e, c_e, contact
stiffness and opening force; or the config's dynamics.axial_film_* overrides), the shaft file the
lateral shaft stiffness; `sealio.stages.dynamics_at` builds the model, its modes, the response
from rest if the model is stable (an unstable one gets the modes and the verdict alone) and the
steady harmonic response; `sealio.dynamics_file.write` stores them.
"""

from sealio import dynamics_file, film_file, shaft_file
from sealio.speeds import speed_rad_s
from sealio.stages import dynamics_at

from job_log import job_logger, stage

log = job_logger(snakemake)
rpm = int(snakemake.wildcards.rpm)
params = snakemake.params.dynamics

with stage(log, "read the film and shaft files"):
    film = film_file.read_result(snakemake.input.film)
    shaft_stiffness = shaft_file.model_stiffness(snakemake.input.shaft)  # N/m (with the slope)

with stage(log, f"model, modes, response from rest and harmonic response at {rpm} rpm"):
    run = dynamics_at(params, film, shaft_stiffness, rpm)
element = run.model.film
log.info("film element %s: k_e %.6g N/m, c_e %.6g N s/m, contact %.6g N/m, W0 %.6g N",
         element.arrangement, element.film_stiffness, element.film_damping,
         element.contact_stiffness, element.film_load)
log.info("%s", run.modes.stability_message(speed_rad_s(rpm)))
if run.summary is None:
    log.warning("no response from rest at %d rpm: the model is unstable", rpm)
else:
    log.info("opening-force amplitude %.4g N; spectrum peaks %s Hz (t >= %g s)",
             run.summary.opening_force_amplitude,
             ", ".join(f"{f:.1f}" for f in run.summary.opening_force_spectrum.peak_frequency),
             run.summary.transient)

with stage(log, f"write {snakemake.output.dynamics}"):
    dynamics_file.write(snakemake.output.dynamics, *run, {**params, "speed_rpm": rpm},
                        source=snakemake.scriptdir)
