# SPDX-License-Identifier: MIT
"""`import ovaldem` (apps/python/module.cpp) against the command line.

Arrays equal the CSV export bit for bit, a run from Python writes the bytes
`ovaldem run` writes, the callback sees every Nth step and can stop the run
(which then resumes to the same bytes), a bad key raises naming it, a figure
is `ovaldem render`'s PNG byte for byte, and a band is `ovaldem band --json`'s.

The commands' functions (render, band, export, movie, plot) are
test_commands.py's, the objects for runs and studies test_objects.py's.
"""
import csv
import json
import os
import pathlib
import signal
import tomllib
from typing import Any, Callable

import pytest

import ovaldem
from conftest import TINY_CASE, cli, tree_bytes

def read_csv(path: pathlib.Path) -> tuple[list[str], list[list[str]]]:
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    return rows[0], rows[1:]


@pytest.mark.parametrize("run", ["disks", "ovals"])
def test_arrays_equal_the_csv_export_bit_for_bit(runs: pathlib.Path, run: str, tmp_path: pathlib.Path) -> None:
    state_path = runs / run / "final.state"
    cli("export", state_path, "--format", "csv", "-o", tmp_path)
    state = ovaldem.load_state(state_path)
    for table, stem in ((state.elements(), "elements"), (state.contacts(), "contacts")):
        header, rows = read_csv(tmp_path / f"final.{stem}.csv")
        assert list(table) == header
        assert len(rows) > 0
        for k, name in enumerate(header):
            column = table[name]
            assert len(column) == len(rows)
            for r, row in enumerate(rows):
                want = int(row[k]) if column.dtype.kind == "i" else float(row[k])
                assert column[r] == want, (stem, name, r)
    assert len(state) == 150
    assert state.sheared and state.gamma > 0.0


def test_a_run_from_python_writes_the_bytes_of_ovaldem_run(runs: pathlib.Path, tmp_path: pathlib.Path) -> None:
    summary = ovaldem.run(ovaldem.Case.from_file(TINY_CASE), tmp_path / "py")
    assert summary is not None
    for name in ("series.csv", "final.state", "specimen.state"):
        assert (tmp_path / "py" / name).read_bytes() == (runs / "disks" / name).read_bytes(), name
    want = json.loads((runs / "disks" / "summary.json").read_text())
    for key in want:
        if "wall_s" not in key:  # the clock's: prepare_wall_s, its stages, shear_wall_s
            assert summary[key] == want[key], key


def test_prepare_step_and_shear_write_the_bytes_of_ovaldem_run(runs: pathlib.Path, tmp_path: pathlib.Path) -> None:
    sim = ovaldem.Simulation(ovaldem.Case.from_file(TINY_CASE), tmp_path / "sim")
    assert sim.stage == "fresh"
    with pytest.raises(RuntimeError, match="prepare"):
        sim.step(10)
    stages: set[str] = set()
    specimen = sim.prepare(callback=lambda state, stage, fraction: stages.add(stage))
    assert sim.stage == "prepared" and specimen is not None and not specimen.sheared and stages
    state = sim.step(1234)  # not a multiple of the sample cadence
    assert sim.stage == "shearing" and state.sheared and state.gamma > 0.0
    # The series so far is the first rows of the uninterrupted run's.
    want = ovaldem.read_series(runs / "disks")
    got = sim.series()
    assert list(got) == list(want) and 0 < len(got["step"]) < len(want["step"])
    for name in want:
        assert list(got[name]) == list(want[name][: len(got[name])]), name
    summary = sim.shear()
    assert sim.stage == "complete" and summary is not None and summary["case"] == "tiny-shear"
    for name in ("series.csv", "final.state", "specimen.state"):
        assert (tmp_path / "sim" / name).read_bytes() == (runs / "disks" / name).read_bytes(), name
    with pytest.raises(RuntimeError, match="complete"):
        sim.step(1)


def test_a_checkpoint_is_what_ovaldem_run_resume_goes_on_from(runs: pathlib.Path, tmp_path: pathlib.Path) -> None:
    out = tmp_path / "stepped"
    sim = ovaldem.Simulation(ovaldem.Case.from_file(TINY_CASE), out)
    sim.prepare()
    sim.step(777)
    sim.checkpoint()
    cli("run", TINY_CASE, "--out", out, "--resume")
    for name in ("series.csv", "final.state"):
        assert (out / name).read_bytes() == (runs / "disks" / name).read_bytes(), name
    again = ovaldem.Simulation(ovaldem.Case.from_file(TINY_CASE), out, resume=True)
    assert again.stage == "complete"
    assert again.state.step == ovaldem.load_state(out / "final.state").step


