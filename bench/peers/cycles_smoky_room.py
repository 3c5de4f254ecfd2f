"""Renders a candela scene (the subset scenes/smoky_room.json uses) with Blender Cycles on the CPU.

    blender -b --factory-startup --python bench/peers/cycles_smoky_room.py -- \
        [--scene scenes/smoky_room.json] [--out /tmp/cycles.exr] [--threads 2] [--spp N]

It reads the candela JSON itself, so the geometry, camera, light, materials and medium are the
same by construction. Supported: perspective camera (fov = full vertical angle: sensor fit
VERTICAL), quad / sphere / mesh shapes (transform: scale, rotate [axis, degrees], translate:
p' = T R S p), `diffuse` materials (Cycles' Diffuse BSDF, roughness 0 = Lambert), point and spot
lights with the default inverse-square attenuation, and a top-level homogeneous `medium` as the
world volume. Anything else is an error, so that the two renders cannot silently differ.

Unit conventions (candela docs/SCENE_FORMAT.md vs Cycles 3.4):
- A point or spot light's intensity I (W/sr) is Cycles' power P = 4 pi I (Cycles: I = P / (4 pi),
  the same for a spot, whose cone only cuts the point light). Radius 0 (a true point light).
  candela's spot `cutoff` (half angle) is spot_size = 2 cutoff, spot_blend = 0 (a hard edge);
  only exponent 0 has a Cycles equivalent.
- Volume Scatter: sigma_s = color * density; Volume Absorption: sigma_a = (1 - color) * density
  (Cycles svm closure / node_volume_absorption); anisotropy = Henyey-Greenstein g.
- The view transform is Standard and the EXR is linear scene-referred float (no Filmic).
- samples = spp, no adaptive sampling, no denoising, no clamping, no light threshold, no
  caustic blur or filter glossy; all bounce limits = render.max_depth (candela counts scattering
  events along a path the same way: max_depth = the most bounces).
- Pixel filter: box of 1 pixel (candela's film is a box filter over the pixel).
Prints one line: "cycles: render S s, mean R G B (luminance-free channel means)".
"""
import argparse
import json
import math
import os
import sys
import time

import bpy
import numpy as np
from mathutils import Matrix, Vector


def parse_args():
    argv = sys.argv[sys.argv.index("--") + 1:] if "--" in sys.argv else []
    here = os.path.dirname(os.path.abspath(__file__))
    p = argparse.ArgumentParser()
    p.add_argument("--scene", default=os.path.join(here, "..", "..", "scenes", "smoky_room.json"))
    p.add_argument("--out", default="/tmp/cycles_smoky_room.exr")
    p.add_argument("--threads", type=int, default=2)
    p.add_argument("--spp", type=int, default=0, help="0: the scene's render.spp")
    p.add_argument("--resolution", type=int, nargs=2, default=None)
    return p.parse_args(argv)


def fail(what):
    raise SystemExit(f"cycles_smoky_room.py: {what}")


def rgb(v):
    return [float(v)] * 3 if isinstance(v, (int, float)) else [float(x) for x in v]


def transform_matrix(t):
    if not t:
        return Matrix.Identity(4)
    for key in t:
        if key not in ("scale", "rotate", "translate"):
            fail(f"transform key {key!r} is not supported")
    s = rgb(t.get("scale", 1.0))
    S = Matrix.Diagonal((s[0], s[1], s[2], 1.0))
    R = Matrix.Identity(4)
    if "rotate" in t:
        ax, ay, az, deg = t["rotate"]
        R = Matrix.Rotation(math.radians(deg), 4, Vector((ax, ay, az)).normalized())
    T = Matrix.Translation(Vector(t.get("translate", (0.0, 0.0, 0.0))))
    return T @ R @ S


def add_mesh(name, verts, faces, material, matrix=None, smooth=False):
    mesh = bpy.data.meshes.new(name)
    mesh.from_pydata([tuple(v) for v in verts], [], [tuple(f) for f in faces])
    mesh.update()
    if smooth:
        for poly in mesh.polygons:
            poly.use_smooth = True
    obj = bpy.data.objects.new(name, mesh)
    if matrix is not None:
        obj.matrix_world = matrix
    obj.data.materials.append(material)
    bpy.context.scene.collection.objects.link(obj)
    return obj


