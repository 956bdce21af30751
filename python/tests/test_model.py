"""voxface.Model: the embedded default, loading from a file and from bytes."""
import pathlib

import pytest
import voxface

DEFAULT_VXF = pathlib.Path(__file__).resolve().parents[2] / "models" / "default.vxf"


def test_default_model_properties(model):
    assert model.name == "<default>"
    assert model.fps == 25.0
    assert model.fps_ratio == (25, 1)
    assert len(model.point_names) == 68
    assert all(isinstance(n, str) and n for n in model.point_names)
    assert model.components > 0
    assert model.states > 1
    assert "voxface.Model" in repr(model)


def test_load_without_path_is_default():
    a, b = voxface.Model.load(), voxface.Model.default()
    assert a.name == b.name == "<default>"
    assert a.point_names == b.point_names


def test_provenance_is_a_dict(model):
    p = model.provenance
    assert isinstance(p, dict) and p
    assert isinstance(model.provenance_json, str)


def test_load_file_and_from_bytes_match_default(model):
    m = voxface.Model.load(str(DEFAULT_VXF))
    assert m.name == str(DEFAULT_VXF)
    b = voxface.Model.from_bytes(DEFAULT_VXF.read_bytes(), "copy.vxf")
    assert b.name == "copy.vxf"
    for x in (m, b):
        assert (x.point_names, x.components, x.states) == (model.point_names, model.components, model.states)


def test_missing_model_file_names_it(tmp_path):
    path = tmp_path / "nope.vxf"
    with pytest.raises(voxface.Error, match="nope.vxf"):
        voxface.Model.load(str(path))


def test_corrupt_model_bytes_name_it():
    with pytest.raises(voxface.Error, match="junk.vxf"):
        voxface.Model.from_bytes(b"this is not a model" * 10, "junk.vxf")
    truncated = DEFAULT_VXF.read_bytes()[:1000]
    with pytest.raises(voxface.Error, match="cut.vxf"):
        voxface.Model.from_bytes(truncated, "cut.vxf")


def test_error_is_a_runtime_error():
    assert issubclass(voxface.Error, RuntimeError)
    assert set(voxface.exporter_names()) >= {"json", "csv"}
