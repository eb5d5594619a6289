# SPDX-License-Identifier: MIT
"""ovaldem: 2D distinct element analysis of sand with circular and oval elements.

Everything the command line does, from Python: run a case (`run`,
`Simulation`), open what a run or a study left (`open_run`, `open_study`),
and the commands as functions (`render`, `band`, `export`, `movie`,
`plot`). Each function takes its command's options as keyword arguments,
checks them with the command's own table and gives what the command writes,
byte for byte; an option left None takes the command's default.

The C++ half is the extension `ovaldem._ovaldem` (apps/python, its .cpp files); this
file gives it signatures, progress bars and the objects for runs and studies.
"""
from __future__ import annotations

import contextlib
import csv
import importlib
import importlib.util
import json
import math
import os
import pathlib
import re
import sys
from types import TracebackType
from typing import Any, Callable, Iterator, Sequence, Union, overload

import numpy as np
from numpy.typing import NDArray

from . import _ovaldem
from ._ovaldem import Case, CaseError, Error, Figure, MissingFileError, RunExistsError, State, load_state

__version__: str = _ovaldem.__version__
__commit__: str = _ovaldem.__commit__

__all__ = [
    "Case", "CaseError", "Error", "Figure", "MissingFileError", "Run", "RunExistsError", "Simulation", "State",
    "States", "Study", "band", "export", "load_state", "movie", "open_run", "open_study", "plot", "read_series",
    "read_study", "read_summary", "render", "run",
]

PathLike = Union[str, "os.PathLike[str]"]
#: A progress callback: the stage ("free fall", "settling", "compression", "shear") and its fraction done.
Progress = Callable[[str, float], None]
Columns = dict[str, NDArray[Any]]


# --- progress --------------------------------------------------------------


