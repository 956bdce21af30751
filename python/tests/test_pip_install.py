"""`pip install --no-build-isolation .` into a fresh virtual environment (issue 25, point 2), then
the README's example from another folder with no PYTHONPATH, then `pip uninstall voxface`. The
suite's own build tree is reused (VOXFACE_BUILD_DIR, setup.py), so the install builds nothing new."""
import os
import pathlib
import shutil
import subprocess

import pytest

from test_readme import readme_example

REPO = pathlib.Path(__file__).resolve().parents[2]


def run(args, cwd, env):
    done = subprocess.run([str(a) for a in args], cwd=cwd, env=env, capture_output=True, text=True, timeout=600)
    assert done.returncode == 0, f"{args}: exit {done.returncode}\n{done.stdout[-3000:]}\n{done.stderr[-3000:]}"
    return done.stdout


def test_pip_install_into_a_venv_runs_the_readme_example(tmp_path, speech_wav):
    build = os.environ.get("VOX_BUILD_DIR")
    if not build:
        pytest.skip("VOX_BUILD_DIR is not set (CTest sets it to the build tree)")
    env = {k: v for k, v in os.environ.items() if k not in ("PYTHONPATH", "PYTHONHOME", "VIRTUAL_ENV")}
    env.update(VOXFACE_BUILD_DIR=build, PIP_NO_INDEX="1", PIP_DISABLE_PIP_VERSION_CHECK="1",
               PIP_NO_CACHE_DIR="1", PYTHONDONTWRITEBYTECODE="1")
    venv = tmp_path / "env"
    run(["/usr/bin/python3", "-m", "venv", "--system-site-packages", venv], tmp_path, env)
    python, pip = venv / "bin" / "python", venv / "bin" / "pip"
    run([pip, "install", "--no-build-isolation", "--no-deps", REPO], tmp_path, env)

    elsewhere = tmp_path / "elsewhere"
    elsewhere.mkdir()
    shutil.copy(speech_wav, elsewhere / "speech.wav")
    out = run([python, "-c", readme_example()], elsewhere, env)
    frames = int(out.split()[0])
    assert out == f"{frames} ({frames}, 68, 2)\n"
    assert (elsewhere / "speech.json").stat().st_size > 0
    where = run([python, "-c", "import voxface, os; print(os.path.dirname(voxface.__file__))"], elsewhere, env)
    package = pathlib.Path(where.strip())
    assert package.is_relative_to(venv), package
    assert (package / "ATTRIBUTION.md").is_file()  # the default model's credit ships with it
    # The training module loads from the package too (libvoxface_train and libvoxface_cluster,
    # which it links, beside it: found there, not in the build tree).
    run([python, "-c", "import voxface._voxface_track"], elsewhere, env)
    resolved = run(["ldd", package / "libvoxface_train.so.0"], elsewhere, env)
    cluster = [line for line in resolved.splitlines() if "libvoxface_cluster.so.0" in line]
    assert cluster and str(package) in cluster[0], resolved

    run([pip, "uninstall", "-y", "voxface"], tmp_path, env)
    gone = subprocess.run([str(python), "-c", "import voxface"], cwd=elsewhere, env=env, capture_output=True)
    assert gone.returncode != 0
    assert not package.exists() or not any(package.glob("_voxface*.so"))
