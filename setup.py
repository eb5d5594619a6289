# SPDX-License-Identifier: MIT
"""The build step of `pip install .` (pyproject.toml): the extension
ovaldem._ovaldem built by the project's CMake, then copied into the wheel
beside the package's Python half.

CMake builds into pip's temporary folder with the Python that runs pip; set
OVALDEM_BUILD_DIR to a configured build folder (e.g. build, from `bash
build.sh`) to build there instead, which rebuilds only what changed.
"""
import os
import pathlib
import re
import shutil
import subprocess
import sys

from setuptools import Extension, setup
from setuptools.command.build_ext import build_ext

ROOT = pathlib.Path(__file__).resolve().parent


class CMakeBuild(build_ext):
    def build_extension(self, ext: Extension) -> None:
        given = os.environ.get("OVALDEM_BUILD_DIR")
        build = pathlib.Path(given).resolve() if given else pathlib.Path(self.build_temp).resolve() / "cmake"
        if not (build / "CMakeCache.txt").exists():
            subprocess.run(["cmake", "-S", str(ROOT), "-B", str(build), "-DCMAKE_BUILD_TYPE=Release",
                            f"-DOVALDEM_PYTHON={sys.executable}"], check=True)
        subprocess.run(["cmake", "--build", str(build), "--target", "ovaldem_python", "--parallel",
                        str(os.cpu_count() or 1)], check=True)
        built = sorted((build / "python" / "ovaldem").glob("_ovaldem*.so"))
        if not built:
            sys.exit(f"setup.py: CMake built no extension in {build}/python/ovaldem (is pybind11-dev installed?)")
        target = pathlib.Path(self.get_ext_fullpath(ext.name))
        target.parent.mkdir(parents=True, exist_ok=True)
        shutil.copyfile(built[0], target)


def version() -> str:
    """The project's version, from CMakeLists.txt's project()."""
    found = re.search(r"project\(ovaldem VERSION ([0-9.]+)", (ROOT / "CMakeLists.txt").read_text())
    assert found, "CMakeLists.txt: no project(ovaldem VERSION ...)"
    return found.group(1)


setup(version=version(), ext_modules=[Extension("ovaldem._ovaldem", sources=[])], cmdclass={"build_ext": CMakeBuild},
      options={"build": {"build_base": "build/pip"}, "egg_info": {"egg_base": "build/pip"}})
