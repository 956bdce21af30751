"""The Python example in README.md runs as written (the first ```python block)."""
import pathlib
import re
import shutil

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
    assert (tmp_path / "speech.json").stat().st_size > 1000
    assert "68" in capsys.readouterr().out
