"""The Python module against the command line's behaviour: a numpy volume
renders to the same bytes as the same data read from a file, DrawLists
round-trip, diff gives refsplat diff's verdicts, bad input raises with the
command line's messages."""
import json
import threading

import numpy as np
import pytest

import refsplat

IMAGE = {"width": 64, "height": 48}


def field(nz=10, ny=12, nx=14):
    z, y, x = np.meshgrid(np.arange(nz), np.arange(ny), np.arange(nx), indexing="ij")
    return (np.sin(0.5 * x) * np.cos(0.3 * y) + 0.1 * z).astype(np.float32)


def write_raw(tmp_path, array, name, components=1):
    nz, ny, nx = array.shape[:3]
    array.astype("<f4").tofile(tmp_path / f"{name}.raw")
    header = {"data": f"{name}.raw", "dims": [nx, ny, nz], "spacing": [1, 1, 1], "origin": [0, 0, 0],
              "type": "float32", "endianness": "little", "components": components, "name": name}
    (tmp_path / f"{name}.json").write_text(json.dumps(header))


def test_a_numpy_volume_renders_as_the_same_data_from_a_file(tmp_path):
    a = field()
    write_raw(tmp_path, a, "density")
    scene = {"scalar": "density", "image": IMAGE}
    (tmp_path / "s.json").write_text(json.dumps({**scene, "data": {"file": "density.json"}}))
    from_file = refsplat.render(str(tmp_path / "s.json"))
    from_array = refsplat.render(scene, volume=a)
    assert from_file.shape == (48, 64, 4) and from_file.dtype == np.float32
    assert from_file.max() > 0
    assert np.array_equal(from_file, from_array)


def test_a_numpy_vector_volume_renders_as_the_same_data_from_a_file(tmp_path):
    v = np.stack([field(), 0.5 * field(), np.ones_like(field())], axis=-1)
    write_raw(tmp_path, v, "wind", components=3)
    scene = {"technique": "line-bundles", "vector": "wind", "scalar": "wind_magnitude", "image": IMAGE}
    (tmp_path / "s.json").write_text(json.dumps({**scene, "data": {"file": "wind.json"}}))
    assert np.array_equal(refsplat.render(str(tmp_path / "s.json")), refsplat.render(scene, volume=v))


def test_record_save_replay(tmp_path):
    scene = {"technique": "line-bundles", "data": {"size": 12}, "image": IMAGE}
    dl = refsplat.record(scene)
    assert (dl.width, dl.height) == (64, 48) and dl.primitives > 0
    dl.save(str(tmp_path / "f.rsdl"))
    image = refsplat.render(scene)
    assert np.array_equal(refsplat.replay(dl), image)
    assert np.array_equal(refsplat.replay(str(tmp_path / "f.rsdl")), image)


def test_diff_verdicts():
    a = refsplat.render({"data": {"size": 12}, "image": IMAGE})
    assert refsplat.diff(a, a).verdict == "pass" and refsplat.diff(a, a)
    b = a.copy()
    b[10, 20, 1] += 0.25
    d = refsplat.diff(a, b, fail=0.1)
    assert d.verdict == "fail" and not d
    assert d.max_pixel == (20, 10) and d.max_channel == "G"
    assert abs(d.max_error - 0.25) < 1e-6 and d.pixels_over_fail == 1
    assert refsplat.diff(a, b, fail=0.5, warn=0.1).verdict == "warn"
    assert refsplat.diff(a, a[:, :32]).verdict == "size"


def test_bad_input_raises_with_the_command_lines_messages(tmp_path):
    with pytest.raises(RuntimeError, match=r'scene.splat.kind: expected one of .*did you mean "texture"'):
        refsplat.render({"splat": {"kind": "textre"}})
    with pytest.raises(RuntimeError, match="scene.hairs.width"):
        refsplat.render({"technique": "hair-splats", "hairs": {"width": 0}})
    with pytest.raises(RuntimeError, match="no such scene file"):
        refsplat.render(str(tmp_path / "missing.json"))
    (tmp_path / "bad.json").write_text('{"data": {"file": "nowhere.nc"}}')
    with pytest.raises(RuntimeError, match="nowhere.nc"):
        refsplat.render(str(tmp_path / "bad.json"))
    with pytest.raises(ValueError, match=r"shape \(nz, ny, nx\)"):
        refsplat.render({}, volume=np.zeros((4, 4), np.float32))
    with pytest.raises(ValueError, match="noise.field: missing"):
        refsplat.render({"technique": "noise-splats", "image": IMAGE})
    with pytest.raises(RuntimeError, match="DrawList file"):
        (tmp_path / "x.rsdl").write_bytes(b"not a drawlist")
        refsplat.replay(str(tmp_path / "x.rsdl"))


def test_renders_run_side_by_side_in_threads():
    # The GIL is released while rendering: two threads' frames come out the
    # same as one thread's.
    scene = {"data": {"size": 20}, "image": IMAGE}
    want = refsplat.render(scene)
    got = [None, None]

    def run(i):
        got[i] = refsplat.render(scene, threads=1)

    threads = [threading.Thread(target=run, args=(i,)) for i in range(2)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert all(np.array_equal(g, want) for g in got)
