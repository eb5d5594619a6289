# SPDX-License-Identifier: MIT
"""What a user opens: a run (open_run) and a study (open_study) as objects,
a case to and from a dict with one key changed, and the progress of a long
call: bars by default, a callback when given, nothing when quiet.
"""
import json
import pathlib

import numpy as np
import pytest

import ovaldem
from conftest import TINY_CASE, TINY_STUDY, cli


def test_a_run_opens_as_its_case_series_summary_and_states(long_run: pathlib.Path) -> None:
    run = ovaldem.open_run(long_run)
    assert run.complete and run.case.name == "tiny-long"
    assert run.summary == ovaldem.read_summary(long_run)
    series = ovaldem.read_series(long_run)
    frame = run.series
    pandas = pytest.importorskip("pandas")
    assert isinstance(frame, pandas.DataFrame) and list(frame.columns) == list(series)
    assert (frame["tau_Pa"].to_numpy() == series["tau_Pa"]).all()
    files = sorted((long_run / "states").glob("state_*.bin"))
    states = run.states
    assert len(states) == len(files) > 5 and states.paths == files
    assert states[0].step == ovaldem.load_state(files[0]).step and states[-1].path == str(files[-1])
    assert isinstance(states[1:3], ovaldem.States) and len(states[1:3]) == 2
    assert [s.step for s in states] == [ovaldem.load_state(f).step for f in files]
    gammas = states.gammas
    assert (np.diff(gammas) >= 0).all()
    near = states.at(gamma=0.0212)
    assert near.gamma == gammas[np.argmin(np.abs(gammas - 0.0212))]
    assert run.render(gamma=0.0212, width=300).png == ovaldem.render(near, width=300).png
    assert run.band() == ovaldem.band(long_run / "final.state")
    with pytest.raises(FileNotFoundError, match="nowhere"):
        ovaldem.open_run(long_run / "nowhere")


def test_a_run_not_complete_has_no_summary(tmp_path: pathlib.Path) -> None:
    sim = ovaldem.Simulation(ovaldem.Case.from_file(TINY_CASE), tmp_path / "part", quiet=True)
    sim.prepare()
    sim.step(600)
    sim.checkpoint()
    run = ovaldem.open_run(tmp_path / "part")
    assert not run.complete and run.summary is None and "not complete" in repr(run)


def test_a_study_opens_as_its_points_status_and_table(tmp_path: pathlib.Path) -> None:
    out = tmp_path / "study"
    cli("sweep", TINY_STUDY, "--out", out, "--points", "flatness-1_seed-1,flatness-0.7_seed-1", "--jobs", 2)
    cli("sweep", TINY_STUDY, "--out", out, "--collect")
    study = ovaldem.open_study(out)
    assert study.manifest["study"] == "tiny" and len(study.manifest["points"]) == 4
    status = study.status()
    assert status["counts"] == json.loads(cli("sweep", TINY_STUDY, "--out", out, "--status", "--json"))["counts"]
    assert status["counts"]["done"] == 2 and status["counts"]["pending"] == 2
    points = [p for p in study.points if p.complete]
    assert [p.directory.name for p in points] == ["flatness-1_seed-1", "flatness-0.7_seed-1"]
    table = ovaldem.read_study(out)["sweep"]
    assert table["peak_friction_deg"].dtype == np.float64 and table["point"].dtype.kind == "U"
    assert np.isnan(table["peak_friction_deg"]).sum() == 2  # the pending points: empty cells
    done = ~np.isnan(table["peak_friction_deg"])
    want = sorted(p.summary["peak_friction_deg"] for p in points if p.summary)
    assert sorted(table["peak_friction_deg"][done]) == pytest.approx(want, rel=1e-7)  # sweep.csv's 8 digits
    frame = study.table()
    pandas = pytest.importorskip("pandas")
    assert isinstance(frame, pandas.DataFrame) and frame["seed"].dtype == np.float64
    cli("plot", out / "sweep.csv", "--x", "elements.flatness", "--y", "peak_friction_deg", "-o", tmp_path / "cli.png")
    figure = ovaldem.plot(out / "sweep.csv", x="elements.flatness", y=["peak_friction_deg"])
    assert figure.png == (tmp_path / "cli.png").read_bytes()


def test_a_case_is_a_dict_and_a_key_changes_with_the_run_commands_checks() -> None:
    case = ovaldem.Case.from_file(TINY_CASE)
    d = case.to_dict()
    assert d["name"] == "tiny-shear" and d["elements"]["count"] == 150 and d["material"]["kn"] == 6.6e7
    assert ovaldem.Case.from_dict(d).to_dict() == d
    flat = case.replace({"elements.flatness": 0.8, "name": "flat"})
    assert flat.name == "flat" and flat.to_dict()["elements"]["flatness"] == 0.8
    changed = {k for k in d if flat.to_dict()[k] != d[k]}
    assert changed == {"name", "elements"}
    assert case.to_dict() == d  # the original is left
    with pytest.raises(ovaldem.CaseError, match="elements.flatnes: unknown key"):
        case.replace({"elements.flatnes": 0.8})
    with pytest.raises(ValueError, match="elements.flatness"):
        case.replace({"elements.flatness": 1.5})
    with pytest.raises(ovaldem.CaseError, match="name is a key, not a section"):
        case.replace({"name.first": 1})


def test_progress_is_bars_a_callback_or_nothing(tmp_path: pathlib.Path, capfd: pytest.CaptureFixture[str]) -> None:
    case = ovaldem.Case.from_file(TINY_CASE)
    seen: list[tuple[str, float]] = []
    ovaldem.run(case, tmp_path / "a", progress=lambda stage, fraction: seen.append((stage, fraction)))
    stages = [s for s, _ in seen]
    assert {"free fall", "shear"} <= set(stages)
    shear = [f for s, f in seen if s == "shear"]
    assert shear == sorted(shear) and 0.0 <= shear[0] < shear[-1] <= 1.0
    capfd.readouterr()
    ovaldem.run(case, tmp_path / "b", quiet=True)
    quiet = capfd.readouterr()
    assert quiet.err == "" and quiet.out == ""
    ovaldem.run(case, tmp_path / "c")
    shown = capfd.readouterr()
    assert "shear" in shown.err and "%" in shown.err and shown.out == ""