def test_a_saved_state_loads_as_it_was(tmp_path: pathlib.Path) -> None:
    sim = ovaldem.Simulation(ovaldem.Case.from_file(TINY_CASE), tmp_path / "run")
    sim.prepare()
    now = sim.step(300)
    sim.save(tmp_path / "now.state")
    loaded = ovaldem.load_state(tmp_path / "now.state")
    assert (loaded.step, loaded.gamma) == (now.step, now.gamma)
    for table in ("elements", "contacts"):
        a, b = getattr(now, table)(), getattr(loaded, table)()
        assert list(a) == list(b)
        for name in a:
            assert (a[name] == b[name]).all(), (table, name)


def test_tables_as_pandas_frames(runs: pathlib.Path) -> None:
    pandas = pytest.importorskip("pandas")
    state = ovaldem.load_state(runs / "ovals" / "final.state")
    frame = state.elements_frame()
    assert isinstance(frame, pandas.DataFrame) and len(frame) == len(state)
    assert (frame["x"].to_numpy() == state.elements()["x"]).all()
    contacts = state.contacts_frame()
    assert list(contacts.columns) == list(state.contacts())
    assert len(contacts) == len(state.contacts()["xi"])


def test_a_folder_that_holds_a_run_is_refused_unless_asked(runs: pathlib.Path, tmp_path: pathlib.Path) -> None:
    out = tmp_path / "kept"
    case = ovaldem.Case.from_file(TINY_CASE)
    ovaldem.run(case, out)
    before = tree_bytes(out)
    with pytest.raises(FileExistsError, match=r"kept holds a complete run \(summary.json\): resume=True goes on "
                                              r"from it, overwrite=True replaces it"):
        ovaldem.run(case, out)
    with pytest.raises(ovaldem.RunExistsError, match="holds a complete run"):
        ovaldem.Simulation(case, out)
    with pytest.raises(ValueError, match="give one of them"):
        ovaldem.run(case, out, resume=True, overwrite=True)
    assert tree_bytes(out) == before  # refused: every byte left
    # overwrite=True: the old outputs go (a stray state of the old run with them), the new run is complete.
    (out / "states" / "state_99999.bin").write_bytes(b"an earlier run's state")
    ovaldem.run(case, out, overwrite=True)
    assert not (out / "states" / "state_99999.bin").exists()
    assert tree_bytes(out).keys() == before.keys()
    sim = ovaldem.Simulation(case, out, overwrite=True)
    assert sim.stage == "fresh" and not (out / "summary.json").exists() and not (out / "final.state").exists()


def test_the_callback_sees_every_nth_step_and_stops_the_run(runs: pathlib.Path, tmp_path: pathlib.Path) -> None:
    seen: list[int] = []

    def watch(state: ovaldem.State) -> bool:
        seen.append(state.step)
        return len(seen) < 3  # False on the third call: stop

    out = tmp_path / "stopped"
    assert ovaldem.run(ovaldem.Case.from_file(TINY_CASE), out, callback=watch, every=500) is None
    assert len(seen) == 3
    assert seen[1] - seen[0] == 500 and seen[2] - seen[1] == 500
    assert (out / "checkpoint.state").exists() and not (out / "summary.json").exists()
    # Resumed, it ends as the uninterrupted run.
    ovaldem.run(ovaldem.Case.from_file(TINY_CASE), out, resume=True)
    for name in ("series.csv", "final.state"):
        assert (out / name).read_bytes() == (runs / "disks" / name).read_bytes(), name


def test_ctrl_c_raises_keyboard_interrupt_after_the_checkpoint(runs: pathlib.Path, tmp_path: pathlib.Path) -> None:
    def press_ctrl_c(state: ovaldem.State) -> bool:
        os.kill(os.getpid(), signal.SIGINT)  # as a terminal's Ctrl-C, while the run holds the handler
        return True

    out = tmp_path / "interrupted"
    with pytest.raises(KeyboardInterrupt, match="SIGINT at shear step"):
        ovaldem.run(ovaldem.Case.from_file(TINY_CASE), out, callback=press_ctrl_c, every=500)
    assert (out / "checkpoint.state").exists() and not (out / "summary.json").exists()
    assert signal.getsignal(signal.SIGINT) is signal.default_int_handler  # Python's handler is back
    ovaldem.run(ovaldem.Case.from_file(TINY_CASE), out, resume=True)
    assert (out / "final.state").read_bytes() == (runs / "disks" / "final.state").read_bytes()


