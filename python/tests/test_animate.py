"""Model.animate on files and numpy arrays: shapes, options, and arrays vs files."""
import csv
import subprocess

import numpy as np
import pytest
from conftest import SENTENCE, read_wav


def high_voice(speech_wav):
    """The sentence in espeak-ng's voice raised (pitch 90 of 99): about 150 Hz, 1.4 times the
    default model's speaker's, beside the session's speech file."""
    path = speech_wav.parent / "high.wav"
    if not path.exists():
        subprocess.run(["espeak-ng", "-p", "90", "-w", str(path), SENTENCE], check=True)
    return path


def test_motion_arrays(model, speech_motion):
    m = speech_motion
    T, P = m.frames, len(model.point_names)
    assert T == len(m) > 50
    assert m.point_names == model.point_names
    assert m.fps == 25.0 and m.fps_ratio == (25, 1)
    assert m.points.shape == (T, P, 2) and m.points.dtype == np.float64
    assert m.states.shape == (T,) and np.issubdtype(m.states.dtype, np.integer)
    assert ((m.states >= 0) & (m.states < model.states)).all()
    assert m.confidence.shape == (T,) and ((m.confidence >= 0) & (m.confidence <= 1)).all()
    assert np.allclose(m.times, np.arange(T) / 25.0)
    assert m.coefficients.shape == (T, model.components)
    assert m.sample_rate == 16000 and m.samples > 0
    assert np.isfinite(m.points).all()


def test_pathlike_is_accepted(model, speech_wav, speech_motion):
    assert np.array_equal(model.animate(speech_wav).points, speech_motion.points)


def test_samples_give_the_file_numbers(model, speech_wav, speech_motion):
    pcm, rate = read_wav(speech_wav)
    assert rate == 22050  # espeak-ng's own rate: the array path must resample like the file
    floats = model.animate((pcm[:, 0] / 32768.0).astype(np.float32), rate)
    ints = model.animate(pcm[:, 0], rate)  # int16 PCM is scaled by 1/32768, as libsndfile does
    for m in (floats, ints):
        assert np.array_equal(m.points, speech_motion.points)
        assert np.array_equal(m.states, speech_motion.states)
        assert np.array_equal(m.confidence, speech_motion.confidence)


def test_float64_and_noncontiguous_are_converted(model, speech_wav, speech_motion):
    pcm, rate = read_wav(speech_wav)
    x = pcm[:, 0] / 32768.0  # float64
    assert np.array_equal(model.animate(x, rate).points, speech_motion.points)
    doubled = np.repeat(x.astype(np.float32), 2)[::2]  # a strided view
    assert not doubled.flags["C_CONTIGUOUS"]
    assert np.array_equal(model.animate(doubled, rate).points, speech_motion.points)


def test_stereo_frames_by_channels_matches_the_stereo_file(model, speech_wav, tmp_path):
    stereo = tmp_path / "stereo.wav"
    # Left: the speech; right: the speech at half level, so a wrong interleaving would show.
    subprocess.run(["sox", str(speech_wav), str(stereo), "remix", "1", "1v0.5"], check=True)
    pcm, rate = read_wav(stereo)
    assert pcm.shape[1] == 2
    from_file = model.animate(str(stereo))
    from_array = model.animate(pcm, rate)
    from_floats = model.animate(pcm.astype(np.float32) / 32768, rate)
    assert np.array_equal(from_array.points, from_file.points)
    assert np.array_equal(from_floats.points, from_file.points)


def test_soft_is_the_default_and_hard_changes_the_trajectory_not_the_states(model, speech_wav, speech_motion):
    assert np.array_equal(model.animate(str(speech_wav), soft=True).points, speech_motion.points)
    hard = model.animate(str(speech_wav), soft=False)
    assert hard.frames == speech_motion.frames
    assert np.array_equal(hard.states, speech_motion.states)
    assert not np.allclose(hard.points, speech_motion.points)
    assert np.abs(hard.points - speech_motion.points).max() < 20  # same face, the Viterbi path


def test_gain_scales_the_motion_linearly(model, speech_wav, speech_motion):
    g2 = model.animate(str(speech_wav), gain=2.0)
    g3 = model.animate(str(speech_wav), gain=3.0)
    step1 = g2.points - speech_motion.points
    step2 = g3.points - g2.points
    assert np.abs(step1).max() > 0.1
    assert np.allclose(step1, step2, atol=1e-6)
    assert np.allclose(g2.coefficients, 2 * speech_motion.coefficients, atol=1e-9)
    assert np.array_equal(g2.states, speech_motion.states)


def test_velocity_weight_changes_the_trajectory(model, speech_wav, speech_motion):
    v = model.animate(str(speech_wav), velocity_weight=4.0)
    assert v.points.shape == speech_motion.points.shape
    assert not np.allclose(v.points, speech_motion.points)


