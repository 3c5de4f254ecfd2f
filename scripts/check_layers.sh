#!/usr/bin/env bash
# The layer check (docs/ARCHITECTURE.md, "Layers"): reads every #include "candela/..." in
# src/candela and fails when a folder includes a folder of a higher layer, or another folder of
# its own layer that is not listed as an exception. apps/, tests/ and bench/ may include anything.
# Usage: scripts/check_layers.sh [SOURCE_ROOT]   (default: the repository this script is in)
set -euo pipefail
root=${1:-$(cd "$(dirname "$0")/.." && pwd)}
exec python3 - "$root" <<'PY'
import os, re, sys

# Lowest first. A folder may include its own files and those of any lower layer. gl/viewer is
# a folder of its own (the interactive viewer, library candela_viewer, linked only by the CLI).
LAYERS = [
    ["core"],                                 # math, colour, RNG, sampling, threads, errors, log
    ["image"],                                # Image and image files
    ["scene"],                                # the Scene (plain data) and its loader
    ["geometry", "film", "lpe", "materials"],  # rays and Embree; the film; LPE; BSDFs, textures
    ["camera", "lights", "media"],            # camera rays; lights and light sampling; media
    ["render"],                               # the render loop, checkpoints (and the kernel)
    ["photon", "radiosity"],                  # photon maps; radiosity meshes, form factors
    ["integrators"],                          # the integrators and their settings schemas
    ["gl"],                                   # real OpenGL and the `gl` integrator
    ["job"],                                  # registry, settings check, render job, compare
    ["gl/viewer"],                            # the interactive viewer
]
# (including folder, included folder): why a folder may include another of its own layer, e.g.
#   ("photon", "radiosity"): "the reason, in one line",
EXCEPTIONS = {
}

def component(path):
    """The folder of src/candela/<path> (or of candela/<path> in an include) for the check."""
    parts = path.split("/")
    if len(parts) >= 2 and parts[0] == "gl" and parts[1] == "viewer":
        return "gl/viewer"
    return parts[0]

level = {folder: i for i, layer in enumerate(LAYERS) for folder in layer}
def describe(folder):
    return f"{folder} (layer {level[folder]}: {', '.join(LAYERS[level[folder]])})"

root = sys.argv[1]
src = os.path.join(root, "src", "candela")
include = re.compile(r'^\s*#\s*include\s*"candela/([^"]+)"')
errors = []
for directory, _, files in sorted(os.walk(src)):
    for name in sorted(files):
        if not name.endswith((".h", ".hpp", ".cpp", ".cc", ".inl")):
            continue
        path = os.path.join(directory, name)
        rel = os.path.relpath(path, src)
        if "/" not in rel:
            continue  # nothing lives at the top of src/candela but CMakeLists.txt
        source = component(rel)
        with open(path, encoding="utf-8", errors="replace") as f:
            for number, line in enumerate(f, 1):
                m = include.match(line)
                if not m:
                    continue
                target = component(m.group(1))
                where = f"src/candela/{rel}:{number}"
                for folder in (source, target):
                    if folder not in level:
                        errors.append(f"{where}: folder '{folder}' is in no layer; add it to "
                                      f"LAYERS in scripts/check_layers.sh and to "
                                      f"docs/ARCHITECTURE.md")
                if source not in level or target not in level or source == target:
                    continue
                if level[target] > level[source]:
                    errors.append(f"{where}: {source}/ includes {m.group(1)}, a higher layer: "
                                  f"{describe(source)} may include only lower layers, not "
                                  f"{describe(target)}")
                elif level[target] == level[source] and (source, target) not in EXCEPTIONS:
                    errors.append(f"{where}: {source}/ includes {m.group(1)}, a folder of its own "
                                  f"layer {level[source]} ({', '.join(LAYERS[level[source]])}); "
                                  f"folders of one layer may not include each other unless "
                                  f"scripts/check_layers.sh lists the exception with its reason")

order = " < ".join(", ".join(layer) for layer in LAYERS)
if errors:
    print("\n".join(errors))
    print(f"check_layers: {len(errors)} include(s) against the layers; allowed direction, lowest "
          f"first: {order} (docs/ARCHITECTURE.md)")
    sys.exit(1)
print(f"check_layers: ok ({order})")
PY
