#!/usr/bin/env python3
"""Writes the small surface files of tests/data/geometry, independently of cartwheel's writers
(so the readers are tested against files cartwheel did not make). Run from this folder:
    python3 make_files.py
The unit cube [0,1]^3 is triangulated outward (normals (b-a)x(c-a) point out); enclosed
volume 1. Triangles 1-4 (bottom z=0, top z=1) carry tag 3, the sides tag 7.
"""
import struct

V = [(0, 0, 0), (1, 0, 0), (1, 1, 0), (0, 1, 0), (0, 0, 1), (1, 0, 1), (1, 1, 1), (0, 1, 1)]
T = [(1, 3, 2), (1, 4, 3), (5, 6, 7), (5, 7, 8), (1, 2, 6), (1, 6, 5),
     (4, 8, 7), (4, 7, 3), (1, 5, 8), (1, 8, 4), (2, 3, 7), (2, 7, 6)]
TAGS = [3, 3, 3, 3, 7, 7, 7, 7, 7, 7, 7, 7]


def tri_text(vertices, triangles, tags=None, header=None):
    lines = [header or f"{len(vertices)} {len(triangles)}"]
    lines += [" ".join(repr(float(c)) for c in v) for v in vertices]
    lines += [" ".join(str(i) for i in t) for t in triangles]
    if tags is not None:
        lines += [str(t) for t in tags]
    return "\n".join(lines) + "\n"


def write(name, text):
    with open(name, "w") as f:
        f.write(text)


def fortran_record(payload, endian):
    marker = struct.pack(endian + "i", len(payload))
    return marker + payload + marker


def tri_binary(name, endian, real):
    n = struct.pack(endian + "ii", len(V), len(T))
    xyz = struct.pack(endian + real * (3 * len(V)), *[c for v in V for c in v])
    tris = struct.pack(endian + "i" * (3 * len(T)), *[i for t in T for i in t])
    tags = struct.pack(endian + "i" * len(T), *TAGS)
    with open(name, "wb") as f:
        for payload in (n, xyz, tris, tags):
            f.write(fortran_record(payload, endian))


def normal(t):
    a, b, c = (V[i - 1] for i in t)
    u = [b[k] - a[k] for k in range(3)]
    w = [c[k] - a[k] for k in range(3)]
    return (u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0])


# --- good files -------------------------------------------------------------------------
# ASCII .tri in the styles Cart3D tools write: signs, exponents, Fortran D exponents.
write("cube.tri", "   8   12\n"
      "0.0 0.0 0.0\n+1.00000000e+00 0 0\n1.0D+00 1.0d0 0.\n0 1 0\n"
      "0 0 1\n1 0 1\n1 1 1\n0 1 1\n"
      + "\n".join(" ".join(str(i) for i in t) for t in T) + "\n"
      + "\n".join(str(t) for t in TAGS) + "\n")
write("cube_no_components.tri", tri_text(V, T))
# .triq: third header integer = 2 scalars per vertex, after the component section.
write("cube.triq", tri_text(V, T, TAGS, header="8 12 2")
      + "".join(f"{0.5 * i} {-1.0 * i}\n" for i in range(8)))
tri_binary("cube.lr8.tri", "<", "d")
tri_binary("cube.b4.tri", ">", "f")
tri_binary("cube.b8.tri", ">", "d")

# ASCII STL, two solids: the bottom/top triangles and the sides.
def stl_solid(name, tris):
    out = [f"solid {name}"]
    for t in tris:
        out.append("  facet normal {} {} {}".format(*normal(t)))
        out.append("    outer loop")
        for i in t:
            out.append("      vertex {} {} {}".format(*V[i - 1]))
        out.append("    endloop")
        out.append("  endfacet")
    out.append(f"endsolid {name}")
    return "\n".join(out) + "\n"

write("cube_ascii.stl", stl_solid("caps", T[:4]) + stl_solid("sides", T[4:]))
with open("cube_binary.stl", "wb") as f:
    # A header that starts with "solid", as some exporters write: detection must use the size.
    f.write(b"solid header of a binary file".ljust(80, b" "))
    f.write(struct.pack("<I", len(T)))
    for t in T:
        f.write(struct.pack("<3f", *normal(t)))
        for i in t:
            f.write(struct.pack("<3f", *V[i - 1]))
        f.write(b"\0\0")

write("cube.off", "OFF\n# unit cube\n8 12 0\n"
      + "".join("{} {} {}\n".format(*v) for v in V)
      + "".join("3 {} {} {}\n".format(*(i - 1 for i in t)) for t in T))
write("cube.obj", "# unit cube\n" + "".join("v {} {} {}\n".format(*v) for v in V)
      + "".join("f {} {} {}\n".format(*t) for t in T))
write("cube.ply", "ply\nformat ascii 1.0\nelement vertex 8\nproperty float x\n"
      "property float y\nproperty float z\nelement face 12\n"
      "property list uchar int vertex_indices\nend_header\n"
      + "".join("{} {} {}\n".format(*v) for v in V)
      + "".join("3 {} {} {}\n".format(*(i - 1 for i in t)) for t in T))

# --- bad files ---------------------------------------------------------------------------
bad = list(T)
bad[4] = (1, 0, 6)
write("bad_index_zero.tri", tri_text(V, bad, TAGS))
bad = list(T)
bad[11] = (2, 9, 6)
write("bad_index_high.tri", tri_text(V, bad, TAGS))
write("bad_truncated.tri", tri_text(V, T[:11]).replace("8 11", "8 12", 1))
write("bad_number.tri", tri_text(V, T).replace("1.0 1.0 0.0", "1.0 one 0.0", 1))
write("bad_components_short.tri", tri_text(V, T, TAGS[:10]))
write("bad_quads.off", "OFF\n8 6 0\n" + "".join("{} {} {}\n".format(*v) for v in V)
      + "4 0 3 2 1\n4 4 5 6 7\n4 0 1 5 4\n4 3 7 6 2\n4 0 4 7 3\n4 1 2 6 5\n")
write("bad_quad_facet.stl", stl_solid("caps", T[:4]).replace(
    "      vertex 1 1 0\n    endloop", "      vertex 1 1 0\n      vertex 0 1 0\n    endloop", 1))
with open("cube_binary.stl", "rb") as f:
    data = f.read()
with open("bad_truncated_binary.stl", "wb") as f:
    f.write(data[:84 + 50 * 7 + 20])

# For the checks: an open cube (triangle 12 missing), and the cube turned inside out.
write("bad_open.tri", tri_text(V, T[:11], TAGS[:11]))
write("bad_inward.tri", tri_text(V, [(a, c, b) for a, b, c in T], TAGS))
# A non-finite coordinate in vertex 7.
write("bad_nonfinite.tri", tri_text(V[:6] + [(1, float("nan"), 1)] + V[7:], T, TAGS)
      .replace("nan", "NaN"))
