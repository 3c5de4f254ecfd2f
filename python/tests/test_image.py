"""candela.Image: numpy views without a copy, AOVs, writing; no leak over many renders."""
import gc

import numpy as np

import candela
from conftest import two_material_document, lit_box_document


def test_numpy_sees_the_image_without_a_copy(two_materials):
    image = two_materials.render()
    a, b = np.asarray(image), image.array
    assert a.dtype == np.float32 and a.shape == (image.height, image.width, 3) == image.shape
    assert np.shares_memory(a, b)  # both views of the Image's own buffer
    assert not a.flags.writeable
    del image
    gc.collect()
    assert np.isfinite(b).all()  # the view keeps the image alive


def test_aovs_and_layers_are_views_of_the_right_shape():
    image = candela.Scene(lit_box_document(size=16)).render(
        integrator="path", spp=2, lpe={"caustics": "L S+ D E"})
    assert set(image.aov) >= {"samples", "variance"}
    assert image.aov["samples"].shape == (16, 16)
    np.testing.assert_array_equal(image.aov["samples"], np.full((16, 16), 2.0, np.float32))
    assert image.layers["caustics"].shape == (16, 16, 3)
    # The scene has no specular surface: no L S+ D E path exists.
    assert not image.layers["caustics"].any()


def test_the_mean_is_the_arrays_mean(two_materials):
    image = two_materials.render()
    np.testing.assert_allclose(image.mean, np.asarray(image, dtype=np.float64).mean(axis=(0, 1)),
                               rtol=1e-6)
    assert image.standard_error == (0.0, 0.0, 0.0)  # one sample per pixel: no spread known


def test_write_and_read_back(two_materials, tmp_path):
    image = two_materials.render()
    image.write(str(tmp_path / "x.exr"))
    np.testing.assert_array_equal(candela.read_image(str(tmp_path / "x.exr")), np.asarray(image))
    image.write(str(tmp_path / "x.png"))
    assert (tmp_path / "x.png").stat().st_size > 0


def rss_bytes():
    with open("/proc/self/statm") as f:
        return int(f.read().split()[1]) * 4096


def test_no_leak_over_100_load_and_render_cycles(tmp_path):
    path = tmp_path / "scene.json"
    candela.Scene(two_material_document()).save(str(path))

    def cycle():
        image = candela.load(str(path)).render(integrator="path", spp=2)
        return float(np.asarray(image).sum())

    for _ in range(10):  # warm up: allocator pools, thread pools, caches
        cycle()
    gc.collect()
    before = rss_bytes()
    for _ in range(100):
        cycle()
    gc.collect()
    growth = rss_bytes() - before
    assert growth < 5 * 1024 * 1024, f"RSS grew {growth / 1e6:.1f} MB over 100 cycles"
