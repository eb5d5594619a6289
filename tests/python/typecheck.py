# SPDX-License-Identifier: MIT
"""The package's types (ctest python.types): mypy --strict on the package,
on tests/python and on the notebook's code cells, and mypy's stubtest of
the stub ovaldem/_ovaldem.pyi against the built extension, so that a
binding changed without its stub fails.

Usage: typecheck.py PACKAGE_PARENT (build/python).
"""
import json
import os
import pathlib
import subprocess
import sys
import tempfile

HERE = pathlib.Path(__file__).resolve().parent
NOTEBOOK = HERE.parents[1] / "apps" / "notebooks" / "shear-band.ipynb"
ENV = dict(os.environ)


def notebook_code(folder: pathlib.Path) -> pathlib.Path:
    """The notebook's code cells, in order, as one module."""
    cells = json.loads(NOTEBOOK.read_text())["cells"]
    code = "\n\n".join("".join(c["source"]) for c in cells if c["cell_type"] == "code")
    path = folder / "shear_band_notebook.py"
    path.write_text(code + "\n")
    return path


def run(*args: str, cwd: pathlib.Path | None = None) -> bool:
    print("$", " ".join(args), flush=True)
    return subprocess.run([sys.executable, "-m", *args], cwd=cwd, env=ENV).returncode == 0


def main() -> int:
    parent = pathlib.Path(sys.argv[1]).resolve()
    ENV.update(PYTHONPATH=str(parent), MYPYPATH=str(parent))
    package = parent / "ovaldem"
    config = str(HERE / "mypy.ini")
    with tempfile.TemporaryDirectory() as folder:
        ok = run("mypy", "--config-file", config, str(package), str(notebook_code(pathlib.Path(folder))))
        ok = run("mypy", "--config-file", config, ".", cwd=HERE) and ok
    ok = run("mypy.stubtest", "--allowlist", str(HERE / "stubtest-allowlist.txt"), "ovaldem._ovaldem") and ok
    print("types: " + ("all checks passed" if ok else "FAILED"))
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
