"""Ctrl-C during Scene.render: KeyboardInterrupt within a second, the image so far kept."""
import _thread
import threading
import time

import numpy as np
import pytest

import candela
from conftest import lit_box_document


def test_keyboard_interrupt_stops_the_render_and_keeps_the_image():
    scene = candela.Scene(lit_box_document(size=64))
    first_pass = threading.Event()
    sent = []

    def interrupt():
        first_pass.wait(60)
        time.sleep(0.2)
        sent.append(time.monotonic())
        _thread.interrupt_main()  # as Ctrl-C: SIGINT's handler runs in the main thread

    timer = threading.Thread(target=interrupt)
    timer.start()
    with pytest.raises(KeyboardInterrupt) as caught:
        # 10^5 spp at 64x64 takes minutes: the interrupt comes long before the end.
        scene.render(spp=100000, seed=0,
                     progress=lambda f: first_pass.set() if f > 0 else None)
    stopped = time.monotonic()
    timer.join()
    assert isinstance(caught.value, candela.RenderInterrupted)
    assert stopped - sent[0] < 1.0
    image = caught.value.image
    assert image is not None and image.interrupted and not image.complete
    assert 0 < image.spp < 100000
    array = np.asarray(image)
    assert array.shape == (64, 64, 3) and np.all(np.isfinite(array)) and array.mean() > 0


def test_an_error_in_the_progress_callback_stops_the_render_and_is_raised():
    scene = candela.Scene(lit_box_document(size=32))

    def fail(fraction):
        if fraction > 0:
            raise RuntimeError("stop here")

    start = time.monotonic()
    with pytest.raises(RuntimeError, match="stop here"):
        scene.render(spp=100000, seed=0, progress=fail)
    assert time.monotonic() - start < 60  # stopped, not run to 10^5 spp


def test_a_time_budget_ends_the_render_with_an_image():
    image = candela.Scene(lit_box_document(size=32)).render(spp=None, time=0.5, seed=0)
    assert image.out_of_time and image.spp >= 1
    assert np.all(np.isfinite(np.asarray(image)))


def test_keyboard_interrupt_during_preparation_stops_it_and_has_no_image():
    # 10^7 photons take seconds to trace; Ctrl-C stops the tracing at its next chunk
    # (core/render_control.h) before any pass, so there is no image to keep.
    scene = candela.Scene(lit_box_document(size=32))
    sent = []

    def interrupt():
        time.sleep(0.3)
        sent.append(time.monotonic())
        _thread.interrupt_main()

    timer = threading.Thread(target=interrupt)
    timer.start()
    with pytest.raises(candela.RenderInterrupted, match="before any pass") as caught:
        scene.render(integrator="photon", spp=4, settings={"photon": {"count": 10000000}})
    stopped = time.monotonic()
    timer.join()
    assert stopped - sent[0] < 1.0
    assert caught.value.image is None
