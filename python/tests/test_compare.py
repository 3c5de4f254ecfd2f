"""candela.compare and compare_images: `candela compare` as data."""
import numpy as np
import pytest

import candela
from conftest import lit_box_document


def test_compare_renders_each_integrator_and_reports_every_pair():
    scene = candela.Scene(lit_box_document(size=16))
    report = candela.compare(scene, ["path", "photon", "path"], spp=8, seed=3)
    assert list(report["images"]) == ["path#1", "photon", "path#3"]
    assert [(p["a"], p["b"]) for p in report["pairs"]] == [
        ("path#1", "photon"), ("path#1", "path#3"), ("photon", "path#3")]
    same = report["pairs"][1]  # the same integrator, seed and budget: the same image
    assert same["relative_difference"] == (0.0, 0.0, 0.0) and same["agree"]
    assert same["blocks"] == 64 and same["blocks_outside"] == 0
    np.testing.assert_array_equal(same["difference"], np.ones((16, 16, 3), np.float32))
    assert report["agree"] == all(p["agree"] for p in report["pairs"])


def test_compare_images_agrees_with_compare():
    scene = candela.Scene(lit_box_document(size=16))
    report = candela.compare(scene, ["path", "photon"], spp=8, seed=3)
    images = report["images"]
    again = candela.compare_images(images["path"], images["photon"])
    for key in ["mean_a", "mean_b", "relative_difference", "blocks_outside", "agree"]:
        assert again[key] == report["pairs"][0][key]
    mean_path = np.asarray(images["path"], dtype=np.float64).mean(axis=(0, 1))
    np.testing.assert_allclose(again["mean_a"], mean_path, rtol=1e-6)


def test_two_seeds_of_path_agree_within_their_standard_errors():
    scene = candela.Scene(lit_box_document(size=16))
    a = scene.render(integrator="path", spp=16, seed=1)
    b = scene.render(integrator="path", spp=16, seed=2)
    c = candela.compare_images(a, b)
    assert all(se > 0 for se in c["standard_error_a"])
    assert c["mean_agrees"]


def test_compare_refuses_bad_input():
    scene = candela.Scene(lit_box_document(size=16))
    with pytest.raises(candela.SceneError, match="at least two"):
        candela.compare(scene, ["path"])
    small = candela.Scene(lit_box_document(size=8)).render(spp=1)
    with pytest.raises(candela.SceneError, match="same size"):
        candela.compare_images(scene.render(spp=1), small)
