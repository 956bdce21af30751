"""The controls a Motion carries (docs/controls.md) as numpy arrays, equal to what the
.controls.json file says, and the lipsync cues as `voxface lipsync` writes them."""
import json

import numpy as np

from conftest import run_cli


def test_controls_arrays(speech_motion):
    t = speech_motion.frames
    b = speech_motion.blendshapes
    assert b.shape == (t, 52) and len(speech_motion.blendshape_names) == 52
    assert b.min() >= 0 and b.max() <= 1
    assert "jawOpen" in speech_motion.blendshape_names
    assert "tongueOut" in speech_motion.undriven_blendshapes
    v = speech_motion.visemes
    assert v.shape == (t, 15)
    np.testing.assert_allclose(v.sum(axis=1), 1, atol=1e-9)
    assert speech_motion.action_units.shape == (t, len(speech_motion.action_unit_names))
    assert len(speech_motion.mouth_shapes) == t
    assert set(speech_motion.mouth_shapes) <= set("ABCDEFGHX")
    # The sentence opens the mouth: some frames are well open, some silent.
    assert speech_motion.mouth_opening.max() > 0.5
    cues = speech_motion.mouth_cues
    assert cues[0][0] == 0 and all(a[1] == b[0] for a, b in zip(cues, cues[1:]))


def test_controls_match_the_file(speech_wav, speech_motion, tmp_path):
    out = tmp_path / "s.controls.json"
    run_cli("animate", str(speech_wav), "-o", str(out))
    d = json.loads(out.read_text())
    got = np.array([f["blendshapes"] for f in d["frames"]])
    np.testing.assert_allclose(got, speech_motion.blendshapes, atol=5e-5)
    assert "".join(f["mouth_shape"] for f in d["frames"]) == speech_motion.mouth_shapes
    assert [(c["start"], c["end"], c["value"]) for c in d["mouth_cues"]] == [
        (round(a, 2), round(b, 2), s) for a, b, s in speech_motion.mouth_cues]
