"""What the tests share: the repository's paths, small real results of the default study, the
paper's face and the closed form of the coned face.

`conftest.py` builds the written sample study from these once per test run (fixture `study`).
"""

import hashlib
import math
import os
import re
import subprocess
import sys
import warnings
from pathlib import Path

import numpy as np
import pytest
from scipy.integrate import quad
from skfem import Functional

from dynamics import shaft_stiffness_with_slope
from fem import BoundaryPressures, FaceGeometry
from sealio import stages
from sealio.config import load_config
from sealio.inputs import shaft_inputs

REPOSITORY = Path(__file__).resolve().parents[1]
SCHEMA = REPOSITORY / "workflow" / "schemas" / "config.schema.yaml"

#: Environment of the Snakemake runs: the `plain_install` fixture puts a plain (non-editable)
#: install of the packages first on PYTHONPATH, so the workflow is tested as users install it.
SNAKEMAKE_ENVIRONMENT = dict(os.environ)

SNAKEFILE = REPOSITORY / "Snakefile"
TEST_CONFIG = REPOSITORY / "config" / "test.yaml"
SNAKEMAKE = Path(sys.executable).with_name("snakemake")
STUDY = Path("results") / "test"
SPEEDS = (800, 1600)


def snakemake_command(workdir: Path, *args: str, configfiles=(TEST_CONFIG,)) -> list[str]:
    """The command line of a Snakemake run in `workdir` of the study `configfiles` describe
    (merged in order over config/config.yaml)."""
    return [str(SNAKEMAKE), "--snakefile", str(SNAKEFILE), "--directory", str(workdir),
            "--configfile", *map(str, configfiles), *args]


def run_snakemake(workdir: Path, *args: str, check: bool = True, configfiles=(TEST_CONFIG,),
                  environment=None) -> subprocess.CompletedProcess:
    """Run Snakemake on the test study (in `environment`, default SNAKEMAKE_ENVIRONMENT); with
    `check`, fail the test with its output if it fails."""
    done = subprocess.run(snakemake_command(workdir, *args, configfiles=configfiles),
                          capture_output=True, text=True, timeout=600,
                          env=environment or SNAKEMAKE_ENVIRONMENT)
    if check and done.returncode != 0:
        pytest.fail(f"snakemake {' '.join(args)} failed ({done.returncode}):\n{done.stdout}\n{done.stderr}")
    return done


def planned_jobs(workdir: Path, *args: str, environment=None) -> dict[str, int]:
    """Rule name -> number of jobs a dry run would run (from Snakemake's job-stats table)."""
    done = run_snakemake(workdir, "--dry-run", *args, environment=environment)
    output = done.stdout + done.stderr
    if "Nothing to be done" in output:
        return {}
    table = output.split("Job stats:", 1)[1]
    counts = {}
    for line in table.splitlines():
        match = re.fullmatch(r"\s*([A-Za-z_]\w*)\s+(\d+)\s*", line)
        if match and match[1] not in ("job", "total"):
            counts[match[1]] = int(match[2])
        elif counts and line.strip().startswith("total"):
            break
    assert counts, f"no job table in the dry run output:\n{output}"
    return counts


def result_files(workdir: Path) -> dict[str, str]:
    """Every file under the study's results folder (path -> sha256), logs and benchmarks aside."""
    root = workdir / STUDY
    return {str(path.relative_to(root)): hashlib.sha256(path.read_bytes()).hexdigest()
            for path in sorted(root.rglob("*"))
            if path.is_file() and path.relative_to(root).parts[0] not in ("logs", "benchmarks")}


DEFAULT_CONFIG = REPOSITORY / "config" / "config.yaml"
SPEEDS_RPM = [800, 1200]


def small_config() -> dict:
    """The default study, coarse and short enough for a unit test."""
    cfg = load_config(DEFAULT_CONFIG, SCHEMA)
    cfg["speeds_rpm"] = SPEEDS_RPM
    cfg["map"] = {"speeds_rpm": {"start": 0, "stop": 1600, "step": 400}, "batch": 3}
    cfg["mesh"].update(radial=4, circumferential=48, order=1)
    cfg["dynamics"]["duration"] = 0.2
    # the default loads are all radial or torsional and leave the opening force constant: an
    # axial 2x load on the rotating ring makes it fluctuate, so the spectrum has peaks to store
    cfg["dynamics"]["loads"].append({"name": "Fx", "dofs": ["x2"], "amplitude": 10.0, "order": 2})
    return load_config(cfg, SCHEMA)