def test_save_json_and_csv(speech_motion, tmp_path):
    m = speech_motion
    m.save(tmp_path / "m.json")
    m.save(str(tmp_path / "m.csv"))
    m.save(tmp_path / "m.txt", "csv")
    assert (tmp_path / "m.json").read_bytes() == m.to_json()
    # The CSV read back: its header names every point, and each row is the motion's frame to the
    # printed precision (times 6 decimals, confidences 6 significant digits, points 3 decimals).
    with open(tmp_path / "m.csv", newline="") as f:
        rows = list(csv.reader(f))
    assert rows[0] == ["frame", "time", "state", "confidence",
                       *[f"{n}_{c}" for n in m.point_names for c in ("x", "y")]]
    body = np.array(rows[1:], dtype=float)
    assert body.shape == (m.frames, 4 + 2 * len(m.point_names))
    assert np.array_equal(body[:, 0], np.arange(m.frames))
    assert np.abs(body[:, 1] - m.times).max() <= 5e-7 + 1e-12
    assert np.array_equal(body[:, 2], m.states)
    assert np.allclose(body[:, 3], m.confidence, rtol=5e-6, atol=1e-12)
    assert np.abs(body[:, 4:] - m.points.reshape(m.frames, -1)).max() <= 0.0005 + 1e-9
    assert (tmp_path / "m.txt").read_bytes() == (tmp_path / "m.csv").read_bytes()


def test_warp_and_adapt_keep_the_frames(model, speech_wav, speech_motion):
    warped = model.animate(str(speech_wav), warp=0.88)
    assert warped.frames == speech_motion.frames
    assert not np.array_equal(warped.points, speech_motion.points)
    # adapt chooses the warp from the input's pitch and a feature transform (fMLLR) from its
    # features under that warp, as adapting the model to the same recording does: the motion is
    # the adapted model's. espeak-ng's default voice is near the model's speaker's pitch (warp 1),
    # so a higher one, which must be warped.
    high = high_voice(speech_wav)
    adapted_model = model.adapted([str(high)])
    chosen = adapted_model.warp
    assert 0.84 <= chosen < 0.95
    # Doubled, the recording has the same median pitch, so the same warp.
    assert model.adapted([str(high)] * 2).warp == chosen
    adapted = model.animate(str(high), adapt=True)
    assert np.array_equal(adapted.points, adapted_model.animate(str(high)).points)
    assert not np.array_equal(adapted.points, model.animate(str(high), warp=chosen).points)
    assert not np.array_equal(adapted.points, model.animate(str(high)).points)


def test_adapted_model_stores_a_warp_and_a_transform(model, speech_wav):
    high = high_voice(speech_wav)
    adapted = model.adapted([str(high)] * 2)
    assert model.warp == 1.0
    assert 0.84 <= adapted.warp < 0.95
    record = adapted.provenance["adaptation"]
    assert record["audio"] == [str(high)] * 2
    assert record["warp"] == adapted.warp and record["median_f0_hz"] > record["reference_f0_hz"]
    assert record["method"] == "vtln-pitch+fmllr" and record["fmllr_frames"] > 50
    # The stored warp and feature transform are applied to every input: the same motion each
    # time, and not the warp's alone.
    motion = adapted.animate(str(high))
    assert np.array_equal(motion.points, adapted.animate(str(high)).points)
    assert not np.array_equal(motion.points, model.animate(str(high), warp=adapted.warp).points)


def test_the_phonetic_stream_can_be_left_out_and_given_a_transcript(model, speech_wav, speech_motion):
    without = model.animate(str(speech_wav), phonetic=False)
    assert without.frames == speech_motion.frames
    assert not np.allclose(without.points, speech_motion.points)
    # Words with no path through the speech (espeak-ng's voice finds none, even for its own
    # sentence) fall back to the phone loop's posteriors: the motion with no transcript.
    aligned = model.animate(str(speech_wav), transcript="place blue at F two now")
    assert np.array_equal(aligned.points, speech_motion.points)


def test_shared_transcript_of_a_grid_clip_changes_the_motion(model, shared_dir):
    # GRID's own words (its align file) do align: the phonetic stream, so the motion, changes;
    # another sentence's words find no path and give the loop's motion again.
    clip = shared_dir / "data" / "grid-s1" / "video" / "bbaf2n.mpg"
    if not clip.exists():
        pytest.skip(f"{clip}: not in the shared data")
    words = " ".join(line.split()[2] for line in (shared_dir / "data" / "grid-s1" / "align" / "bbaf2n.align")
                     .read_text().splitlines() if line.split()[2] != "sil")
    assert words == "bin blue at f two now"
    loop = model.animate(clip)
    aligned = model.animate(clip, transcript=words)
    assert aligned.frames == loop.frames and np.isfinite(aligned.points).all()
    assert 0.1 < np.abs(aligned.points - loop.points).max() < 20
    assert np.array_equal(model.animate(clip, transcript="set green by seven again").points, loop.points)


def test_progress_reports_each_stage_and_can_stop_the_call(model, speech_wav, speech_motion):
    seen = []
    motion = model.animate(str(speech_wav), progress=lambda *report: seen.append(report))
    assert np.array_equal(motion.points, speech_motion.points)
    stages = [s for s, _, _, _ in seen]
    assert stages[0].startswith("analysing") and stages[-1] == "synthesising"
    assert "recognising phones" in stages  # the default model's phonetic stream
    for stage, unit, done, total in seen:
        assert unit == "frames" and 0 <= done <= total
    assert seen[-1][2] == seen[-1][3] == motion.frames

    class Stop(Exception):
        pass

    def stop(stage, unit, done, total):
        raise Stop(stage)

    with pytest.raises(Stop):
        model.animate(str(speech_wav), progress=stop)
    with pytest.raises(TypeError, match="callable"):
        model.animate(str(speech_wav), progress=3)
    with pytest.raises(TypeError, match="file"):
        model.animate(np.zeros(16000, dtype=np.float32), 16000, progress=print)
