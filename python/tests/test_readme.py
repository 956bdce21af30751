"""The Python example in README.md runs as written (the first ```python block)."""
import json
import pathlib
import re
import shutil

import numpy as np

REPO = pathlib.Path(__file__).resolve().parents[2]


def readme_example():
    text = (REPO / "README.md").read_text()
    found = re.search(r"^```python\n(.*?)^```", text, re.S | re.M)
    assert found, "README.md: no ```python block"
    return found.group(1)


def test_readme_example_runs(speech_wav, tmp_path, monkeypatch, capsys):
    code = readme_example()
    assert 3 <= len(code.strip().splitlines()) <= 8
    shutil.copy(speech_wav, tmp_path / "speech.wav")  # the example's own file name
    monkeypatch.chdir(tmp_path)
    exec(compile(code, "README.md", "exec"), {})
    # What the example promises, checked against the same work done here: it prints the frame
    # count and the points' shape and saves the motion of the default model on speech.wav.
    import voxface

    expected = voxface.Model.default().animate(str(tmp_path / "speech.wav"))
    assert (tmp_path / "speech.json").read_bytes() == expected.to_json()
    saved = json.loads((tmp_path / "speech.json").read_text())
    assert len(saved["frames"]) == expected.frames and saved["point_names"] == expected.point_names
    xs = np.array([[f["points"][n][0] for n in saved["point_names"]] for f in saved["frames"]])
    assert np.abs(xs - expected.points[:, :, 0]).max() <= 0.0005 + 1e-9
    assert capsys.readouterr().out == f"{expected.frames} ({expected.frames}, 68, 2)\n"
