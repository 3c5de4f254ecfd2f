"""Prints the per-channel mean of images (.exr through Blender's loader, .pfm read directly;
Blender 3.4 cannot open candela's EXR files, so candela writes PFM for this comparison):
    blender -b --factory-startup --python bench/peers/exr_mean.py -- A.exr B.pfm ..."""
import sys

import bpy
import numpy as np


def read_pfm(path):
    with open(path, "rb") as f:
        kind = f.readline().strip()
        w, h = map(int, f.readline().split())
        scale = float(f.readline())
        data = np.frombuffer(f.read(), dtype="<f4" if scale < 0 else ">f4")
    return data.reshape(h * w, 3 if kind == b"PF" else 1).astype(np.float64)


for path in sys.argv[sys.argv.index("--") + 1:]:
    if path.endswith(".pfm"):
        px = read_pfm(path)
    else:
        img = bpy.data.images.load(path)
        px = np.array(img.pixels[:], dtype=np.float64).reshape(-1, img.channels)[:, :3]
    m = px.mean(axis=0)
    print(f"mean {m[0]:.6f} {m[1]:.6f} {m[2]:.6f} {path}")
