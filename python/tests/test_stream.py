"""Model.stream: frames yielded as the chunks make them final, every one once, in order."""
import numpy as np
import pytest

import voxface


def _speechlike(seconds, rate=16000):
    t = np.arange(int(seconds * rate)) / rate
    voiced = (t > 0.3) & (t < seconds - 0.3)
    tone = sum(np.sin(2 * np.pi * 140 * h * t) / h for h in range(1, 10))
    return (0.2 * tone * (0.5 - 0.5 * np.cos(2 * np.pi * 4 * t)) * voiced).astype(np.float32)


def test_frames_come_while_the_chunks_arrive():
    model = voxface.Model.load()
    audio = _speechlike(2.0)
    consumed = []

    def chunks():
        for i in range(0, len(audio), 320):  # 20 ms pieces, as a microphone callback gives
            consumed.append(i)
            yield audio[i : i + 320]

    stream = model.stream(chunks(), 16000)
    assert 0.04 < stream.lookahead_seconds <= 0.12
    frames = []
    for frame in stream:
        frames.append((frame.index, len(consumed)))
        assert frame.points.shape == (68, 2)
        assert frame.blendshapes.shape == (52,) and frame.visemes.shape == (15,)
        assert frame.mouth_shape in "ABCDEFGHX" and 0 <= frame.voicing <= 1
    assert [i for i, _ in frames] == list(range(50))
    # Frame 10 (0.4 s) came long before the last of the 100 chunks was read.
    assert frames[10][1] < 40


def test_stereo_chunks_and_bad_input():
    model = voxface.Model.load()
    mono = _speechlike(1.0)
    stereo = np.stack([mono, mono], axis=1)
    frames = list(model.stream([stereo[:8000], stereo[8000:]], 16000))
    assert len(frames) == 25
    with pytest.raises(voxface.Error, match="shorter than one frame"):
        list(model.stream([], 16000, name="mic"))
    with pytest.raises(ValueError, match="channels"):
        list(model.stream([stereo[:8000], mono[8000:]], 16000))
    with pytest.raises(voxface.Error):
        model.stream([mono], 0)
