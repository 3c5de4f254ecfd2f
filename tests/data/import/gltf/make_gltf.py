#!/usr/bin/env python3
"""Writes the glTF 2.0 test files of tests/unit/gltf_importer_test.cpp (run from this folder; the
output is committed): scene.gltf (data URI buffer) and scene.glb (the same content, binary),
textured.gltf with textured.bin and checker.png beside it, and bad files."""
import base64, json, math, struct, zlib


class Buffer:
    def __init__(self):
        self.data, self.views, self.accessors = b"", [], []

    def add(self, fmt, values, ctype, atype, count, target=None, normalized=False):
        while len(self.data) % 4:
            self.data += b"\0"
        raw = struct.pack("<" + fmt * len(values), *values)
        view = {"buffer": 0, "byteOffset": len(self.data), "byteLength": len(raw)}
        if target:
            view["target"] = target
        self.views.append(view)
        self.data += raw
        acc = {"bufferView": len(self.views) - 1, "componentType": ctype, "count": count,
               "type": atype}
        if normalized:
            acc["normalized"] = True
        self.accessors.append(acc)
        return len(self.accessors) - 1


def flat(rows):
    return [x for r in rows for x in r]


def scene_content():
    b = Buffer()
    tri = b.add("f", flat([(0, 0, 0), (1, 0, 0), (0, 1, 0)]), 5126, "VEC3", 3, 34962)
    tri_i = b.add("B", [0, 1, 2], 5121, "SCALAR", 3, 34963)  # unsigned byte indices
    quad = b.add("f", flat([(0, 0, 0), (1, 0, 0), (1, 1, 0), (0, 1, 0)]), 5126, "VEC3", 4, 34962)
    quad_n = b.add("f", flat([(0, 0, 2)] * 4), 5126, "VEC3", 4, 34962)  # not unit: normalized
    quad_uv = b.add("H", [0, 65535, 65535, 65535, 65535, 0, 0, 0], 5123, "VEC2", 4, 34962,
                    normalized=True)  # normalized unsigned short uvs
    quad_i = b.add("H", [0, 1, 2, 0, 2, 3], 5123, "SCALAR", 6, 34963)  # unsigned short
    strip_i = b.add("I", [0, 1, 3, 2], 5125, "SCALAR", 4, 34963)  # unsigned int, a strip
    s = math.sqrt(0.5)
    doc = {
        "asset": {"version": "2.0", "generator": "candela make_gltf.py"},
        "scene": 0,
        "scenes": [{"nodes": [0, 3, 4, 5, 6]}],
        "extensionsUsed": ["KHR_lights_punctual", "KHR_materials_emissive_strength",
                           "KHR_materials_transmission", "KHR_materials_ior"],
        "nodes": [
            # 0: translate (1, 2, 3); children 1 and 2
            {"name": "root", "translation": [1, 2, 3], "children": [1, 2]},
            # 1: rotate 90 degrees about +Z, scale 2: the triangle
            {"name": "turned", "rotation": [0, 0, s, s], "scale": [2, 2, 2], "mesh": 0},
            # 2: a matrix (column-major) that mirrors x and moves by (0, 0, -1): the quads
            {"name": "mirrored", "matrix": [-1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, -1, 1],
             "mesh": 1},
            # 3: camera at (0, 1, 10), turned 90 degrees about +Y: looks along -X
            {"name": "eye", "translation": [0, 1, 10], "rotation": [0, s, 0, s], "camera": 0},
            # 4, 5, 6: lights
            {"translation": [0, 4, 0], "extensions": {"KHR_lights_punctual": {"light": 0}}},
            {"translation": [1, 5, 0], "rotation": [-s, 0, 0, s],  # -Z turned to -Y
             "extensions": {"KHR_lights_punctual": {"light": 1}}},
            {"rotation": [-s, 0, 0, s], "extensions": {"KHR_lights_punctual": {"light": 2}}},
        ],
        "cameras": [{"type": "perspective",
                     "perspective": {"yfov": 0.5, "aspectRatio": 1.5, "znear": 0.1}}],
        "extensions": {"KHR_lights_punctual": {"lights": [
            {"type": "point", "color": [1, 0.5, 0.25], "intensity": 8},
            {"type": "spot", "intensity": 2, "range": 10,
             "spot": {"innerConeAngle": 0.2, "outerConeAngle": 0.6}},
            {"type": "directional", "color": [0.5, 0.5, 1], "intensity": 3},
        ]}},
        "meshes": [
            {"primitives": [{"attributes": {"POSITION": tri}, "indices": tri_i, "material": 0}]},
            {"primitives": [
                {"attributes": {"POSITION": quad, "NORMAL": quad_n, "TEXCOORD_0": quad_uv},
                 "indices": quad_i, "material": 1},
                {"attributes": {"POSITION": quad}, "indices": strip_i, "mode": 5},
                {"attributes": {"POSITION": quad}, "material": 2, "mode": 1},  # lines: left out
            ]},
        ],
        "materials": [
            {"name": "red", "doubleSided": True,
             "pbrMetallicRoughness": {"baseColorFactor": [0.8, 0.2, 0.1, 1],
                                      "roughnessFactor": 0.3, "metallicFactor": 0.1},
             "emissiveFactor": [1, 0.5, 0.25],
             "extensions": {"KHR_materials_emissive_strength": {"emissiveStrength": 4}}},
            {"name": "glass",
             "pbrMetallicRoughness": {"baseColorFactor": [0.9, 1, 0.9, 1], "roughnessFactor": 0},
             "extensions": {"KHR_materials_transmission": {"transmissionFactor": 1},
                            "KHR_materials_ior": {"ior": 1.33}}},
            {"alphaMode": "BLEND"},
        ],
        "accessors": b.accessors,
        "bufferViews": b.views,
    }
    return doc, b.data


