#!/usr/bin/env python3
"""Writes sky.hdr: a 512x256 equirectangular (latitude-longitude) sky in candela's convention
(docs/SCENE_FORMAT.md: +y up, row 0 straight up, the centre column looks along -z) as an
uncompressed Radiance RGBE file. A blue gradient sky, a warm horizon, a dim brown ground and a
small sun of high radiance 35 degrees above the horizon, so that importance sampling matters.
Usage: python3 make_sky.py [out.hdr]"""
import math
import sys

W, H = 512, 256
SUN_ELEV, SUN_AZIM = math.radians(35.0), math.radians(-40.0)
SUN = (math.cos(SUN_ELEV) * math.sin(SUN_AZIM), math.sin(SUN_ELEV),
       -math.cos(SUN_ELEV) * math.cos(SUN_AZIM))
SUN_COS = math.cos(math.radians(3.0))  # angular radius 3 degrees


def radiance(d):
    y = d[1]
    if y < 0.0:  # ground
        return (0.08, 0.06, 0.045)
    t = 1.0 - y
    sky = (0.25 + 0.55 * t ** 3, 0.45 + 0.4 * t ** 3, 1.0 - 0.3 * t ** 2)
    c = sum(a * b for a, b in zip(d, SUN))
    glow = 0.6 * max(c, 0.0) ** 64
    if c >= SUN_COS:
        return (500.0, 450.0, 375.0)
    return tuple(0.8 * s + glow * w for s, w in zip(sky, (1.0, 0.8, 0.5)))


def rgbe(c):
    m = max(c)
    if m < 1e-32:
        return bytes((0, 0, 0, 0))
    e = math.frexp(m)[1]
    s = 256.0 / 2.0 ** e
    return bytes((min(255, int(c[0] * s)), min(255, int(c[1] * s)), min(255, int(c[2] * s)), e + 128))


def main():
    out = sys.argv[1] if len(sys.argv) > 1 else "sky.hdr"
    rows = []
    for j in range(H):
        theta = (j + 0.5) / H * math.pi
        row = bytearray()
        for i in range(W):
            phi = ((i + 0.5) / W - 0.5) * 2.0 * math.pi  # u = 0.5 + atan2(d.x, -d.z) / (2 pi)
            d = (math.sin(theta) * math.sin(phi), math.cos(theta), -math.sin(theta) * math.cos(phi))
            row += rgbe(radiance(d))
        rows.append(bytes(row))
    with open(out, "wb") as f:
        f.write(b"#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n")
        f.write(f"-Y {H} +X {W}\n".encode())
        for r in rows:
            f.write(r)


if __name__ == "__main__":
    main()
