"""Scene.render: the same image as the CLI, bit for bit; layers; progress; the GIL released."""
import json
import subprocess
import threading
import time

import numpy as np

import candela
from conftest import CANDELA_BIN, lit_box_document


def read_pfm(path):
    """A PFM file (linear float RGB, rows bottom to top), read here without candela."""
    with open(path, "rb") as f:
        assert f.readline().strip() == b"PF"
        width, height = map(int, f.readline().split())
        scale = float(f.readline())
        data = np.frombuffer(f.read(), dtype="<f4" if scale < 0 else ">f4")
    return data.reshape(height, width, 3)[::-1]


def cli_render(tmp_path, document, *args, formats=("exr", "pfm")):
    scene_file = tmp_path / "scene.json"
    scene_file.write_text(json.dumps(document))
    outputs = {}
    for ext in formats:
        outputs[ext] = tmp_path / f"cli.{ext}"
        subprocess.run([CANDELA_BIN, "render", str(scene_file), "-q", "-o", str(outputs[ext]),
                        *args], check=True)
    return outputs


def test_the_numpy_image_equals_the_clis_exr_bit_for_bit(tmp_path):
    document = lit_box_document(size=32)
    out = cli_render(tmp_path, document, "-i", "path", "--spp", "3", "--seed", "7",
                     "--lpe", "direct=L D E")
    image = candela.Scene(document).render(integrator="path", spp=3, seed=7,
                                           lpe={"direct": "L D E"})
    array = np.asarray(image)
    assert array.dtype == np.float32 and array.shape == (32, 32, 3)
    np.testing.assert_array_equal(array, candela.read_image(str(out["exr"])))
    np.testing.assert_array_equal(array, read_pfm(out["pfm"]))
    np.testing.assert_array_equal(image.layers["direct"],
                                  candela.read_image(str(out["exr"]), layer="direct"))
    np.testing.assert_array_equal(image.aov["variance"],
                                  candela.read_image(str(out["exr"]), layer="variance"))
    assert image.spp == 3 and image.complete and not image.interrupted


def test_every_integrator_renders_and_matches_the_cli(tmp_path):
    document = lit_box_document(size=16)
    for name in ["local", "whitted", "radiosity", "photon", "sppm", "gl"]:
        out = cli_render(tmp_path, document, "-i", name, "--spp", "2", "--seed", "1",
                         formats=["pfm"])
        image = candela.Scene(document).render(integrator=name, spp=2, seed=1)
        np.testing.assert_array_equal(np.asarray(image), read_pfm(out["pfm"]), err_msg=name)


def test_settings_and_max_depth_reach_the_integrator():
    scene = candela.Scene(lit_box_document(size=16))
    full = scene.render(integrator="path", spp=4, seed=2)
    assert {"albedo", "normal"} <= set(full.aov)
    without = scene.render(integrator="path", spp=4, seed=2, settings={"path": {"aovs": False}})
    assert not {"albedo", "normal"} & set(without.aov)
    direct = np.asarray(scene.render(integrator="path", spp=4, seed=2, max_depth=1))
    # One bounce sees no indirect light: darker in every channel's mean.
    assert np.all(direct.mean(axis=(0, 1)) < np.asarray(full).mean(axis=(0, 1)))


def test_progress_is_called_with_increasing_fractions_on_this_thread(lit_box):
    calls = []
    main = threading.get_ident()
    lit_box.render(spp=64, seed=0,
                   progress=lambda f: calls.append((f, threading.get_ident())))
    fractions = [f for f, _ in calls]
    assert len(fractions) >= 2
    assert all(b > a for a, b in zip(fractions, fractions[1:]))
    assert 0.0 <= fractions[0] and fractions[-1] == 1.0
    assert all(thread == main for _, thread in calls)


def test_another_python_thread_runs_during_a_render(lit_box):
    ticks = [0]
    done = threading.Event()

    def count():
        while not done.is_set():
            ticks[0] += 1
            time.sleep(0.001)

    counter = threading.Thread(target=count)
    counter.start()
    try:
        before = ticks[0]
        start = time.monotonic()
        lit_box.render(spp=128, seed=0, threads=1)
        seconds = time.monotonic() - start
        during = ticks[0] - before
    finally:
        done.set()
        counter.join()
    # With the GIL held through the render the counter could not move; released, it ticks about
    # once a millisecond (sleep(0.001)): ask for a tenth of that.
    assert seconds > 0.05
    assert during >= 0.1 * seconds / 0.001
