# Stage 2: the film (mass-conserving by default, or the Reynolds condition) at one speed, on the
# mesh of stage 1.


rule film:
    """Film pressure, load, stiffness, damping, leakage, friction and temperature at `rpm`, plus
    its fields for ParaView in paraview.formats (the XDMF keeps its heavy data in the .h5 of the
    same stem beside it) and, with thermal.model rings, the ring sections."""
    input:
        mesh=MESH_FILE,
    output:
        film=update(FILM_FILE),
        **{name: update(path) for name, path in PARAVIEW.items()},
        **({"rings_vtu": update(PARAVIEW_RINGS)} if config["thermal"]["model"] == "rings"
           else {}),
    params:
        code=FILM_CODE,
        film=film_params(config),
    priority: DETAILED_PRIORITY
    log:
        f"{LOGS}/film/{{rpm}}rpm.log",
    benchmark:
        f"{BENCHMARKS}/film/{{rpm}}rpm.tsv"
    threads: 1
    resources:
        mem_mb=1000,
    script:
        "../scripts/run_film.py"
