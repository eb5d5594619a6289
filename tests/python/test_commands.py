# SPDX-License-Identifier: MIT
"""The commands as Python functions against the commands themselves: a
figure is `ovaldem render`'s or `ovaldem plot`'s PNG byte for byte, a band
`ovaldem band --json`'s (the active band over a run's states included), an
export and a movie the files `ovaldem export` and `ovaldem movie` write,
and a value the command refuses is refused as ValueError naming it.
"""
import json
import pathlib
from typing import Any

import pytest

import ovaldem
from conftest import cli, tree_bytes


def test_render_is_the_png_of_ovaldem_render(runs: pathlib.Path, tmp_path: pathlib.Path) -> None:
    state_path = runs / "ovals" / "final.state"
    state = ovaldem.load_state(state_path)
    cx, cy = 0.5e3 * state.width, 0.25e3 * (state.y_bottom + 3 * state.y_top)
    cases: list[tuple[list[object], dict[str, Any]]] = [
        (["--width", 600, "--arrows"], {"width": 600, "arrows": True}),
        (["--width", 500, "--zoom", 2.5, "--centre", f"{cx!r},{cy!r}", "--no-outline", "--forces", "--force-cap", 0.5,
          "--title", "zoomed", "--dpi", 150, "--colormap", "grey", "--range", "-0.5:2"],
         {"width": 500, "zoom": 2.5, "centre": (cx, cy), "outline": False, "forces": True, "force_cap": 0.5,
          "title": "zoomed", "dpi": 150, "colormap": "grey", "range": (-0.5, 2.0)}),
    ]
    for k, (flags, options) in enumerate(cases):
        cli("render", state_path, "-o", tmp_path / f"cli{k}.png", *flags)
        figure = ovaldem.render(state, **options)
        assert figure.png == (tmp_path / f"cli{k}.png").read_bytes(), flags
        assert ovaldem.render(state_path, **options).png == figure.png
    figure = ovaldem.render(state, width=600, arrows=True)
    assert figure.rgb.shape[1] == 600 and figure.rgb.shape[2] == 3
    assert figure.metadata["Quantity"] == "ux"
    assert figure._repr_png_() == figure.png


def test_a_windowed_field_and_frames_on_one_colour_scale(long_run: pathlib.Path, tmp_path: pathlib.Path) -> None:
    states = ovaldem.open_run(long_run).states
    last = states.paths[-1]
    cli("render", last, "-o", tmp_path / "dux.png", "--color-by", "dux", "--window", 0.01, "--width", 400)
    assert ovaldem.render(states[-1], "dux", window=0.01, width=400).png == (tmp_path / "dux.png").read_bytes()
    shared = (0.0, 1.5)
    frames = [ovaldem.render(states.at(gamma), width=300, range=shared) for gamma in (0.01, 0.02, 0.04)]
    assert all(f.range == shared for f in frames)
    assert {(f.metadata["RangeLow"], f.metadata["RangeHigh"]) for f in frames} == {("0", "1.5")}
    assert len({f.png for f in frames}) == 3  # three frames, one scale


def test_band_is_that_of_ovaldem_band(runs: pathlib.Path) -> None:
    state_path = runs / "disks" / "final.state"
    want = json.loads(cli("band", state_path, "--json"))
    assert ovaldem.band(ovaldem.load_state(state_path)) == want
    assert ovaldem.band(state_path) == want
    want = json.loads(cli("band", state_path, "--json", "--bin", 1.5))
    assert ovaldem.band(state_path, bin=1.5) == want


def test_the_active_band_over_a_run_is_that_of_ovaldem_band(long_run: pathlib.Path) -> None:
    flags = ["--window", 0.01, "--from-gamma", 0.02, "--to-gamma", 0.04]
    want = json.loads(cli("band", long_run / "states", *flags, "--json"))
    assert want["windows"] >= 3 and "fwhm_sd_d" in want
    run = ovaldem.open_run(long_run)
    assert ovaldem.band(run, window=0.01, from_gamma=0.02, to_gamma=0.04) == want
    assert run.band(window=0.01, from_gamma=0.02, to_gamma=0.04) == want
    assert ovaldem.band(long_run / "states", window=0.01, from_gamma=0.02, to_gamma=0.04) == want
    one = json.loads(cli("band", run.states.paths[-1], "--window", 0.01, "--json"))
    assert ovaldem.band(run.states[-1], window=0.01) == one and "rotation_d" in one
    with pytest.raises(ValueError, match="give a window and a strain range"):
        ovaldem.band(run)


