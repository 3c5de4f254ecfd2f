#!/usr/bin/python3
"""Writes scenes/media/cloud.vdb: a procedural cumulus-like cloud for scenes/cloud.json.

Usage: /usr/bin/python3 scripts/make_cloud.py [OUT.vdb]   (Debian's python3-openvdb, numpy)

The density is a sum of smooth spheres ("puffs", a flat base and a heaped top) eroded by fBm
value noise (Perlin 1985, "An image synthesizer"; fBm as in Ebert et al., "Texturing and
Modeling", ch. 4), in [0, 1]. 96 x 56 x 72 voxels of size 1/32: the cloud spans about
[-1.5, 1.5] x [0, 1.75] x [-1.125, 1.125] in world units. Fixed seed: the file is reproducible.
"""
import sys

import numpy as np
import pyopenvdb as vdb

NX, NY, NZ = 96, 56, 72
VOXEL = 1.0 / 32.0
rng = np.random.default_rng(20261217)


def value_noise(p, period=16):
    """Trilinear value noise with smoothstep weights on an integer lattice (tiled by period)."""
    table = rng.random((period, period, period))
    i = np.floor(p).astype(int)
    f = p - i
    w = f * f * (3.0 - 2.0 * f)
    out = 0.0
    for dx in (0, 1):
        for dy in (0, 1):
            for dz in (0, 1):
                v = table[(i[0] + dx) % period, (i[1] + dy) % period, (i[2] + dz) % period]
                wx = w[0] if dx else 1 - w[0]
                wy = w[1] if dy else 1 - w[1]
                wz = w[2] if dz else 1 - w[2]
                out = out + v * wx * wy * wz
    return out


def fbm(p, octaves=5):
    total, amp, freq, norm = 0.0, 0.5, 1.0, 0.0
    for _ in range(octaves):
        total = total + amp * value_noise(p * freq)
        norm += amp
        amp *= 0.5
        freq *= 2.03
    return total / norm


def main():
    out = sys.argv[1] if len(sys.argv) > 1 else "scenes/media/cloud.vdb"
    # World positions of the voxel centres (index (i, j, k) -> VOXEL * (i, j, k) + origin).
    origin = np.array([-1.5, 0.0, -1.125]) + 0.5 * VOXEL
    i, j, k = np.meshgrid(np.arange(NX), np.arange(NY), np.arange(NZ), indexing="ij")
    x = origin[0] + VOXEL * i
    y = origin[1] + VOXEL * j
    z = origin[2] + VOXEL * k

    # Puffs: (centre, radius). A row of large ones on a flat base, smaller ones on top.
    puffs = [((-0.75, 0.55, 0.0), 0.55), ((0.0, 0.65, 0.1), 0.65), ((0.75, 0.55, -0.05), 0.5),
             ((-0.3, 1.05, -0.1), 0.45), ((0.35, 1.1, 0.15), 0.42), ((0.05, 1.35, 0.0), 0.3),
             ((-1.05, 0.45, 0.3), 0.32), ((1.1, 0.45, 0.25), 0.3), ((0.2, 0.5, -0.6), 0.4),
             ((-0.4, 0.5, 0.6), 0.38)]
    shape = np.zeros_like(x)
    for (cx, cy, cz), r in puffs:
        d = np.sqrt((x - cx) ** 2 + (y - cy) ** 2 + (z - cz) ** 2) / r
        shape = np.maximum(shape, 1.0 - d)  # > 0 inside the sphere, 1 at its centre
    # The flat base: fade out below y = 0.25.
    shape *= np.clip((y - 0.12) / 0.25, 0.0, 1.0)
    noise = fbm(np.stack([x, y, z]) * 3.0 + 7.0)
    density = np.clip(3.0 * (shape - 0.35 * noise) + 0.0, 0.0, 1.0) ** 1.2
    density = density.astype(np.float32)

    grid = vdb.FloatGrid(0.0)
    grid.copyFromArray(density, ijk=(0, 0, 0), tolerance=1e-3)
    grid.transform = vdb.createLinearTransform(voxelSize=VOXEL)
    grid.transform.translate(tuple(origin))
    grid.name = "density"
    grid.gridClass = vdb.GridClass.FOG_VOLUME
    grid.saveFloatAsHalf = True
    vdb.write(out, grids=[grid])
    print(f"{out}: {grid.activeVoxelCount()} active voxels of {NX * NY * NZ}, "
          f"max {density.max():.3f}, mean {density.mean():.4f}")


if __name__ == "__main__":
    main()
