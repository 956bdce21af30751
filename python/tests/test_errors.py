"""Bad input never crashes: each case raises a Python exception naming the file or problem."""
import numpy as np
import pytest
import voxface

RATE = 16000


def tone(seconds=1.0):
    t = np.arange(int(RATE * seconds)) / RATE
    return (0.3 * np.sin(2 * np.pi * 220 * t)).astype(np.float32)


def test_missing_audio_names_it(model, tmp_path):
    with pytest.raises(voxface.Error, match="absent.wav"):
        model.animate(str(tmp_path / "absent.wav"))


def test_corrupt_audio_names_it(model, tmp_path):
    bad = tmp_path / "x.wav"
    bad.write_bytes(bytes(range(256)) * 64)
    with pytest.raises(voxface.Error, match="x.wav"):
        model.animate(str(bad))


@pytest.mark.parametrize(
    "array",
    [np.array(["a", "b", "c"]), np.array([object(), 1.0], dtype=object), np.zeros(100, np.int8),
     np.zeros(100, np.uint16), np.zeros(100, np.complex64), np.zeros(100, bool)],
    ids=["str", "object", "int8", "uint16", "complex", "bool"])
def test_wrong_dtype_is_a_type_error(model, array):
    with pytest.raises(TypeError, match="dtype"):
        model.animate(array, RATE)


def test_not_an_array_or_no_rate(model):
    with pytest.raises(TypeError, match="numpy array"):
        model.animate(12345, RATE)
    with pytest.raises(TypeError, match="sample rate"):
        model.animate(tone())
    with pytest.raises(TypeError, match="rate"):
        model.animate("speech.wav", RATE)
    with pytest.raises(TypeError, match="int"):
        model.animate(tone(), 16000.0)


def test_bad_shapes_are_value_errors(model):
    with pytest.raises(ValueError, match="3-D"):
        model.animate(np.zeros((10, 10, 2), np.float32), RATE)
    with pytest.raises(ValueError, match="0 channels"):
        model.animate(np.zeros((10, 0), np.float32), RATE)


def test_empty_array_names_the_problem(model):
    with pytest.raises(voxface.Error, match="<samples>"):
        model.animate(np.zeros(0, np.float32), RATE)
    with pytest.raises(voxface.Error, match="mic"):
        model.animate(np.zeros(0, np.float32), RATE, name="mic")


def test_nan_samples(model):
    x = tone()
    x[1234] = np.nan
    with pytest.raises(voxface.Error, match="(?i)nan|finite"):
        model.animate(x, RATE)


@pytest.mark.parametrize("rate", [0, -1, 10**12, 10**30])
def test_absurd_sample_rate(model, rate):
    with pytest.raises(voxface.Error, match="sample rate"):
        model.animate(tone(), rate)


def test_bad_options(model, speech_wav):
    with pytest.raises(voxface.Error, match="gain"):
        model.animate(str(speech_wav), gain=0.0)
    with pytest.raises(voxface.Error, match="gain"):
        model.animate(str(speech_wav), gain=11.0)
    with pytest.raises(voxface.Error, match="warp"):
        model.animate(str(speech_wav), warp=0.5)


def test_bad_export_paths(speech_motion, tmp_path):
    with pytest.raises(voxface.Error, match="unknown output format"):
        speech_motion.save(tmp_path / "m.xyz")
    with pytest.raises(voxface.Error, match="no-such-dir"):
        speech_motion.save(tmp_path / "no-such-dir" / "m.json")


def test_bad_feature_and_track_inputs(tmp_path):
    with pytest.raises(voxface.Error, match="absent.wav"):
        voxface.features(tmp_path / "absent.wav")
    with pytest.raises(voxface.Error, match="absent.mpg"):
        voxface.track(tmp_path / "absent.mpg")
    with pytest.raises(voxface.Error, match="nosuchtracker"):
        voxface.track(tmp_path / "absent.mpg", tracker="nosuchtracker")


def test_track_options_by_key(tmp_path):
    # Keywords are the tracking table's keys (docs/options.md); a wrong key or value names it.
    with pytest.raises(voxface.Error, match="unknown option 'no_such_option'"):
        voxface.track(tmp_path / "absent.mpg", no_such_option=3)
    with pytest.raises(voxface.Error, match="option 'track_passes': 'many'"):
        voxface.track(tmp_path / "absent.mpg", tracker="mesh", track_passes="many")
    # A valid set of options gets as far as the missing video.
    with pytest.raises(voxface.Error, match="absent.mpg"):
        voxface.track(tmp_path / "absent.mpg", tracker="mesh", track_passes=2, track_smooth=False)