def diffuse_material(name, m):
    if m.get("type") != "diffuse" or any(k not in ("type", "albedo") for k in m):
        fail(f"material {name!r}: only diffuse with albedo is supported")
    mat = bpy.data.materials.new(name)
    mat.use_nodes = True
    nodes = mat.node_tree.nodes
    nodes.clear()
    bsdf = nodes.new("ShaderNodeBsdfDiffuse")
    bsdf.inputs["Color"].default_value = (*rgb(m.get("albedo", 0.8)), 1.0)
    bsdf.inputs["Roughness"].default_value = 0.0
    out = nodes.new("ShaderNodeOutputMaterial")
    mat.node_tree.links.new(bsdf.outputs["BSDF"], out.inputs["Surface"])
    return mat


def world_volume(world, medium):
    if medium.get("type") != "homogeneous":
        fail("only a homogeneous top-level medium is supported")
    sigma_s, sigma_a = rgb(medium.get("sigma_s", 0.0)), rgb(medium.get("sigma_a", 0.0))
    g = float(medium.get("g", 0.0))
    nodes, links = world.node_tree.nodes, world.node_tree.links
    out = next(n for n in nodes if n.type == "OUTPUT_WORLD")
    bg = next(n for n in nodes if n.type == "BACKGROUND")
    bg.inputs["Strength"].default_value = 0.0  # rays that leave see black, as in candela
    scatter = nodes.new("ShaderNodeVolumeScatter")
    ds = max(sigma_s)
    scatter.inputs["Density"].default_value = ds
    scatter.inputs["Color"].default_value = (*[c / ds if ds > 0 else 0 for c in sigma_s], 1.0)
    scatter.inputs["Anisotropy"].default_value = g
    absorb = nodes.new("ShaderNodeVolumeAbsorption")
    da = max(sigma_a)
    absorb.inputs["Density"].default_value = da
    absorb.inputs["Color"].default_value = (*[1 - c / da if da > 0 else 1 for c in sigma_a], 1.0)
    add = nodes.new("ShaderNodeAddShader")
    links.new(scatter.outputs[0], add.inputs[0])
    links.new(absorb.outputs[0], add.inputs[1])
    links.new(add.outputs[0], out.inputs["Volume"])
    world.cycles.homogeneous_volume = True
    world.cycles.volume_sampling = "MULTIPLE_IMPORTANCE"


def add_light(i, l):
    kind = l["type"]
    if kind not in ("point", "spot"):
        fail(f"light {i}: type {kind!r} is not supported")
    if l.get("attenuation", [0, 0, 1]) != [0, 0, 1]:
        fail(f"light {i}: only the inverse-square attenuation is supported")
    inten = rgb(l.get("intensity", 1.0))
    peak = max(inten)
    light = bpy.data.lights.new(f"light{i}", type="SPOT" if kind == "spot" else "POINT")
    light.energy = 4.0 * math.pi * peak  # Cycles: I = P / (4 pi) W/sr
    light.color = [c / peak if peak > 0 else 0 for c in inten]
    light.shadow_soft_size = 0.0
    light.cycles.max_bounces = 1024
    light.cycles.use_multiple_importance_sampling = True
    obj = bpy.data.objects.new(f"light{i}", light)
    pos = Vector(l["position"])
    if kind == "spot":
        if float(l.get("exponent", 0.0)) != 0.0:
            fail(f"light {i}: a spot exponent has no Cycles equivalent; use 0")
        cutoff = float(l.get("cutoff", 180.0))
        light.spot_size = math.radians(min(2 * cutoff, 180.0))
        light.spot_blend = 0.0
        d = Vector(l["direction"]).normalized()
        # The spot shines along its local -Z.
        rot = (-d).to_track_quat("Z", "Y").to_matrix().to_4x4()
        obj.matrix_world = Matrix.Translation(pos) @ rot
    else:
        obj.matrix_world = Matrix.Translation(pos)
    bpy.context.scene.collection.objects.link(obj)


def add_camera(c, scene, resolution):
    if c.get("type", "perspective") != "perspective" or c.get("lens_radius", 0) != 0:
        fail("only a pinhole perspective camera is supported")
    cam = bpy.data.cameras.new("camera")
    cam.sensor_fit = "VERTICAL"
    cam.lens_unit = "FOV"
    cam.angle_y = math.radians(float(c.get("fov", 40)))
    cam.clip_start = 1e-3
    cam.clip_end = 1e4
    obj = bpy.data.objects.new("camera", cam)
    eye, at = Vector(c["position"]), Vector(c["look_at"])
    up = Vector(c.get("up", (0, 1, 0)))
    f = (at - eye).normalized()
    r = f.cross(up).normalized()
    u = r.cross(f)
    m = Matrix.Identity(4)
    for row in range(3):
        m[row][0], m[row][1], m[row][2], m[row][3] = r[row], u[row], -f[row], eye[row]
    obj.matrix_world = m
    scene.collection.objects.link(obj)
    scene.camera = obj
    res = resolution or c.get("resolution", [512, 512])
    scene.render.resolution_x, scene.render.resolution_y = int(res[0]), int(res[1])
    scene.render.resolution_percentage = 100
    scene.render.pixel_aspect_x = scene.render.pixel_aspect_y = 1.0


