"""voxface.track on a shared GRID clip, against `voxface track` on the same clip."""
import csv

import numpy as np
import pytest
import voxface
from conftest import run_cli


def grid_clip(shared_dir):
    clips = sorted((shared_dir / "data" / "grid-s1" / "video").glob("*.mpg"))
    if not clips:
        pytest.skip(f"{shared_dir}/data/grid-s1/video: no GRID clips")
    return clips[0]


def test_shared_track_grid_clip_matches_the_cli(shared_dir, tmp_path):
    clip = grid_clip(shared_dir)
    tr = voxface.track(clip)
    T, P = tr["points"].shape[:2]
    assert P == len(tr["names"]) == 68
    assert tr["points"].shape == tr["registered"].shape == (T, P, 2)
    assert tr["confidence"].shape == (T, P)
    assert tr["fps"] == 25 and 60 <= T <= 80  # a 3 s GRID sentence
    assert tr["times"].shape == (T,)
    assert np.isfinite(tr["points"]).all()
    assert ((tr["confidence"] >= 0) & (tr["confidence"] <= 1)).all()

    out = tmp_path / "t.csv"
    run_cli("track", clip, "-o", out)
    with open(out, newline="") as f:
        rows = list(csv.reader(f))
    header, body = rows[0], np.array(rows[1:], dtype=float)
    assert body.shape[0] == T
    for p, name in enumerate(tr["names"][:: 17]):
        k = tr["names"].index(name)
        xs = body[:, header.index(f"{name}_x")]
        assert np.allclose(xs, tr["points"][:, k, 0], atol=0.0051), name
        assert np.allclose(body[:, header.index(f"{name}_conf")], tr["confidence"][:, k], atol=0.0051)


def test_shared_track_makes_mp4_export_available(shared_dir, model, speech_wav, speech_motion, tmp_path):
    voxface.track(grid_clip(shared_dir), threads=2)
    assert "mp4" in voxface.exporter_names()
    out = tmp_path / "speech.mp4"
    speech_motion.save(out, model=model, audio=str(speech_wav))
    assert out.stat().st_size > 1000


def test_shared_log_level_reaches_the_tracker(shared_dir, capfd):
    # _voxface_track's library calls the log in libvoxface, the one _voxface set: one level for
    # both modules although neither is imported RTLD_GLOBAL.
    clip = grid_clip(shared_dir)
    try:
        voxface.set_log_level("debug")
        voxface.track(clip, tracker="mesh")
        assert "track init: face" in capfd.readouterr().err
        voxface.set_log_level("quiet")
        voxface.track(clip, tracker="mesh")
        assert capfd.readouterr().err == ""
    finally:
        voxface.set_log_level("info")
