# SPDX-License-Identifier: MIT
"""pytest's set-up for the package's tests: the command line to compare
with, the runs they share, and required dependencies.

Run by ctest (python.module) with OVALDEM (the executable) and TINY_CASE
(tests/cases/tiny-shear.toml) in the environment, PYTHONPATH the package's
folder (build/python).

With OVALDEM_REQUIRE_TEST_DEPS=1 in the environment (what `bash build.sh
test`, and so CI, sets through CMake's OVALDEM_REQUIRE_TEST_DEPS) a test
skipped for a missing dependency (pytest.importorskip) fails instead, naming
it: a machine without pandas or nbformat would otherwise pass the suite with
those tests never run.
"""
import os
import pathlib
import subprocess
import tomllib
from typing import Any, Generator

import pytest

import ovaldem

OVALDEM = os.environ["OVALDEM"]
TINY_CASE = pathlib.Path(os.environ["TINY_CASE"])
TINY_STUDY = TINY_CASE.parents[1] / "studies" / "tiny.toml"


def cli(*args: object, cwd: pathlib.Path | None = None) -> str:
    """Runs `ovaldem ARGS`; its stdout."""
    return subprocess.run([OVALDEM, *map(str, args)], check=True, capture_output=True, text=True, cwd=cwd).stdout


@pytest.fixture(scope="session")
def runs(tmp_path_factory: pytest.TempPathFactory) -> pathlib.Path:
    """The tiny case (disks) and an oval variant of it, each run by the command line."""
    root = tmp_path_factory.mktemp("runs")
    cli("run", TINY_CASE, "--out", root / "disks")
    oval = tomllib.loads(TINY_CASE.read_text())
    oval["name"] = "tiny-ovals"
    oval["elements"]["flatness"] = 0.5
    case = ovaldem.Case.from_dict(oval)
    (root / "ovals.toml").write_text(case.text)
    cli("run", root / "ovals.toml", "--out", root / "ovals")
    return root


@pytest.hookimpl(hookwrapper=True)  # type: ignore[misc]
def pytest_runtest_makereport(item: pytest.Item, call: pytest.CallInfo[None]) -> Generator[None, Any, None]:
    outcome = yield
    report = outcome.get_result()
    if report.skipped and os.environ.get("OVALDEM_REQUIRE_TEST_DEPS") == "1":
        reason = report.longrepr[2] if isinstance(report.longrepr, tuple) else str(report.longrepr)
        report.outcome = "failed"
        report.longrepr = f"skipped where every test dependency is required (OVALDEM_REQUIRE_TEST_DEPS=1): {reason}"


@pytest.fixture(scope="session")
def long_run(tmp_path_factory: pytest.TempPathFactory) -> pathlib.Path:
    """The tiny case sheared to 4%, a state every 0.5%: windows enough for an active band."""
    root = tmp_path_factory.mktemp("long")
    case = ovaldem.Case.from_file(TINY_CASE).replace({"name": "tiny-long", "shear.final_strain": 0.04})
    (root / "long.toml").write_text(case.text)
    cli("run", root / "long.toml", "--out", root / "run")
    return root / "run"


def tree_bytes(folder: pathlib.Path) -> dict[str, bytes]:
    """Every file under `folder`, by relative path, with its bytes."""
    return {str(p.relative_to(folder)): p.read_bytes() for p in sorted(folder.rglob("*")) if p.is_file()}