def main():
    args = parse_args()
    with open(args.scene) as fh:
        s = json.load(fh)
    bpy.ops.wm.read_factory_settings(use_empty=True)
    scene = bpy.context.scene
    world = bpy.data.worlds.new("world")
    world.use_nodes = True
    scene.world = world
    if "medium" in s:
        world_volume(world, s["media"][s["medium"]])
    else:
        next(n for n in world.node_tree.nodes if n.type == "BACKGROUND").inputs[
            "Strength"].default_value = 0.0

    mats = {name: diffuse_material(name, m) for name, m in s.get("materials", {}).items()}
    for i, l in enumerate(s.get("lights", [])):
        add_light(i, l)
    for i, sh in enumerate(s.get("shapes", [])):
        kind, mat = sh["type"], mats[sh["material"]]
        if "interior" in sh or "exterior" in sh:
            fail(f"shape {i}: interior/exterior media are not supported here")
        if kind == "quad":
            add_mesh(f"quad{i}", sh["vertices"], [[0, 1, 2, 3]], mat, transform_matrix(sh.get("transform")))
        elif kind == "mesh":
            add_mesh(f"mesh{i}", sh["positions"], sh["indices"], mat, transform_matrix(sh.get("transform")))
        elif kind == "sphere":
            # A finely tessellated, smooth-shaded sphere (Cycles has no analytic sphere).
            bpy.ops.mesh.primitive_uv_sphere_add(segments=256, ring_count=128,
                                                 radius=float(sh["radius"]),
                                                 location=tuple(sh["center"]))
            obj = bpy.context.active_object
            bpy.ops.object.shade_smooth()
            obj.data.materials.append(mat)
            if sh.get("transform"):
                obj.matrix_world = transform_matrix(sh["transform"]) @ obj.matrix_world
        else:
            fail(f"shape {i}: type {kind!r} is not supported")

    add_camera(s["camera"], scene, args.resolution)
    r = s.get("render", {})
    spp = args.spp or int(r.get("spp", 16))
    depth = int(r.get("max_depth", 8))
    scene.render.engine = "CYCLES"
    cy = scene.cycles
    cy.device = "CPU"
    cy.samples = spp
    cy.use_adaptive_sampling = False
    cy.use_denoising = False
    cy.seed = 0
    cy.max_bounces = depth
    cy.diffuse_bounces = cy.glossy_bounces = cy.transmission_bounces = depth
    cy.volume_bounces = depth
    cy.transparent_max_bounces = depth
    cy.sample_clamp_direct = cy.sample_clamp_indirect = 0.0
    cy.light_sampling_threshold = 0.0
    cy.blur_glossy = 0.0
    cy.caustics_reflective = cy.caustics_refractive = True
    cy.pixel_filter_type = "BOX"
    cy.filter_width = 1.0
    scene.render.film_transparent = False
    scene.render.threads_mode = "FIXED"
    scene.render.threads = args.threads
    scene.view_settings.view_transform = "Standard"
    scene.view_settings.look = "None"
    scene.view_settings.exposure = 0.0
    scene.view_settings.gamma = 1.0
    scene.render.image_settings.file_format = "OPEN_EXR"
    scene.render.image_settings.color_depth = "32"
    scene.render.image_settings.exr_codec = "ZIP"
    scene.render.filepath = args.out
    scene.render.use_persistent_data = False

    t0 = time.time()
    bpy.ops.render.render(write_still=True)
    seconds = time.time() - t0
    img = bpy.data.images.load(args.out)
    px = np.array(img.pixels[:], dtype=np.float64).reshape(-1, 4)
    mean = px[:, :3].mean(axis=0)
    print(f"cycles: render {seconds:.2f} s, {scene.render.resolution_x}x{scene.render.resolution_y}"
          f" {spp} spp, {args.threads} threads, mean {mean[0]:.6f} {mean[1]:.6f} {mean[2]:.6f}"
          f" -> {args.out}")


main()
