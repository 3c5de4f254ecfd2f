#!/usr/bin/env python3
"""Writes cornell-box.xml: Benedikt Bitterli's Cornell box (CC0) as a Mitsuba 3 scene.

The geometry comes from ../shared/verify/cornell/cornell_geometry.json (parsed from Bitterli's
pbrt-v4 export); each wall becomes a Mitsuba `rectangle` and each box a `cube`, with the
to_world matrix that maps the built-in shape onto the mesh, as Bitterli's own Mitsuba exports
write them. Run from this folder: /usr/bin/python3 make_cornell_xml.py
"""
import itertools
import json
import os

HERE = os.path.dirname(os.path.abspath(__file__))
SOURCE = os.path.join(HERE, "../../../../../../shared/verify/cornell/cornell_geometry.json")


def sub(a, b): return [x - y for x, y in zip(a, b)]
def add(a, b): return [x + y for x, y in zip(a, b)]
def mul(a, s): return [x * s for x in a]
def dot(a, b): return sum(x * y for x, y in zip(a, b))
def cross(a, b): return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]
def norm(a): return dot(a, a) ** 0.5


def matrix(cx, cy, cz, t):
    rows = [[cx[i], cy[i], cz[i], t[i]] for i in range(3)] + [[0, 0, 0, 1]]
    return " ".join("%.9g" % v for r in rows for v in r)


def rectangle(v):
    # rectangle.cpp: corners (-1,-1), (1,-1), (1,1) -> v0, v1, v2; its +z is the winding's front.
    a, b, c = v[0], v[1], v[2]
    cx, cy = mul(sub(b, a), 0.5), mul(sub(c, b), 0.5)
    n = cross(cx, cy)
    assert norm(sub(add(a, sub(c, b)), v[3])) < 1e-6, "not a parallelogram"
    return matrix(cx, cy, mul(n, 1 / norm(n)), mul(add(a, c), 0.5))


def cube(v):
    corners = []
    for p in v:
        if all(norm(sub(p, q)) > 1e-6 for q in corners):
            corners.append(p)
    assert len(corners) == 8
    o = corners[0]
    for e in itertools.combinations([sub(p, o) for p in corners[1:]], 3):
        if all(abs(dot(e[i], e[j])) < 1e-6 * norm(e[i]) * norm(e[j]) for i, j in [(0, 1), (0, 2), (1, 2)]):
            break
    e = list(e)
    if dot(cross(e[0], e[1]), e[2]) < 0:
        e[0], e[1] = e[1], e[0]
    centre = add(o, mul(add(add(e[0], e[1]), e[2]), 0.5))
    for p in corners:  # every corner is o + a subset of the edges
        assert any(norm(sub(p, add(o, add(add(mul(e[0], i), mul(e[1], j)), mul(e[2], k))))) < 1e-5
                   for i in (0, 1) for j in (0, 1) for k in (0, 1))
    return matrix(mul(e[0], 0.5), mul(e[1], 0.5), mul(e[2], 0.5), centre)


def main():
    d = json.load(open(SOURCE))["bitterli_cc0_cornell_box"]
    out = ['<?xml version="1.0" encoding="utf-8"?>',
           '<!-- Benedikt Bitterli\'s "Cornell Box" (benedikt-bitterli.me/resources), CC0 1.0: see',
           '     LICENSE.txt. Written by make_cornell_xml.py from cornell_geometry.json. -->',
           '<scene version="3.0.0">',
           '    <integrator type="path"><integer name="max_depth" value="65"/></integrator>',
           '    <sensor type="perspective">',
           '        <float name="fov" value="19.5"/>',
           '        <transform name="to_world"><lookat origin="0, 1, 6.8" target="0, 1, 0" up="0, 1, 0"/></transform>',
           '        <sampler type="independent"><integer name="sample_count" value="64"/></sampler>',
           '        <film type="hdrfilm"><integer name="width" value="1024"/><integer name="height" value="1024"/></film>',
           '    </sensor>']
    for name, m in d["materials"].items():
        if name == "Light":
            continue
        rgb = ", ".join("%g" % c for c in m["albedo_rgb"])
        out += ['    <bsdf type="twosided" id="%s"><bsdf type="diffuse">' % name,
                '        <rgb name="reflectance" value="%s"/></bsdf></bsdf>' % rgb]
    for mesh in d["meshes"]:
        v = mesh["vertices"]
        if len(v) == 4:
            out += ['    <shape type="rectangle">',
                    '        <transform name="to_world"><matrix value="%s"/></transform>' % rectangle(v)]
        else:
            out += ['    <shape type="cube">',
                    '        <transform name="to_world"><matrix value="%s"/></transform>' % cube(v)]
        if mesh["name"] == "Light":
            rgb = ", ".join("%g" % c for c in d["emitter"]["radiance_rgb"])
            out += ['        <bsdf type="diffuse"><rgb name="reflectance" value="0"/></bsdf>',
                    '        <emitter type="area"><rgb name="radiance" value="%s"/></emitter>' % rgb]
        else:
            out += ['        <ref id="%s"/>' % mesh["material"]]
        out += ['    </shape>']
    out += ['</scene>', '']
    open(os.path.join(HERE, "cornell-box.xml"), "w").write("\n".join(out))


main()
