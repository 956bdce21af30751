"""The Python module gives the CLI's numbers (issue 11): `voxface animate` and `voxface features`
on the same file, compared to their printed precision, and to_json() byte for byte."""
import csv
import json

import numpy as np
import voxface
from conftest import run_cli


def test_animate_numbers_equal_the_cli_json(speech_wav, speech_motion, tmp_path):
    out = tmp_path / "cli.json"
    run_cli("animate", speech_wav, "-o", out)
    cli = json.loads(out.read_text())
    m = speech_motion
    assert cli["point_names"] == m.point_names
    assert cli["fps"] == m.fps
    assert len(cli["frames"]) == m.frames
    points = np.array([[f["points"][n] for n in cli["point_names"]] for f in cli["frames"]])
    # The writer prints points with 3 decimals, times with 6, confidence to 6 significant digits.
    assert np.abs(points - m.points).max() <= 0.0005 + 1e-9
    assert np.array_equal([f["state"] for f in cli["frames"]], m.states)
    assert np.abs(np.array([f["time"] for f in cli["frames"]]) - m.times).max() <= 5e-7 + 1e-12
    assert np.allclose([f["confidence"] for f in cli["frames"]], m.confidence, rtol=5e-6, atol=1e-12)


def test_to_json_is_byte_identical_to_the_cli(speech_wav, speech_motion, tmp_path):
    out = tmp_path / "cli.json"
    run_cli("animate", speech_wav, "-o", out)
    assert speech_motion.to_json() == out.read_bytes()


def test_soft_csv_is_byte_identical_to_the_cli(model, speech_wav, tmp_path):
    out = tmp_path / "cli.csv"
    run_cli("animate", speech_wav, "--soft", "--gain", "1.5", "-o", out)
    model.animate(speech_wav, soft=True, gain=1.5).save(tmp_path / "py.csv")
    assert (tmp_path / "py.csv").read_bytes() == out.read_bytes()


def test_features_equal_the_cli_csv(speech_wav, tmp_path):
    names, values = voxface.features(speech_wav)
    out = tmp_path / "f.csv"
    run_cli("features", speech_wav, "-o", out)
    with open(out, newline="") as f:
        rows = list(csv.reader(f))
    assert rows[0] == ["frame", "time", *names]
    cli = np.array(rows[1:], dtype=float)[:, 2:]
    assert values.shape == cli.shape and values.dtype == np.float64
    assert np.allclose(values, cli, rtol=1e-8, atol=1e-12)  # the CSV's 9 significant digits


def test_features_shape_and_names(speech_wav, speech_motion):
    names, values = voxface.features(str(speech_wav))
    assert len(names) == values.shape[1] > 5
    assert len(set(names)) == len(names)
    assert values.shape[0] == speech_motion.frames  # both one row per 25 fps frame
    assert np.isfinite(values).all()


def test_shared_real_speech_matches_the_cli(model, shared_dir, tmp_path):
    flac = shared_dir / "data" / "speech" / "jfk.flac"
    if not flac.exists():
        import pytest

        pytest.skip(f"{flac}: not in the shared data")
    out = tmp_path / "jfk.json"
    run_cli("animate", flac, "-o", out)
    assert model.animate(flac).to_json() == out.read_bytes()
