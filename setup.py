"""The Python package, built by CMake (pyproject.toml; docs/python.md "Installing with pip").

`pip install .` configures and builds the bindings in build-pip/ (the `voxface_python` target:
the two extension modules and the libraries they load), then installs python/voxface/ with the
modules and libvoxface.so.0 / libvoxface_train.so.0 / libvoxface_cluster.so.0 beside them: the
modules and libvoxface_train find their libraries through RUNPATH $ORIGIN, so `import voxface` works from any
folder with no environment variable, and the default model is inside libvoxface. VOXFACE_BUILD_DIR
names an already configured build tree to build and take them from instead (the test does, to
reuse the suite's build). Dependencies are the Debian packages of scripts/install-deps.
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
# libvoxface_train links libvoxface_cluster (MPI ranks; docs/scale-out.md). The package's own build
# leaves MPI out (-DVOX_WITH_MPI=OFF): a Python user's process is one process, and the package then
# needs no Open MPI runtime on the machine it is installed on.
LIBRARIES = ("libvoxface.so.0", "libvoxface_train.so.0", "libvoxface_cluster.so.0")
# The credits of what libvoxface embeds, which travel with it: the default model's training data
# (GRID, CC BY 4.0) and the 3D head's mesh (MediaPipe, Apache 2.0).
CREDITS = {"models/ATTRIBUTION.md": "ATTRIBUTION.md", "assets/mediapipe-canonical-face/LICENSE": "MEDIAPIPE-LICENSE"}


def version():
    found = re.search(r"project\(voxface VERSION ([0-9.]+)", (ROOT / "CMakeLists.txt").read_text())
    if not found:
        sys.exit("setup.py: CMakeLists.txt names no project version")
    return found.group(1)


class CMakeBuild(build_ext):
    """Builds the extensions with CMake and puts them, with their libraries, in the package."""

    def run(self):
        given = os.environ.get("VOXFACE_BUILD_DIR")
        build = pathlib.Path(given).resolve() if given else ROOT / "build-pip"
        if given and not (build / "CMakeCache.txt").is_file():
            sys.exit(f"setup.py: VOXFACE_BUILD_DIR={given} is not a configured build tree (no CMakeCache.txt)")
        if not given:
            subprocess.check_call(["cmake", "-S", str(ROOT), "-B", str(build), "-DCMAKE_BUILD_TYPE=Release",
                                   "-DVOX_BUILD_PYTHON=ON", "-DVOX_BUILD_TESTS=OFF", "-DVOX_BUILD_BENCHMARKS=OFF",
                                   "-DVOX_WITH_MPI=OFF",
                                   f"-DPython3_EXECUTABLE={sys.executable}"])
        subprocess.check_call(["cmake", "--build", str(build), "-j", str(os.cpu_count() or 2),
                               "--target", "voxface_python"])
        package = pathlib.Path(self.build_lib) / "voxface"
        package.mkdir(parents=True, exist_ok=True)
        built = list((build / "python" / "voxface").glob("_voxface*.so"))
        if len(built) != 2:
            sys.exit(f"setup.py: {build}/python/voxface holds {len(built)} extension modules, not 2")
        for module in built:
            shutil.copyfile(module, package / module.name)
        for name in LIBRARIES:
            shutil.copyfile((build / "lib" / name).resolve(), package / name)  # the file, not the link
        for source, name in CREDITS.items():
            shutil.copyfile(ROOT / source, package / name)


setup(
    version=version(),
    package_dir={"": "python"},
    packages=["voxface"],
    ext_modules=[Extension("voxface._voxface", sources=[]), Extension("voxface._voxface_track", sources=[])],
    cmdclass={"build_ext": CMakeBuild},
    zip_safe=False,
)
