#!/usr/bin/env python3
"""A notebook-style tour of candela's Python module (docs/PYTHON.md): load the Cornell box, make
its lamp warmer, render it with two integrators, look at both and at their difference.

Run from the repository root after scripts/setup.sh:
    PYTHONPATH=build/python python3 examples/python/edit_light.py [-o edit_light.png]
Each "# %%" cell can be pasted into Jupyter as it is.
"""
# %% Load a scene: any file the CLI reads (candela JSON, pbrt-v4, Mitsuba 3, Tungsten).
import argparse
import sys

import numpy as np

import candela

parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
parser.add_argument("-o", "--output", default="edit_light.png", help="the figure (PNG)")
parser.add_argument("--size", type=int, default=128, help="image width and height")
parser.add_argument("--spp", type=int, default=64, help="samples per pixel")
args = parser.parse_args()

scene = candela.load("scenes/cornell_box.json")
print(scene, "integrators:", ", ".join(i["name"] for i in candela.integrators()))

# %% Edit the document like a dict. The lamp is the material with an emission.
lamp = next(name for name, m in scene["materials"].items() if "emission" in m)
old = scene["materials"][lamp]["emission"]
scene["materials"][lamp]["emission"] = [1.3 * old[0], 1.0 * old[1], 0.6 * old[2]]
print(f"lamp '{lamp}': emission {old} -> {scene['materials'][lamp]['emission']}")

# %% Render with two integrators; numpy sees each image without a copy.
size = (args.size, args.size)
report = candela.compare(scene, ["path", "radiosity"], spp=args.spp, seed=1, resolution=size)
for name, image in report["images"].items():
    seconds = image.prepare_time + image.render_time
    print(f"{name:>10}: mean {np.round(image.mean, 4)}, {seconds:.2f} s (prepare + render)")
pair = report["pairs"][0]
print("relative difference of the means:", np.round(pair["relative_difference"], 4),
      "agree" if pair["agree"] else f"{pair['blocks_outside']} of {pair['blocks']} blocks differ")

# %% Look: both images (tone-mapped for display) and the false-colour difference.
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt


def display(image):  # linear radiance -> sRGB, as candela writes PNGs
    x = np.clip(np.asarray(image), 0, 1)
    return np.where(x <= 0.0031308, 12.92 * x, 1.055 * x ** (1 / 2.4) - 0.055)


fig, axes = plt.subplots(1, 3, figsize=(10, 3.6), dpi=110)
for ax, (name, image) in zip(axes, report["images"].items()):
    ax.imshow(display(image))
    ax.set_title(f"{name}: {image.prepare_time + image.render_time:.2f} s")
axes[2].imshow(pair["difference"])
axes[2].set_title("path − radiosity (red: path brighter)")
for ax in axes:
    ax.axis("off")
fig.tight_layout()
fig.savefig(args.output)
print("wrote", args.output)
sys.exit(0)