def write_json(name, doc):
    with open(name, "w") as f:
        json.dump(doc, f, indent=1)
        f.write("\n")


doc, data = scene_content()
gltf = dict(doc)
gltf["buffers"] = [{"byteLength": len(data), "uri": "data:application/octet-stream;base64," +
                    base64.b64encode(data).decode()}]
write_json("scene.gltf", gltf)

# GLB (specification section 4.4): header, JSON chunk (padded with spaces), BIN chunk.
glb_doc = dict(doc)
glb_doc["buffers"] = [{"byteLength": len(data)}]
js = json.dumps(glb_doc).encode()
js += b" " * (-len(js) % 4)
bin_chunk = data + b"\0" * (-len(data) % 4)
body = struct.pack("<II", len(js), 0x4E4F534A) + js + struct.pack("<II", len(bin_chunk), 0x004E4942) + bin_chunk
with open("scene.glb", "wb") as f:
    f.write(struct.pack("<III", 0x46546C67, 2, 12 + len(body)) + body)


# A 2 x 2 RGB PNG: codes (255, 0, 0) (0, 255, 0) / (0, 0, 255) (128, 128, 128), top row first.
def png(width, height, rows):
    def chunk(kind, payload):
        return (struct.pack(">I", len(payload)) + kind + payload +
                struct.pack(">I", zlib.crc32(kind + payload) & 0xffffffff))
    raw = b"".join(b"\0" + bytes(r) for r in rows)
    return (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", width, height, 8, 2, 0, 0, 0)) +
            chunk(b"IDAT", zlib.compress(raw)) + chunk(b"IEND", b""))


with open("checker.png", "wb") as f:
    f.write(png(2, 2, [[255, 0, 0, 0, 255, 0], [0, 0, 255, 128, 128, 128]]))

t = Buffer()
pos = t.add("f", flat([(0, 0, 0), (1, 0, 0), (1, 1, 0), (0, 1, 0)]), 5126, "VEC3", 4, 34962)
uv = t.add("f", flat([(0, 1), (1, 1), (1, 0), (0, 0)]), 5126, "VEC2", 4, 34962)
idx = t.add("H", [0, 1, 2, 0, 2, 3], 5123, "SCALAR", 6, 34963)
with open("textured.bin", "wb") as f:
    f.write(t.data)
write_json("textured.gltf", {
    "asset": {"version": "2.0"},
    "scenes": [{"nodes": [0]}],
    "nodes": [{"mesh": 0}],
    "meshes": [{"primitives": [{"attributes": {"POSITION": pos, "TEXCOORD_0": uv},
                                "indices": idx, "material": 0}]}],
    "materials": [{"name": "checker", "pbrMetallicRoughness": {
        "baseColorFactor": [0.5, 1, 1, 1], "baseColorTexture": {"index": 0},
        "metallicFactor": 0}}],
    "textures": [{"source": 0}],
    "images": [{"uri": "checker.png"}],
    "buffers": [{"uri": "textured.bin", "byteLength": len(t.data)}],
    "accessors": t.accessors, "bufferViews": t.views,
})

# Bad files.
with open("not_json.gltf", "w") as f:
    f.write('{"asset": {"version": "2.0"}, "nodes": [\n')
bad = json.loads(json.dumps(gltf))
bad["accessors"][1]["count"] = 300  # 300 unsigned bytes from a 3-byte bufferView
write_json("overrun.gltf", bad)
bad = json.loads(json.dumps(gltf))
bad["meshes"][0]["primitives"][0]["indices"] = 6  # the strip's indices: 3 is not a vertex
write_json("bad_index.gltf", bad)
