"""Fixtures for the voxface Python tests (python/CMakeLists.txt runs them under CTest).

The package comes from PYTHONPATH (build/python); VOXFACE_CLI names the CLI the numbers are
compared with and VOX_SHARED_DIR the reference data (tests using it say "shared" in their name
and skip when it is absent). Speech is made with espeak-ng, so no test needs a network.
"""
import os
import pathlib
import shutil
import subprocess
import wave

import numpy as np
import pytest

REPO = pathlib.Path(__file__).resolve().parents[2]
CLI = pathlib.Path(os.environ.get("VOXFACE_CLI", REPO / "build" / "bin" / "voxface"))
SHARED = pathlib.Path(os.environ.get("VOX_SHARED_DIR", REPO.parent / "shared"))
SENTENCE = "Place blue at F two now. Set the green lamp by seven, please."


def read_wav(path):
    """(samples as int16 frames x channels, rate) with the stdlib only, at the file's own rate."""
    with wave.open(str(path), "rb") as w:
        assert w.getsampwidth() == 2, f"{path}: tests expect 16-bit PCM"
        data = np.frombuffer(w.readframes(w.getnframes()), dtype="<i2")
        return data.reshape(-1, w.getnchannels()), w.getframerate()


def run_cli(*args):
    if not CLI.exists():
        pytest.fail(f"{CLI}: the voxface CLI is not built (cmake --build build)")
    return subprocess.run([str(CLI), "-q", *map(str, args)], check=True, capture_output=True, text=True)


@pytest.fixture(scope="session")
def speech_wav(tmp_path_factory):
    """About 4 s of espeak-ng speech, 22050 Hz mono 16-bit (resampled to 16 kHz inside)."""
    if shutil.which("espeak-ng") is None:
        pytest.skip("espeak-ng is not installed (scripts/install-deps)")
    path = tmp_path_factory.mktemp("speech") / "speech.wav"
    subprocess.run(["espeak-ng", "-w", str(path), SENTENCE], check=True)
    return path


@pytest.fixture(scope="session")
def model():
    import voxface

    return voxface.Model.default()


@pytest.fixture(scope="session")
def speech_motion(model, speech_wav):
    return model.animate(str(speech_wav))


@pytest.fixture
def shared_dir():
    if not SHARED.is_dir():
        pytest.skip(f"{SHARED}: shared reference data not found (set VOX_SHARED_DIR)")
    return SHARED
