"""Fixtures of the candela module's pytest suites (docs/PYTHON.md, "Tests").

ctest runs each test_*.py with PYTHONPATH=build/python, CANDELA_BIN (the CLI) and
CANDELA_SOURCE_DIR set (python/CMakeLists.txt)."""
import os
import pathlib

import pytest

import candela

SOURCE_DIR = pathlib.Path(os.environ.get("CANDELA_SOURCE_DIR",
                                         pathlib.Path(__file__).resolve().parents[2]))
CANDELA_BIN = os.environ.get("CANDELA_BIN", str(SOURCE_DIR / "build" / "candela"))

# An orthographic camera looking down -z at a sphere in front of a quad: with spp 1, `local`
# shoots one ray through each pixel centre (docs/SCENE_FORMAT.md, "Pixel mapping"), so which
# pixels see the sphere follows from the formula (sphere_mask).
WIDTH, HEIGHT, VIEW_HEIGHT = 40, 30, 2.0
CENTRE, RADIUS = (0.31, -0.17), 0.53


def two_material_document():
    return {
        "camera": {"type": "orthographic", "position": [0, 0, 5], "look_at": [0, 0, 0],
                   "up": [0, 1, 0], "height": VIEW_HEIGHT, "resolution": [WIDTH, HEIGHT]},
        "render": {"integrator": "local", "spp": 1},
        "ambient": [0.1, 0.1, 0.1],
        "materials": {
            "red": {"type": "diffuse", "albedo": [0.7, 0.1, 0.1]},
            "grey": {"type": "diffuse", "albedo": [0.5, 0.5, 0.5]},
        },
        "lights": [{"type": "point", "position": [2, 3, 6], "intensity": [30, 30, 30]}],
        "shapes": [
            {"type": "sphere", "center": [CENTRE[0], CENTRE[1], 0], "radius": RADIUS,
             "material": "red"},
            {"type": "quad", "vertices": [[-4, -4, -1], [4, -4, -1], [4, 4, -1], [-4, 4, -1]],
             "material": "grey"},
        ],
    }


def sphere_mask():
    """(inside, ambiguous): pixels whose centre ray hits the sphere, and those within 1e-6 of
    its silhouette (left out of exact comparisons)."""
    import numpy as np
    half_h = VIEW_HEIGHT / 2
    half_w = half_h * WIDTH / HEIGHT
    px = (np.arange(WIDTH) + 0.5) / WIDTH * 2 - 1
    py = 1 - (np.arange(HEIGHT) + 0.5) / HEIGHT * 2
    x, y = np.meshgrid(px * half_w, py * half_h)
    d2 = (x - CENTRE[0]) ** 2 + (y - CENTRE[1]) ** 2
    return d2 < RADIUS ** 2, np.abs(d2 - RADIUS ** 2) < 1e-6


# A diffuse box lit by an area light: enough work for `path` to take a while at many spp.
def lit_box_document(size=64):
    return {
        "camera": {"position": [0, 1, 3.5], "look_at": [0, 1, 0], "fov": 50,
                   "resolution": [size, size]},
        "render": {"integrator": "path", "spp": 4},
        "materials": {
            "white": {"type": "diffuse", "albedo": [0.7, 0.7, 0.7]},
            "green": {"type": "diffuse", "albedo": [0.1, 0.6, 0.1]},
            "lamp": {"type": "diffuse", "albedo": [0, 0, 0], "emission": [8, 8, 8]},
        },
        "shapes": [
            {"type": "quad", "vertices": [[-1, 0, -1], [-1, 0, 1], [1, 0, 1], [1, 0, -1]],
             "material": "white"},
            {"type": "quad", "vertices": [[-1, 2, -1], [1, 2, -1], [1, 2, 1], [-1, 2, 1]],
             "material": "white"},
            {"type": "quad", "vertices": [[-1, 0, -1], [1, 0, -1], [1, 2, -1], [-1, 2, -1]],
             "material": "green"},
            {"type": "quad", "vertices": [[-0.3, 1.99, -0.3], [0.3, 1.99, -0.3],
                                          [0.3, 1.99, 0.3], [-0.3, 1.99, 0.3]],
             "material": "lamp"},
            {"type": "sphere", "center": [0.3, 0.4, 0.1], "radius": 0.4, "material": "white"},
        ],
    }


@pytest.fixture
def two_materials():
    return candela.Scene(two_material_document())


@pytest.fixture
def lit_box():
    return candela.Scene(lit_box_document())
