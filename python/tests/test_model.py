"""voxface.Model: the embedded default, loading from a file and from bytes, its properties read
against the .vxf file itself (parsed here from docs/model-format.md's byte layout)."""
import json
import pathlib
import struct
import zlib

import pytest
import voxface

DEFAULT_VXF = pathlib.Path(__file__).resolve().parents[2] / "models" / "default.vxf"


def read_vxf(path):
    """{section name: (type tag, payload bytes)} of a .vxf, its header and CRC-32 checked."""
    b = pathlib.Path(path).read_bytes()
    magic, version, count, size = struct.unpack_from("<8sIIQ", b, 0)
    assert (magic, version, size) == (b"VOXFACE\0", 1, len(b))
    assert zlib.crc32(b[:-4]) == struct.unpack_from("<I", b, len(b) - 4)[0]
    sections, at = {}, 24
    for _ in range(count):
        (n,) = struct.unpack_from("<I", b, at)
        name = b[at + 4:at + 4 + n].decode()
        tag = b[at + 4 + n]
        (length,) = struct.unpack_from("<Q", b, at + 5 + n)
        sections[name] = (tag, b[at + 13 + n:at + 13 + n + length])
        at += 13 + n + length
    assert at == len(b) - 4
    return sections


def matrix_shape(section):
    tag, payload = section
    assert tag == 1  # f64 matrix: rows, cols (u64), then the values
    return struct.unpack_from("<QQ", payload, 0)


def test_default_model_properties(model):
    f = read_vxf(DEFAULT_VXF)
    assert model.name == "<default>"
    assert model.fps_ratio == struct.unpack("<2q", f["model.fps"][1])
    assert model.fps == model.fps_ratio[0] / model.fps_ratio[1] == 25.0
    assert model.point_names == f["face.points"][1].decode().split("\n")[:68]
    assert len(model.point_names) == 68
    assert model.components == matrix_shape(f["face.pca.basis"])[1]
    assert model.states == matrix_shape(f["hmm.vocal.initial"])[0]
    assert "voxface.Model" in repr(model)


def test_load_without_path_is_default():
    a, b = voxface.Model.load(), voxface.Model.default()
    assert a.name == b.name == "<default>"
    assert a.point_names == b.point_names


def test_provenance_is_the_files(model):
    tag, payload = read_vxf(DEFAULT_VXF)["provenance"]
    assert tag == 4  # JSON text
    recorded = json.loads(payload)
    assert model.provenance == recorded
    assert json.loads(model.provenance_json) == recorded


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
