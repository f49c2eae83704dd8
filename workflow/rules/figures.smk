# Stage 6: figures and the summary table from the result files (sealio.figures, headless), in the
# `snakemake --report` report with their captions: one job per detailed speed, one for the study.

PRESSURE_FIGURE = f"{FIGURES}/pressure_{{rpm}}rpm.png"
RESPONSE_FIGURE = f"{FIGURES}/response_{{rpm}}rpm.png"
SPECTRUM_FIGURE = f"{FIGURES}/spectrum_{{rpm}}rpm.png"
CAMPBELL_FIGURE = f"{FIGURES}/campbell.png"
HARMONIC_FIGURE = f"{FIGURES}/harmonic.png"
OPERATING_FIGURE = f"{FIGURES}/operating.png"
STRIBECK_FIGURE = f"{FIGURES}/stribeck.png"
ENVELOPE_FIGURE = f"{FIGURES}/envelope.png"

STUDY_FIGURES = [CAMPBELL_FIGURE, HARMONIC_FIGURE, OPERATING_FIGURE, STRIBECK_FIGURE,
                 *([ENVELOPE_FIGURE] if SWEEP_AXES else [])]
ALL_FIGURES = [
    *expand(PRESSURE_FIGURE, rpm=SPEEDS),
    *expand(RESPONSE_FIGURE, rpm=SPEEDS),
    *expand(SPECTRUM_FIGURE, rpm=SPEEDS),
    *STUDY_FIGURES,
]


# the operating envelope exists only for a study with a sweep
ENVELOPE_OUTPUT = ({"envelope": report(ENVELOPE_FIGURE, caption="../report/envelope.rst",
                                       category="Sweep", labels={"figure": "operating envelope"})}
                   if SWEEP_AXES else {})


def speed_report(path, caption, category, figure):
    return report(path, caption=caption, category=category, subcategory="{rpm} rpm",
                  labels={"figure": figure, "speed": "{rpm} rpm"})


rule speed_figures:
    """At `rpm`: the film pressure and film-fraction map (cf. the paper's Fig. 5), the time
    histories (Figs. 6-10) and the opening-force spectrum (Fig. 11)."""
    input:
        film=FILM_FILE,
        dynamics=DYNAMICS_FILE,
    output:
        pressure=speed_report(PRESSURE_FIGURE, "../report/pressure.rst", "Film", "pressure map"),
        response=speed_report(RESPONSE_FIGURE, "../report/response.rst", "Time response",
                              "time histories"),
        spectrum=speed_report(SPECTRUM_FIGURE, "../report/spectrum.rst", "Spectra",
                              "opening-force spectrum"),
    params:
        code=ALL_CODE,
    log:
        f"{LOGS}/figures/{{rpm}}rpm.log",
    benchmark:
        f"{BENCHMARKS}/figures/{{rpm}}rpm.tsv"
    script:
        "../scripts/plot_speed.py"


rule study_figures:
    """The Campbell diagram with damping, the Bode figure of the harmonic response, the operating
    curve and the Stribeck curve over the map speeds (and the operating envelope of a sweep),
    and the summary table."""
    input:
        study=STUDY_FILE,
    output:
        campbell=report(CAMPBELL_FIGURE, caption="../report/campbell.rst",
                        category="Stability map", labels={"figure": "Campbell diagram"}),
        harmonic=report(HARMONIC_FIGURE, caption="../report/harmonic.rst",
                        category="Stability map", labels={"figure": "harmonic response"}),
        operating=report(OPERATING_FIGURE, caption="../report/operating.rst",
                         category="Operating curve", labels={"figure": "operating curve"}),
        stribeck=report(STRIBECK_FIGURE, caption="../report/stribeck.rst",
                        category="Operating curve", labels={"figure": "Stribeck curve"}),
        **ENVELOPE_OUTPUT,
        table=report(SUMMARY_TABLE, caption="../report/summary.rst", category="Summary",
                     labels={"table": "per-speed summary"}),
    params:
        code=ALL_CODE,
    priority: STUDY_PRIORITY
    log:
        f"{LOGS}/figures/study.log",
    benchmark:
        f"{BENCHMARKS}/figures/study.tsv"
    script:
        "../scripts/plot_study.py"
