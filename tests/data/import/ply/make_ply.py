#!/usr/bin/env python3
"""Writes the PLY test files of tests/unit/ply_reader_test.cpp (run from this folder; the output
is committed). Every value is exactly representable as a float."""
import struct

HEADER_VERTEX = "element vertex {n}\nproperty float x\nproperty float y\nproperty float z\n"
FACE = "element face {n}\nproperty list uchar int vertex_indices\n"

# The cube [-0.5, 0.5]^3, six quads counter-clockwise seen from outside (the render test writes
# the same cube as a candela "mesh" with the fan triangles (0, 1, 2), (0, 2, 3) of each quad).
CUBE_V = [(-0.5, -0.5, -0.5), (0.5, -0.5, -0.5), (0.5, 0.5, -0.5), (-0.5, 0.5, -0.5),
          (-0.5, -0.5, 0.5), (0.5, -0.5, 0.5), (0.5, 0.5, 0.5), (-0.5, 0.5, 0.5)]
CUBE_F = [(0, 3, 2, 1), (4, 5, 6, 7), (0, 1, 5, 4), (3, 7, 6, 2), (0, 4, 7, 3), (1, 2, 6, 5)]


def binary(verts, faces, count_type="B"):
    head = "ply\nformat binary_little_endian 1.0\ncomment candela test file\n"
    head += HEADER_VERTEX.format(n=len(verts)) + FACE.format(n=len(faces)) + "end_header\n"
    body = b"".join(struct.pack("<3f", *v) for v in verts)
    body += b"".join(struct.pack("<" + count_type + "%di" % len(f), len(f), *f) for f in faces)
    return head.encode() + body


def write(name, data):
    with open(name, "wb") as f:
        f.write(data if isinstance(data, bytes) else data.encode())


write("cube.ply", binary(CUBE_V, CUBE_F))

# ascii: normals, uvs as "s t", vertex colours (ignored); a quad, a triangle and a concave
# pentagon (a fan from vertex 0 would leave the polygon: it is ear-clipped).
write("faces_ascii.ply", """ply
format ascii 1.0
comment candela test file: quad, triangle, concave pentagon
element vertex 9
property float x
property float y
property float z
property float nx
property float ny
property float nz
property float s
property float t
property uchar red
property uchar green
property uchar blue
element face 3
property list uchar int vertex_indices
end_header
0 0 0 0 0 2 0 0 255 0 0
1 0 0 0 0 2 1 0 0 255 0
1 1 0 0 0 2 1 1 0 0 255
0 1 0 0 0 2 0 1 9 9 9
2 0 0 0 0 1 0.5 0.25 1 2 3
3 0 0 0 0 1 0.75 0.25 1 2 3
3 2 0 0 0 1 0.75 0.75 1 2 3
2.5 0.5 0 0 0 1 0.625 0.375 1 2 3
2 2 0 0 0 1 0.5 0.75 1 2 3
4 0 1 2 3
3 1 4 2
5 4 5 6 7 8
""")

full = binary(CUBE_V, CUBE_F)
write("truncated_binary.ply", full[:-10])
write("truncated_ascii.ply", """ply
format ascii 1.0
element vertex 3
property float x
property float y
property float z
element face 1
property list uchar int vertex_indices
end_header
0 0 0
1 0 0
""")
write("not_a_ply.ply", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n")
write("bad_index.ply", binary(CUBE_V[:3], [(0, 1, 7)]))
write("point_cloud.ply", """ply
format ascii 1.0
element vertex 2
property float x
property float y
property float z
end_header
0 0 0
1 0 0
""")