@pytest.mark.parametrize("format", ["vtk", "dump", "csv"])
def test_an_export_is_the_files_of_ovaldem_export(runs: pathlib.Path, tmp_path: pathlib.Path, format: str) -> None:
    run = runs / "ovals"
    cli("export", run / "states", "--format", format, "-o", tmp_path / "cli")
    assert ovaldem.export(ovaldem.open_run(run), tmp_path / "py", format) == tmp_path / "py"
    assert tree_bytes(tmp_path / "py") == tree_bytes(tmp_path / "cli") and tree_bytes(tmp_path / "cli")
    cli("export", run / "final.state", "--format", format, "-o", tmp_path / "cli1")
    ovaldem.export(ovaldem.load_state(run / "final.state"), tmp_path / "py1", format=format)
    assert tree_bytes(tmp_path / "py1") == tree_bytes(tmp_path / "cli1")


def test_a_movie_is_the_files_of_ovaldem_movie(long_run: pathlib.Path, tmp_path: pathlib.Path) -> None:
    """Every file byte for byte; with a side panel the frames and the frame
    table, as the panel's H.264 stream varies from one run of `ovaldem movie`
    to the next, cause not yet found (docs/CHANGES.md)."""
    # The same names under two folders: the MP4 names its frame table (movie.mp4.frames.csv) inside.
    cli("movie", long_run / "states", "-o", tmp_path / "cli" / "movie.mp4", "--frames", tmp_path / "cli" / "frames",
        "--width", 400, "--crf", 30, "--color-by", "dux", "--window", 0.01)
    frames = ovaldem.movie(ovaldem.open_run(long_run), tmp_path / "py" / "movie.mp4", frames=tmp_path / "py" / "frames",
                           width=400, crf=30, color_by="dux", window=0.01)
    assert frames == len(list((tmp_path / "cli" / "frames").glob("frame_*.png"))) > 5
    made = tree_bytes(tmp_path / "py")
    assert made == tree_bytes(tmp_path / "cli") and {"movie.mp4", "movie.mp4.frames.csv"} <= made.keys()
    cli("movie", long_run / "states", "-o", tmp_path / "cli-panel.mp4", "--frames", tmp_path / "cli-panel",
        "--width", 400, "--stress-panel")
    ovaldem.movie(long_run / "states", tmp_path / "py-panel.mp4", frames=tmp_path / "py-panel", width=400,
                  stress_panel=True)
    assert tree_bytes(tmp_path / "py-panel") == tree_bytes(tmp_path / "cli-panel")


def test_a_plot_is_the_png_of_ovaldem_plot(runs: pathlib.Path, tmp_path: pathlib.Path) -> None:
    a, b = runs / "disks", runs / "ovals"
    cli("plot", a / "series.csv", b / "series.csv", "-o", tmp_path / "cli.png", "--labels", "disks,ovals",
        "--kind", "stress-path", "--width", 800)
    figure = ovaldem.plot(ovaldem.open_run(a), b / "series.csv", labels=["disks", "ovals"], kind="stress-path",
                          width=800)
    assert figure.png == (tmp_path / "cli.png").read_bytes()
    assert figure.metadata["Plot"] == "stress-path" and figure.range is None


def test_a_value_the_command_refuses_is_a_value_error_naming_it(runs: pathlib.Path, tmp_path: pathlib.Path) -> None:
    state = ovaldem.load_state(runs / "disks" / "final.state")
    with pytest.raises(ValueError, match="render: width: Value 50 not in range 200 to 16384"):
        ovaldem.render(state, width=50)
    with pytest.raises(ValueError, match="color_by: .*nope"):
        ovaldem.render(state, "nope")
    with pytest.raises(ValueError, match="zoom"):
        ovaldem.render(state, zoom=0.5)
    with pytest.raises(ValueError, match="bin"):
        ovaldem.band(state, bin=100)
    with pytest.raises(ValueError, match="format"):
        ovaldem.export(state, tmp_path / "x", "vtu")
    with pytest.raises(ValueError, match="give out"):
        ovaldem.movie(runs / "disks" / "states")
    with pytest.raises(ValueError, match="kind"):
        ovaldem.plot(runs / "disks" / "series.csv", kind="pie")
    with pytest.raises(FileNotFoundError, match="none.csv"):
        ovaldem.plot(tmp_path / "none.csv")
    assert not (tmp_path / "x").exists()