def test_a_bad_key_raises_naming_it() -> None:
    case = tomllib.loads(pathlib.Path(TINY_CASE).read_text())
    case["material"]["eta_tt"] = 1.0
    with pytest.raises(ovaldem.CaseError, match="material.eta_tt: unknown key"):
        ovaldem.Case.from_dict(case)
    with pytest.raises(FileNotFoundError, match="nonexistent.toml"):
        ovaldem.Case.from_file("/nonexistent.toml")


def test_series_summary_and_help(runs: pathlib.Path) -> None:
    series = ovaldem.read_series(runs / "disks")
    header, rows = read_csv(runs / "disks" / "series.csv")
    assert list(series) == header
    assert len(series[header[0]]) == len(rows)
    assert ovaldem.read_summary(runs / "disks")["case"] == "tiny-shear"
    assert "numpy arrays" in (ovaldem.State.__doc__ or "")
    assert ovaldem.__version__
    assert ovaldem.__commit__ == ovaldem.read_summary(runs / "disks")["ovaldem_commit"]


def test_paths_are_path_like_and_a_missing_file_is_file_not_found(runs: pathlib.Path, tmp_path: pathlib.Path) -> None:
    """Every path argument takes a pathlib.Path as it takes a str; what is not
    there raises FileNotFoundError naming it (issue 49)."""
    run = runs / "disks"
    assert ovaldem.load_state(run / "final.state").step == ovaldem.load_state(str(run / "final.state")).step
    assert list(ovaldem.read_series(run)) == list(ovaldem.read_series(str(run)))
    assert ovaldem.read_summary(run)["case"] == "tiny-shear"
    assert ovaldem.Case.from_file(pathlib.Path(os.environ["TINY_CASE"])).name == "tiny-shear"
    ovaldem.render(ovaldem.load_state(run / "final.state"), width=300).save(tmp_path / "f.png")
    assert (tmp_path / "f.png").stat().st_size > 0
    calls: list[Callable[[], object]] = [
        lambda: ovaldem.load_state(tmp_path / "none.state"),
        lambda: ovaldem.read_series(tmp_path / "none"),
        lambda: ovaldem.read_summary(tmp_path / "none"),
        lambda: ovaldem.read_study(tmp_path / "none"),
        lambda: ovaldem.Case.from_file(tmp_path / "none.toml"),
        lambda: ovaldem.open_run(tmp_path / "none"),
        lambda: ovaldem.open_study(tmp_path / "none"),
    ]
    for call in calls:
        with pytest.raises(FileNotFoundError, match="none"):
            call()


def test_the_notebook_runs_on_the_tiny_case(long_run: pathlib.Path) -> None:
    """apps/notebooks/shear-band.ipynb executes, its outputs not kept: its
    figures, its numbers and its runs' progress bars are in its outputs."""
    nbformat = pytest.importorskip("nbformat")
    nbclient = pytest.importorskip("nbclient")
    notebook = pathlib.Path(__file__).resolve().parents[2] / "apps" / "notebooks" / "shear-band.ipynb"
    nb = nbformat.read(notebook, as_version=4)
    assert all(not c.get("outputs") for c in nb.cells if c.cell_type == "code"), "outputs committed"
    os.environ["OVALDEM_RUN"] = str(long_run)
    nbclient.NotebookClient(nb, timeout=300, kernel_name="python3").execute()
    outputs = [o for c in nb.cells if c.cell_type == "code" for o in c.get("outputs", [])]
    text = "".join(o.get("text", "") for o in outputs if o.get("name") == "stdout")
    progress = "".join(o.get("text", "") for o in outputs if o.get("name") == "stderr")
    assert "states" in text and "peak friction" in text and "windows of 0.01 strain" in text
    assert "flatness-0.5: peak friction" in text
    assert "free fall" in progress and "shear" in progress and "100.0%" in progress
    assert sum("image/png" in o.get("data", {}) for o in outputs) == 6
