"""seal-results (sealio.browse.main): the tree of a file, the summary of a study, clear failures."""

import subprocess
import sys
from pathlib import Path

import h5py
import pytest

from sealio.browse import main, summary_table


def test_the_tree_shows_shapes_dtypes_units_and_descriptions(study, capsys):
    assert main([str(study.film_files[0])]) == 0
    out = capsys.readouterr().out
    assert str(study.film_files[0]) in out and "sealdyn 0.1.0" in out and "config: {" in out
    nodes = len(study.films[0].pressure)
    pressure = next(line for line in out.splitlines() if line.strip().startswith("/pressure "))
    assert f"(node={nodes})" in pressure and "float64" in pressure and "[Pa]" in pressure
    assert "absolute film pressure" in pressure
    load = next(line for line in out.splitlines() if line.strip().startswith("/load "))
    assert f"= {study.films[0].load:.6g}" in load and "[N]" in load
    assert "/timings/" in out and "/timings/solve" in out


def test_the_tree_of_a_dynamics_file_names_its_dimensions(study, capsys):
    assert main([str(study.dynamics_files[0])]) == 0
    out = capsys.readouterr().out
    samples, dof = len(study.runs[0].response.time), len(study.runs[0].response.dof)
    assert dof == 15  # the default study's tilt model
    assert f"(time={samples}, dof={dof})" in out and f"(dof={dof}, dof_j={dof})" in out
    assert "/spectrum/peak_frequency" in out


def test_the_tree_of_a_study_shows_the_links_without_following_them(study, capsys):
    assert main([str(study.path)]) == 0
    out = capsys.readouterr().out
    assert "-> film/800rpm.h5:/  (external link, not followed)" in out
    assert "/film/load" in out and "(speed=2)" in out


def _table_rows(out):
    return [line.split() for line in out.strip().splitlines()]


@pytest.mark.parametrize("use_folder", [False, True])
def test_the_summary_prints_one_row_per_speed(study, capsys, use_folder):
    argv = [str(study.folder)] if use_folder else [str(study.path), "--summary"]
    assert main(argv) == 0
    out = capsys.readouterr().out
    header, *rows = out.strip().splitlines()
    for column in (
        "speed [rpm]",
        "h0 [m]",
        "W [N]",
        "F_c [N]",
        "k_e [N/m]",
        "c_e [N s/m]",
        "k_nx3 [N/m]",
        "Q_in [m3/s]",
        "torque [N m]",
        "cavitated [1]",
        "F_open amp [N]",
        "steady amp [N]",
        "lowest f_n [Hz]",
    ):
        assert column in header
    table, notes = rows[:2], [row for row in rows[2:] if row.strip()]
    assert [row.split()[0] for row in table] == ["800", "1200"]
    for row, film, run in zip(table, study.films, study.runs):
        cells = row.split()
        assert cells[1] == f"{film.gap:.4g}" and cells[2] == f"{film.load:.4g}"
        assert cells[4] == f"{film.stiffness:.4g}"
        assert cells[6] == f"{film.contact_stiffness_combined:.4g}"
        assert f"{run.modes.undamped_frequency[0]:.1f}," in row
    # then the stability of the map: stable, with its least damped mode
    assert notes[0].startswith("map (0-1600 r/min, 5 speeds): stable; lowest log decrement")
    # and, with tilt, the relative misalignment the runout leaves
    assert notes[-1].startswith("relative misalignment ") and "x the runout" in notes[-1]


def test_the_markdown_summary(study, capsys):
    assert main([str(study.folder), "--markdown"]) == 0
    lines = capsys.readouterr().out.strip().splitlines()
    assert lines[0].startswith("| speed [rpm] |") and lines[1].startswith("|---|")
    assert len(lines) == 8 and lines[2].startswith("| 800 |") and lines[4] == ""
    assert lines[5].startswith("- map (0-1600 r/min")
    assert lines[6].startswith("- without the assumed modal damping (dynamics.damping_ratio 0)")
    assert lines[7].startswith("- relative misalignment ")  # the default study's tilt model
    assert summary_table(study.path, style="markdown") == "\n".join(lines) + "\n"
    with pytest.raises(ValueError, match="style must be"):
        summary_table(study.path, style="html")


def test_a_missing_file_is_a_message_and_exit_code_2(tmp_path, capsys):
    assert main([str(tmp_path / "nothing.h5")]) == 2
    captured = capsys.readouterr()
    assert "no such file" in captured.err and "nothing.h5" in captured.err
    assert "Traceback" not in captured.err and captured.out == ""
    assert main([str(tmp_path)]) == 2  # a folder without study.h5
    assert "study.h5" in capsys.readouterr().err


def test_a_file_that_is_not_hdf5_or_not_a_study(tmp_path, study, capsys):
    text = tmp_path / "notes.h5"
    text.write_text("not hdf5")
    assert main([str(text)]) == 2
    assert "not an HDF5 file" in capsys.readouterr().err
    assert main([str(study.film_files[0]), "--summary"]) == 2
    assert "is not a study file" in capsys.readouterr().err
    broken = tmp_path / "empty.h5"
    h5py.File(broken, "w").close()
    assert main([str(broken)]) == 0  # an empty file is still a file: an empty tree


def test_the_console_command_is_installed(tmp_path):
    command = Path(sys.executable).parent / "seal-results"
    done = subprocess.run(
        [str(command), str(tmp_path / "missing.h5")], capture_output=True, text=True
    )
    assert done.returncode == 2
    assert "seal-results: no such file" in done.stderr and "Traceback" not in done.stderr