def film_at(cfg: dict, rpm):
    return stages.film_at(cfg, stages.film_model(cfg), rpm)


def dynamics_at(cfg: dict, rpm, film) -> stages.Dynamics:
    with warnings.catch_warnings():
        # the paper's stiff torsion modes (23, 48 kHz) alias at 20 kHz; known and irrelevant here
        warnings.filterwarnings("ignore", message=".*above the Nyquist frequency")
        return stages.dynamics_at(cfg, film, shaft_stiffness_with_slope(shaft_inputs(cfg)), rpm)


def mirror_permutation(points):
    """index[i] = the node at (x_i, −y_i) of the (n, 2) `points`; fails if there is none."""
    key = np.round(points / 1e-12).astype(np.int64)
    mirrored = key * np.array([1, -1])
    order, mirrored_order = np.lexsort(key.T[::-1]), np.lexsort(mirrored.T[::-1])
    index = np.empty(len(points), dtype=int)
    index[mirrored_order] = order
    np.testing.assert_array_equal(key[index], mirrored)
    return index


def relative_l2_error(basis, pressure, exact):
    """||p_h − p|| / ||p|| on `basis` of the nodal `pressure` against `exact(r)`."""

    @Functional
    def squared_error(w):
        return (w.p - exact(np.hypot(*w.x))) ** 2

    @Functional
    def squared(w):
        return exact(np.hypot(*w.x)) ** 2

    field = basis.interpolate(pressure)
    return math.sqrt(squared_error.assemble(basis, p=field) / squared.assemble(basis, p=field))


def load_history(loads, speed, dof):
    """f(t) (N), straight from the definition of a load: F_a = A cos(k w t + p) on its first
    coordinate, F_b = A sin(k w t + p) on its second; `speed` w in rad/s."""
    index = {name: i for i, name in enumerate(dof)}

    def force(t):
        f = np.zeros(len(dof))
        for load in loads:
            angle = load.order * speed * t + load.phase
            f[index[load.dofs[0]]] += load.amplitude * math.cos(angle)
            if len(load.dofs) == 2:
                f[index[load.dofs[1]]] += load.amplitude * math.sin(angle)
        return f

    return force


# -- the paper's face (Table 1 overlap), its fluid and pressures, SI -----------------------------

R_I, R_O = 0.0315, 0.0375  # m
H0 = 3.43e-6  # m, the nominal gap
MU = 0.03  # Pa s
P_I, P_O = 1.0e5, 5.0e5  # Pa, absolute
CONING = 1.5e-4  # rad
AMPLITUDE, WAVES = 0.5e-6, 3  # m, waves per revolution: the default study's waviness
PRESSURES = BoundaryPressures(inner=P_I, outer=P_O)
PARALLEL = FaceGeometry(R_I, R_O, H0)
CONED = FaceGeometry(R_I, R_O, H0, coning=CONING)
WAVY = FaceGeometry(R_I, R_O, H0, coning=CONING, waviness_amplitude=AMPLITUDE,
                    waviness_count=WAVES)


def coned_integral(r, h0=H0, coning=CONING):
    """I(r) = ∫_{r_i}^{r} ds / (s h(s)³), h = a + b s, by partial fractions (vectorised): the
    coned face's Reynolds film without cavitation has r h³ dp/dr constant, p = p_i + (p_o − p_i)
    I(r) / I(r_o)."""
    a, b = h0 - coning * R_I, coning

    def antiderivative(s):
        h = a + b * s
        return np.log(s / h) / a ** 3 + 1.0 / (a ** 2 * h) + 1.0 / (2.0 * a * h ** 2)

    return antiderivative(r) - antiderivative(R_I)


def coned_pressure(r, h0=H0):
    """The coned face's pressure without cavitation (Pa) at radius r (m), gap h0 (m)."""
    return P_I + (P_O - P_I) * coned_integral(r, h0) / coned_integral(R_O, h0)


def coned_load(h0=H0):
    """Its load ∫ p dA (N), by quadrature."""
    return quad(lambda r: 2.0 * math.pi * r * coned_pressure(r, h0), R_I, R_O,
                epsabs=0.0, epsrel=1e-13)[0]
