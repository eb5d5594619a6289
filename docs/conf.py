# The manual's Sphinx configuration (MyST Markdown pages, built by
# `bash build.sh docs`, or by hand:
#   OVALDEM_BIN=build/bin/ovaldem OVALDEM_PYTHONPATH=build/python \
#     sphinx-build -W --keep-going -b html docs build/docs
# ). The tables of every case key, series.csv column and summary.json key
# are generated from the built ovaldem (`ovaldem reference NAME`), so that
# they are the parser's and the writers' own lists, never a copy that can
# drift; the Python API page imports the built module.

import os
import pathlib
import shutil
import subprocess
import sys

HERE = pathlib.Path(__file__).resolve().parent


def given_path(name):
    """The path in environment variable `name`, absolute. Sphinx runs this
    file in docs/, so a relative one is taken from where sphinx-build was
    started (the shell's PWD)."""
    value = os.environ.get(name)
    if not value:
        return None
    return str(pathlib.Path(os.environ.get("PWD", os.getcwd()), value).resolve())


# The generated tables, written before Sphinx reads a page.
GENERATED = ("case-keys", "series-columns", "summary-keys")
ovaldem_bin = given_path("OVALDEM_BIN")
if not ovaldem_bin:
    # Sphinx swallows SystemExit's message ("called sys.exit()"): say it first.
    message = "docs/conf.py: set OVALDEM_BIN to the built ovaldem (bash build.sh docs does)"
    print(message, file=sys.stderr)
    raise SystemExit(message)
(HERE / "_generated").mkdir(exist_ok=True)
for name in GENERATED:
    done = subprocess.run([ovaldem_bin, "reference", name], capture_output=True, text=True)
    if done.returncode != 0:
        message = f"docs/conf.py: `{ovaldem_bin} reference {name}` failed ({done.returncode}): {done.stderr.strip()}"
        print(message, file=sys.stderr)
        raise SystemExit(message)
    (HERE / "_generated" / f"{name}.md").write_text(done.stdout, encoding="utf-8")

# The built Python module (build/python/ovaldem.*.so), for the API page
# and for the notebook's kernel.
module_dir = given_path("OVALDEM_PYTHONPATH")
if module_dir:
    sys.path.insert(0, module_dir)
    os.environ["PYTHONPATH"] = os.pathsep.join(p for p in (module_dir, os.environ.get("PYTHONPATH")) if p)

# The notebook, executed at build time on a run of the demo's case (the
# folder in OVALDEM_RUN; `bash build.sh docs` makes one), so the page shows
# what today's build gives. Sphinx reads only its source folder: the
# notebook is copied in (docs/notebook-shear-band.ipynb, ignored by git).
ovaldem_run = given_path("OVALDEM_RUN")
if not ovaldem_run or not (pathlib.Path(ovaldem_run) / "summary.json").is_file():
    message = f"docs/conf.py: set OVALDEM_RUN to a finished run of the demo's case (now: {ovaldem_run!r})"
    print(message, file=sys.stderr)
    raise SystemExit(message)
os.environ["OVALDEM_RUN"] = ovaldem_run
os.environ.setdefault("PYDEVD_DISABLE_FILE_VALIDATION", "1")  # the kernel debugger's note on stderr
shutil.copyfile(HERE.parent / "apps" / "notebooks" / "shear-band.ipynb", HERE / "notebook-shear-band.ipynb")

project = "ovaldem"
author = "the ovaldem developers"
copyright = "the ovaldem developers, MIT licence"

# napoleon: the package's docstrings are in numpydoc form.
extensions = ["myst_parser", "nbsphinx", "sphinx.ext.autodoc", "sphinx.ext.napoleon", "sphinx.ext.mathjax"]
napoleon_google_docstring = False
default_role = "code"  # `name` in a docstring is code, as in Markdown
source_suffix = {".md": "markdown"}
root_doc = "index"
# _generated/ holds pages that others include, not pages of their own.
exclude_patterns = ["_build", "_generated", "**.ipynb_checkpoints"]

myst_heading_anchors = 4
nbsphinx_execute = "always"
nbsphinx_timeout = 600

html_theme = "sphinx_rtd_theme"
html_title = "ovaldem"
html_static_path = ["_static"]
html_css_files = ["tables.css"]