class _Bars:
    """Progress shown as tqdm bars, one per stage, in per cent (widgets in
    Jupyter where ipywidgets is, text on stderr elsewhere); plain lines every
    10% where tqdm is not installed."""

    def __init__(self) -> None:
        self._stage = ""
        self._bar: Any = None
        self._shown = -1

    def __call__(self, stage: str, fraction: float) -> None:
        percent = round(100.0 * min(max(fraction, 0.0), 1.0), 1)
        if stage != self._stage:
            self.close(done=True)  # a stage ends where the next begins (free fall may settle early)
            self._stage = stage
            self._bar = _new_bar(stage)
        if self._bar is not None:
            self._bar.n = percent
            self._bar.refresh()
        elif int(percent // 10) > self._shown:
            self._shown = int(percent // 10)
            print(f"  {stage} {percent:5.1f}%", file=sys.stderr, flush=True)

    def close(self, done: bool = False) -> None:
        if self._bar is not None:
            if done:
                self._bar.n = 100.0
                self._bar.refresh()
            self._bar.close()
        elif done and self._stage and self._shown < 10:
            print(f"  {self._stage} 100.0%", file=sys.stderr, flush=True)
        self._bar, self._shown = None, -1

    def __enter__(self) -> _Bars:
        return self

    def __exit__(self, kind: type[BaseException] | None, error: BaseException | None,
                 trace: TracebackType | None) -> None:
        self.close(done=error is None)


def _new_bar(stage: str) -> Any:
    # tqdm.auto's widgets need ipywidgets; without it tqdm.auto warns and falls back to tqdm.std.
    module = "tqdm.auto" if importlib.util.find_spec("ipywidgets") else "tqdm.std"
    try:
        tqdm = importlib.import_module(module).tqdm
    except ImportError:
        return None
    return tqdm(total=100.0, desc=f"{stage:>11}", unit="%", bar_format="{desc} {percentage:5.1f}%|{bar}| "
                "{elapsed}<{remaining}", file=sys.stderr)


def _progress(quiet: bool, progress: Progress | None) -> Any:
    """The progress a long call reports to, as a context: none, the caller's, or bars."""
    if quiet or progress is not None:
        return contextlib.nullcontext(None if quiet else progress)
    return _Bars()


# --- a command's options ---------------------------------------------------


def _words(**options: object) -> list[str]:
    """Keyword arguments as the command's words: `width=600` is `--width 600`,
    True a flag, None and False left out, a pair "A,B"."""
    words: list[str] = []
    for name, value in options.items():
        if value is None or value is False:
            continue
        flag = "--" + name.replace("_", "-")
        if value is True:
            words.append(flag)
        elif isinstance(value, (tuple, list)):
            words += [flag, ",".join(str(v) for v in value)]
        else:
            words += [flag, os.fspath(value) if isinstance(value, os.PathLike) else str(value)]
    return words


def _range(value: tuple[float, float] | None) -> str | None:
    return None if value is None else f"{value[0]!r}:{value[1]!r}"


def _python_names(error: ValueError) -> ValueError:
    """The command's refusal with the options as Python names them (--force-cap: force_cap)."""
    return ValueError(re.sub(r"--([a-z][a-z-]*)", lambda m: m.group(1).replace("-", "_"), str(error)))


def _checked(call: Callable[[], Any]) -> Any:
    try:
        return call()
    except ValueError as e:
        if isinstance(e, Error):
            raise
        raise _python_names(e) from None


def _state(state: State | PathLike) -> State:
    return state if isinstance(state, State) else load_state(state)


# --- runs ------------------------------------------------------------------


def run(case: Case, out: PathLike | None = None, *, callback: Callable[[State], bool | None] | None = None,
        every: int = 1000, resume: bool = False, overwrite: bool = False, quiet: bool = False,
        progress: Progress | None = None) -> dict[str, Any] | None:
    """Prepares and shears a case, writing what `ovaldem run` writes.

    Parameters
    ----------
    case : Case
        The case (Case.from_file, from_dict, replace).
    out : str or os.PathLike, optional
        The run directory; default out/<case name>.
    callback : callable, optional
        ``callback(state)`` every `every` steps of the shear and after the
        last; returning False stops the run with a checkpoint (resume=True
        goes on from it).
    every : int
        Steps between two callbacks.
    resume : bool
        Go on from the run the directory holds (a complete one is left).
    overwrite : bool
        Replace the run the directory holds.
    quiet : bool
        No progress.
    progress : callable, optional
        ``progress(stage, fraction)`` instead of the progress bars.

    Returns
    -------
    dict or None
        The run's summary.json, or None when the callback stopped it.

    Raises
    ------
    RunExistsError
        (a FileExistsError) The directory holds a run and neither resume nor
        overwrite was given.
    KeyboardInterrupt
        Ctrl-C, after the checkpoint is written.
    """
    with _progress(quiet, progress) as report:
        result: dict[str, Any] | None = _ovaldem._run(case, out, callback, every, resume, overwrite, report)
        return result


class Simulation:
    """A case run a piece at a time in its run directory, as `ovaldem run` runs
    it: prepare(), step(n) through the shear, shear() to its end. The files it
    leaves are those of `ovaldem run` of the case, byte for byte.

    Parameters
    ----------
    case : Case
    out : str or os.PathLike, optional
        The run directory; default out/<case name>.
    resume : bool
        Take up where a run of the same case left it.
    overwrite : bool
        Replace the run the directory holds.
    quiet : bool
        No progress from prepare() and shear().
    progress : callable, optional
        ``progress(stage, fraction)`` instead of the progress bars.

    Raises
    ------
    RunExistsError
        The directory holds a run and neither resume nor overwrite was given.
    """

    def __init__(self, case: Case, out: PathLike | None = None, *, resume: bool = False, overwrite: bool = False,
                 quiet: bool = False, progress: Progress | None = None) -> None:
        self._run = _ovaldem._Simulation(case, out, resume, overwrite)
        self._quiet, self._progress = quiet, progress

    @property
    def stage(self) -> str:
        """fresh, prepared, shearing or complete."""
        stage: str = self._run.stage
        return stage

    @property
    def directory(self) -> pathlib.Path:
        """The run directory."""
        return pathlib.Path(self._run.directory)

    @property
    def state(self) -> State:
        """The state now: the specimen, or the shear's."""
        state: State = self._run.state
        return state

    def prepare(self, callback: Callable[[State, str, float], bool | None] | None = None) -> State | None:
        """Prepares the specimen (writes specimen.state) and returns it.

        `callback(state, stage, fraction)` is called every 1000 steps;
        returning False stops it (nothing is kept; returns None).
        """
        with _progress(self._quiet, self._progress) as report:
            state: State | None = self._run.prepare(callback, report)
            return state

    def step(self, n: int = 1) -> State:
        """`n` steps of the shear (fewer where it ends), sampling the series
        where `ovaldem run` does; writes nothing. Returns the state. Ctrl-C
        raises KeyboardInterrupt between two steps."""
        state: State = self._run.step(n)
        return state

    def series(self) -> Columns:
        """The series so far, as read_series gives series.csv."""
        columns: Columns = self._run.series()
        return columns

    def checkpoint(self) -> None:
        """Writes checkpoint.state and series.csv.part, from which shear(),
        resume=True or `ovaldem run --resume` go on."""
        self._run.checkpoint()

    def shear(self, callback: Callable[[State], bool | None] | None = None, every: int = 1000) -> dict[str, Any] | None:
        """The rest of the shear with every output of `ovaldem run`
        (series.csv, summary.json, final.state, states). `callback` as for
        run(). Returns the summary, or None when stopped."""
        with _progress(self._quiet, self._progress) as report:
            summary: dict[str, Any] | None = self._run.shear(callback, every, report)
            return summary

    def save(self, path: PathLike) -> None:
        """Writes the state now to a state file (load_state reads it)."""
        self._run.save(path)


# --- what a run or a study left -------------------------------------------


def read_series(run: PathLike | Run) -> Columns:
    """series.csv of a run directory (or the file): a float64 numpy array per
    column, named with its unit as in the CSV (`ovaldem reference series-columns`).

    Raises
    ------
    FileNotFoundError
        When it is not there.
    """
    columns: Columns = _ovaldem._read_series(run.directory if isinstance(run, Run) else run)
    return columns


def _read_json(path: pathlib.Path) -> Any:
    if not path.exists():
        raise MissingFileError(f"no such file or folder: {path}")
    try:
        return json.loads(path.read_text())
    except ValueError as e:
        raise ValueError(f"{path}: {e}") from None


def read_summary(run: PathLike | Run) -> dict[str, Any]:
    """summary.json of a run directory (or the file), as a dict
    (`ovaldem reference summary-keys`).

    Raises
    ------
    FileNotFoundError
        When it is not there (a run not finished has none).
    """
    path = run.directory if isinstance(run, Run) else pathlib.Path(run)
    summary: dict[str, Any] = _read_json(path / "summary.json" if path.is_dir() else path)
    return summary


def _number_or_text(cells: list[str]) -> NDArray[Any]:
    """A CSV column as float64 (empty cells NaN) where every filled cell is a number, else as text."""
    try:
        return np.array([float(c) if c != "" else math.nan for c in cells], dtype=np.float64)
    except ValueError:
        return np.array(cells, dtype=str)


def _read_table(path: pathlib.Path) -> Columns:
    if not path.exists():
        raise MissingFileError(f"no such file or folder: {path}")
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    header, body = rows[0], rows[1:]
    return {name: _number_or_text([row[k] for row in body]) for k, name in enumerate(header)}


def read_study(directory: PathLike) -> dict[str, Any]:
    """A study's output folder: {"manifest": manifest.json, "sweep": sweep.csv's
    columns (numbers as float64 arrays, NaN where empty; text as str arrays),
    {} before `ovaldem sweep --collect`}."""
    folder = pathlib.Path(directory)
    manifest = _read_json(folder / "manifest.json")
    sweep = _read_table(folder / "sweep.csv") if (folder / "sweep.csv").exists() else {}
    return {"manifest": manifest, "sweep": sweep}


def _frame(columns: Columns) -> Any:
    """A pandas DataFrame of the columns where pandas is installed, else the columns."""
    try:
        pandas = importlib.import_module("pandas")
    except ImportError:
        return columns
    return pandas.DataFrame(columns)


class States(Sequence[State]):
    """A run's saved states (states/state_*.bin) in order, each read when
    indexed: len(), [k], [a:b], iteration, at(gamma=)."""

    def __init__(self, paths: Sequence[pathlib.Path]) -> None:
        #: The state files, in order.
        self.paths = list(paths)
        self._gammas: list[float] | None = None

    def __len__(self) -> int:
        return len(self.paths)

    @overload
    def __getitem__(self, index: int) -> State: ...

    @overload
    def __getitem__(self, index: slice) -> States: ...

    def __getitem__(self, index: int | slice) -> State | States:
        if isinstance(index, slice):
            return States(self.paths[index])
        return load_state(self.paths[index])

    def __iter__(self) -> Iterator[State]:
        return (load_state(p) for p in self.paths)

    @property
    def gammas(self) -> NDArray[np.float64]:
        """Each state's shear strain (read once)."""
        if self._gammas is None:
            self._gammas = [load_state(p).gamma for p in self.paths]
        return np.array(self._gammas)

    def at(self, gamma: float) -> State:
        """The state nearest a shear strain (0.1 = 10%)."""
        if not self.paths:
            raise IndexError("the run saved no states")
        return self[int(np.argmin(np.abs(self.gammas - gamma)))]

    def __repr__(self) -> str:
        return f"<ovaldem.States {len(self)} states>"


class Run:
    """What a run left in its directory (open_run)."""

    def __init__(self, directory: PathLike) -> None:
        self.directory = pathlib.Path(directory)
        if not self.directory.is_dir():
            raise MissingFileError(f"no such file or folder: {self.directory}")

    @property
    def case(self) -> Case:
        """The case it ran (its copy, case.toml)."""
        return Case.from_file(self.directory / "case.toml")

    @property
    def series(self) -> Any:
        """series.csv: a pandas DataFrame where pandas is installed, else read_series's columns."""
        return _frame(read_series(self.directory))

    @property
    def summary(self) -> dict[str, Any] | None:
        """summary.json; None while the run is not complete."""
        path = self.directory / "summary.json"
        return read_summary(path) if path.exists() else None

    @property
    def complete(self) -> bool:
        """Whether the run finished (its summary.json is written)."""
        return (self.directory / "summary.json").exists()

    @property
    def states(self) -> States:
        """The states it saved, in order (states/state_*.bin)."""
        return States(sorted((self.directory / "states").glob("state_*.bin")))

    @property
    def final(self) -> State:
        """final.state."""
        return load_state(self.directory / "final.state")

    def render(self, gamma: float | None = None, **options: Any) -> Figure:
        """The state nearest `gamma` (default final.state), as render() draws it."""
        return render(self.final if gamma is None else self.states.at(gamma), **options)

    def band(self, **options: Any) -> dict[str, Any]:
        """The active band over the run's states (window=, from_gamma=,
        to_gamma=), or without a window the band of final.state; as band()."""
        return band(self if options.get("window") is not None else self.directory / "final.state", **options)

    def __repr__(self) -> str:
        return f"<ovaldem.Run {self.directory}{'' if self.complete else ' (not complete)'}>"


def open_run(directory: PathLike) -> Run:
    """Opens a run directory (what `ovaldem run` or run() wrote)."""
    return Run(directory)


class Study:
    """What a study left in its output folder (open_study)."""

    def __init__(self, directory: PathLike) -> None:
        self.directory = pathlib.Path(directory)
        self.manifest: dict[str, Any] = _read_json(self.directory / "manifest.json")

    @property
    def points(self) -> list[Run]:
        """Each point that has a run directory, as an open run, in the study's order."""
        dirs = (pathlib.Path(p["dir"]) for p in self.manifest["points"])
        return [Run(d) for d in dirs if d.is_dir()]

    def status(self) -> dict[str, Any]:
        """Each point's state now and the counts, as `ovaldem sweep --status --json` prints them."""
        status: dict[str, Any] = json.loads(_ovaldem._study_status(self.manifest["study_file"], self.directory))
        return status

    def table(self) -> Any:
        """sweep.csv with numbers (`ovaldem sweep --collect` writes it): a
        pandas DataFrame where pandas is installed, else read_study's columns."""
        return _frame(_read_table(self.directory / "sweep.csv"))

    def __repr__(self) -> str:
        return f"<ovaldem.Study {self.manifest['study']}: {len(self.manifest['points'])} points in {self.directory}>"


def open_study(directory: PathLike) -> Study:
    """Opens a study's output folder (what `ovaldem sweep` wrote)."""
    return Study(directory)


# --- the commands ----------------------------------------------------------


def render(state: State | PathLike, color_by: str | None = None, *, window: float | None = None,
           range: tuple[float, float] | None = None, colormap: str | None = None, width: int | None = None,
           zoom: float | None = None, centre: tuple[float, float] | None = None, outline: bool = True,
           arrows: bool = False, forces: bool = False, force_cap: float | None = None, title: str | None = None,
           dpi: int | None = None) -> Figure:
    """A figure of a state, `ovaldem render`'s PNG byte for byte.

    Parameters
    ----------
    state : State, str or os.PathLike
        A state, or a state file.
    color_by : str, optional
        ux (default), uy, rotation, dux, drotation, velocity, ... (`ovaldem render --help`).
    window : float, optional
        dux and drotation: the strain window (default 0.02), its start among
        the states beside the state's file.
    range : (float, float), optional
        The colour range (lo, hi) in the quantity's unit; default the data's.
        Give two figures one range to compare them.
    colormap : str, optional
        viridis, coolwarm or grey (default coolwarm for drotation, else viridis).
    width : int, optional
        Image width [px], 200-16384 (default 1600).
    zoom : float, optional
        Show 1/zoom of the cell's width and height, 1-64 (default 1).
    centre : (float, float), optional
        The zoomed window's centre (x, y) [mm].
    outline : bool
        Element outlines.
    arrows : bool
        Displacement arrows from the shear's start (paper Fig. 6).
    forces : bool
        Force chains: segments between contacting centres, width by normal force.
    force_cap : float, optional
        Normal force [N] drawn at full width (default 3x the mean).
    title : str, optional
        The title (default the state file's name).
    dpi : int, optional
        Resolution written to the PNG (default 300).

    Raises
    ------
    ValueError
        An option out of its range, named.
    """
    words = _words(color_by=color_by, window=window, range=_range(range), colormap=colormap, width=width, zoom=zoom,
                   centre=centre, no_outline=not outline, arrows=arrows, forces=forces, force_cap=force_cap,
                   title=title, dpi=dpi)
    figure: Figure = _checked(lambda: _ovaldem._render(_state(state), words))
    return figure


def band(source: State | Run | PathLike, *, window: float | None = None, from_gamma: float | None = None,
         to_gamma: float | None = None, bin: float | None = None, mean_diameter: float | None = None) -> dict[str, Any]:
    """The shear zone, as `ovaldem band --json` prints it.

    Parameters
    ----------
    source : State, Run, str or os.PathLike
        A state (or its file), a PNG frame, or a run (or its states
        directory) for the active band.
    window : float, optional
        The active band: of the displacement and rotation over the last
        `window` of shear strain. With a run, give from_gamma and to_gamma too.
    from_gamma, to_gamma : float, optional
        A run's active band: the mean and spread over the windows in this
        range of shear strain.
    bin : float, optional
        Profile bin height in mean diameters, 0.05-20 (default 1).
    mean_diameter : float, optional
        The mean diameter [mm] (default the input's).

    Returns
    -------
    dict
        source, centre_m, jump_m, and each width in metres (_m) and mean
        diameters (_d): fwhm, w10_90, erf (rotation with a window); for the
        active band each width's mean (_d), standard deviation (_sd_d) and
        count of windows (_n).
    """
    words = _words(window=window, from_gamma=from_gamma, to_gamma=to_gamma, bin=bin, mean_diameter=mean_diameter)
    target: Any = source.directory / "states" if isinstance(source, Run) else source
    text: str = _checked(lambda: _ovaldem._band(target, words))
    result: dict[str, Any] = json.loads(text)
    return result


def export(source: State | Run | PathLike, out: PathLike, format: str = "vtk") -> pathlib.Path:
    """States as ParaView (vtk), OVITO (dump) or pandas (csv) files, those of
    `ovaldem export` byte for byte.

    Parameters
    ----------
    source : State, Run, str or os.PathLike
        A state loaded from its file, a state file, a run (its states) or a
        directory of states.
    out : str or os.PathLike
        The directory to write into (created).
    format : str
        vtk, dump or csv.

    Returns
    -------
    pathlib.Path
        `out`.
    """
    if isinstance(source, State):
        if source.path is None:
            raise ValueError("export: a state a run handed over has no file: save() it first")
        target: PathLike = source.path
    else:
        target = source.directory / "states" if isinstance(source, Run) else source
    _checked(lambda: _ovaldem._export(target, out, _words(format=format)))
    return pathlib.Path(out)


def movie(run: Run | PathLike, out: PathLike | None = None, *, frames: PathLike | None = None,
          color_by: str | None = None, window: float | None = None, colormap: str | None = None,
          range: tuple[float, float] | None = None, width: int | None = None, fps: int | None = None,
          crf: int | None = None, title: str | None = None, arrows: bool = False, forces: bool = False,
          stress_panel: bool = False, band_panel: bool = False) -> int:
    """A movie (H.264 MP4) and/or PNG frames of a run's states, those of
    `ovaldem movie` byte for byte.

    Parameters
    ----------
    run : Run, str or os.PathLike
        A run, or a directory of states.
    out : str or os.PathLike, optional
        The MP4 to write.
    frames : str or os.PathLike, optional
        A directory to write the frames into as PNGs.
    color_by, window, colormap, range, title, arrows, forces
        As for render().
    width : int, optional
        Frame width [px], 200-7680 (default 1280).
    fps : int, optional
        Frame rate, 1-240 (default 30).
    crf : int, optional
        H.264 quality, 0-51 (default 20; lower is better).
    stress_panel, band_panel : bool
        The tau-gamma curve, or the band's widths against gamma, beside the particles.

    Returns
    -------
    int
        The number of frames.
    """
    if out is None and frames is None:
        raise ValueError("movie: give out (an MP4) and/or frames (a directory)")
    states = run.directory / "states" if isinstance(run, Run) else run
    words = _words(color_by=color_by, window=window, colormap=colormap, range=_range(range), width=width, fps=fps,
                   crf=crf, title=title, arrows=arrows, forces=forces, stress_panel=stress_panel,
                   band_panel=band_panel)
    count: int = _checked(lambda: _ovaldem._movie(states, out, frames, words))
    return count


def plot(*series: Run | PathLike, kind: str | None = None, units: str | None = None,
         labels: Sequence[str] | None = None, title: str | None = None, width: int | None = None,
         height: int | None = None, x: str | None = None, y: Sequence[str] | None = None, by: str | None = None,
         bars: str | None = None, swap: bool = False, log_x: bool = False, runout: str | None = None,
         levels: str | None = None) -> Figure:
    """A stress-strain or stress-path figure of runs (paper Figs. 5, 8-11), or
    with `x` a study's results from its sweep.csv: `ovaldem plot`'s PNG byte
    for byte.

    Parameters
    ----------
    *series : Run, Study folder's sweep.csv, str or os.PathLike
        Runs or their series.csv files; with x, one sweep.csv.
    kind : str, optional
        stress-strain (default) or stress-path.
    units : str, optional
        kPa (default) or kgf/cm2.
    labels : sequence of str, optional
        Legend labels (default the runs' directory names).
    title : str, optional
    width, height : int, optional
        [px], 200-16384 (default 1200 x 900).
    x : str, optional
        sweep.csv: the parameter across (e.g. "elements.flatness").
    y : sequence of str, optional
        sweep.csv: the columns up (e.g. ["peak_friction_deg"]).
    by : str, optional
        sweep.csv: a curve per value of this parameter, or per combination of several ("A,B").
    bars : str, optional
        sweep.csv: ci95 (default, the 95% interval of the mean) or range.
    swap, log_x : bool
        sweep.csv: the values across and the parameter up; a logarithmic x axis.
    runout : str, optional
        sweep.csv: rows without a value drawn at this column's value.
    levels : str, optional
        sweep.csv: "KEY=A,B,...": the rows with these values of KEY drawn as
        horizontal levels (their mean and 95% interval) across the figure.
    """
    inputs = [s.directory / "series.csv" if isinstance(s, Run) else s for s in series]
    words = _words(kind=kind, units=units, labels=labels, title=title, width=width, height=height, x=x, y=y, by=by,
                   bars=bars, swap=swap, log_x=log_x, runout=runout, levels=levels)
    figure: Figure = _checked(lambda: _ovaldem._plot(inputs, words))
    return figure
