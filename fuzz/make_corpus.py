#!/usr/bin/env python3
"""Writes the seed corpora of fuzz/corpus/<target>/ from the scenes and test data of the repository
(docs/RELIABILITY.md). Run from the repository root; the checkpoint seed needs the built target:
  python3 fuzz/make_corpus.py [BUILD_DIR]   (default build-fuzz)"""
import base64, glob, json, os, re, shutil, struct, subprocess, sys

root = os.getcwd()
build = sys.argv[1] if len(sys.argv) > 1 else "build-fuzz"
out = os.path.join(root, "fuzz", "corpus")


def put(target, name, data):
    os.makedirs(os.path.join(out, target), exist_ok=True)
    mode = "wb" if isinstance(data, bytes) else "w"
    with open(os.path.join(out, target, name), mode) as f:
        f.write(data)


def read(path, mode="r"):
    with open(path, mode) as f:
        return f.read()


for p in sorted(glob.glob("scenes/*.json") + glob.glob("../shared/conformance/*.json") +
                glob.glob("../shared/conformance/next/*.json")):
    # Not the scenes with OpenVDB grids (cloud.json): seconds per execution under ASan.
    if os.path.getsize(p) < 16384 and ".vdb" not in read(p):
        put("scene_json", os.path.basename(p), read(p))
for p in sorted(glob.glob("tests/data/import/pbrt/**/*.pbrt", recursive=True)):
    put("pbrt", os.path.basename(p), read(p))
for p in sorted(glob.glob("tests/data/import/mitsuba/**/*.xml", recursive=True)):
    put("mitsuba", os.path.basename(p), read(p))
for p in sorted(glob.glob("tests/data/import/tungsten/*.json")):
    put("tungsten", os.path.basename(p), read(p))
# OBJ: the OBJ text, a line "#MTL", the MTL text (fuzz/fuzz_obj.cpp).
for p in sorted(glob.glob("tests/data/obj/*.obj")):
    obj = read(p)
    m = re.search(r"^mtllib\s+(\S+)", obj, re.M)
    mtl = ""
    if m and os.path.exists(os.path.join("tests/data/obj", m.group(1))):
        mtl = read(os.path.join("tests/data/obj", m.group(1)))
        obj = obj.replace(m.group(0), "mtllib fuzz.mtl")
    put("obj", os.path.basename(p), obj + "\n#MTL\n" + mtl if mtl else obj)
for p in sorted(glob.glob("tests/data/import/ply/*.ply")):
    put("ply", os.path.basename(p), read(p, "rb"))
# glTF: external buffers and images inlined as data: URIs (the target writes one file).
for p in sorted(glob.glob("tests/data/import/gltf/*.gltf")):
    try:
        doc = json.loads(read(p))
    except ValueError:
        put("gltf", os.path.basename(p), read(p, "rb"))
        continue
    for key, mime in (("buffers", "application/octet-stream"), ("images", "image/png")):
        for item in doc.get(key, []):
            uri = item.get("uri", "")
            f = os.path.join(os.path.dirname(p), uri)
            if uri and not uri.startswith("data:") and os.path.exists(f):
                item["uri"] = "data:%s;base64,%s" % (mime, base64.b64encode(read(f, "rb")).decode())
    put("gltf", os.path.basename(p), json.dumps(doc))
for p in sorted(glob.glob("tests/data/import/gltf/*.glb")):
    put("gltf", os.path.basename(p), read(p, "rb"))
# Images: the small test images, a 2x2 Radiance HDR (flat RGBE) and a 2x1 PFM.
for p in ["tests/data/obj/emission_map.pfm", "tests/data/import/gltf/checker.png"]:
    put("image", os.path.basename(p), read(p, "rb"))
put("image", "tiny.hdr", b"#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y 2 +X 2\n" +
    bytes([128, 64, 32, 129] * 4))
put("image", "tiny.pfm", b"PF\n2 1\n-1.0\n" + struct.pack("<6f", 0.5, 0.25, 1, 2, 0, 0.125))
# Light path expressions (docs/LPE.md).
for i, e in enumerate(["L D? S* E", "L (S|D)* D", "L D* E", "L .* G E", "L [DS]+ E", "E .* L",
                       "L (D|G)+ S? E", "L V+ E", "L [^S]* E", "L D S* D E", "(L D)* E"]):
    put("lpe", "e%02d" % i, e)
# Written by the targets themselves (CANDELA_FUZZ_WRITE_SEED): a valid checkpoint of the
# checkpoint target's scene, a 2x2 EXR.
for name, seed in (("checkpoint", "valid"), ("image", "tiny.exr")):
    os.makedirs(os.path.join(out, name), exist_ok=True)
    env = dict(os.environ, CANDELA_FUZZ_WRITE_SEED=os.path.join(out, name, seed),
               ASAN_OPTIONS="detect_leaks=0")
    subprocess.run([os.path.join(build, "fuzz", "fuzz_" + name)], env=env, check=True)
