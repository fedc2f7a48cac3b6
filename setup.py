"""Builds the compiled core of the `cac` Python module with CMake for pip and `python -m build`.

Only the extension's target is built (no tests, benchmarks or MPI); CMAKE_ARGS adds configure
options, CMAKE_BUILD_PARALLEL_LEVEL sets the jobs, and ccache is used when it is on PATH. The
presets (when the tree has them) go into the wheel's data, <prefix>/share/cac, where
cac::data_dir() finds them from the module.
"""

import os
import pathlib
import re
import shlex
import shutil
import subprocess
import sys

from setuptools import Extension, setup
from setuptools.command.build_ext import build_ext

ROOT = pathlib.Path(__file__).resolve().parent


def cmake_version():
    """project(cac VERSION x.y.z) of CMakeLists.txt: the one version of the suite."""
    text = (ROOT / "CMakeLists.txt").read_text()
    m = re.search(r"project\(cac VERSION ([0-9.]+)", text)
    if not m:
        raise RuntimeError("CMakeLists.txt: no 'project(cac VERSION x.y.z)'")
    return m.group(1)


class CMakeBuild(build_ext):
    """Configures and builds cac_python_core, then copies cac/_cac*.so where setuptools wants it."""

    def build_extension(self, ext):
        # One level below the tree, as scripts/build.sh's build/ is: ccache (with CCACHE_BASEDIR
        # the tree, set below as build.sh sets it) hashes paths relative to each object's folder,
        # so build-py/core/ and build/core/ give the same command lines and a wheel built beside a
        # build of the tree reuses its compiles (tests/install/wheel_test.sh: 360 s without).
        build_dir = ROOT / "build-py"
        args = [
            "-DCMAKE_BUILD_TYPE=Release",
            f"-DPython_EXECUTABLE={sys.executable}",
            "-DCAC_WITH_PYTHON=ON",
            "-DCAC_BUILD_TESTS=OFF",
            "-DCAC_BUILD_BENCH=OFF",
            "-DCAC_WITH_MPI=OFF",
        ]
        if shutil.which("ccache"):
            args.append("-DCMAKE_CXX_COMPILER_LAUNCHER=ccache")
            os.environ.setdefault("CCACHE_BASEDIR", str(ROOT))
        args += shlex.split(os.environ.get("CMAKE_ARGS", ""))
        subprocess.run(["cmake", "-S", str(ROOT), "-B", str(build_dir)] + args, check=True)
        jobs = os.environ.get("CMAKE_BUILD_PARALLEL_LEVEL", str(os.cpu_count() or 1))
        subprocess.run(["cmake", "--build", str(build_dir), "--target", "cac_python_core", "-j",
                        jobs], check=True)
        built = sorted((build_dir / "python" / "cac").glob("_cac*.so"))
        if not built:
            raise RuntimeError(f"CMake built no _cac*.so in {build_dir / 'python' / 'cac'}")
        target = pathlib.Path(self.get_ext_fullpath(ext.name))
        target.parent.mkdir(parents=True, exist_ok=True)
        shutil.copyfile(built[0], target)


def preset_files():
    """(share/cac/presets/..., [files]) pairs of the presets folder, if the tree has one."""
    presets = ROOT / "presets"
    out = {}
    for f in sorted(presets.rglob("*")) if presets.is_dir() else []:
        if f.is_file():
            rel = f.parent.relative_to(ROOT)
            out.setdefault(str(pathlib.Path("share/cac") / rel), []).append(str(f.relative_to(ROOT)))
    return sorted(out.items())


setup(
    version=cmake_version(),
    ext_modules=[Extension("cac._cac", sources=[])],
    cmdclass={"build_ext": CMakeBuild},
    data_files=preset_files(),
    zip_safe=False,
    # Beside, not inside, the CMake build folder build/ of scripts/build.sh (the extension's own
    # CMake build is build-py/, CMakeBuild says why).
    options={"build": {"build_base": "build-pip"}},
)
