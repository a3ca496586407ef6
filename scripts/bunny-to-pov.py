#!/usr/bin/env python3
"""Converts the Stanford bunny (npm package `bunny` 1.0.1, public domain; the model is from
the Stanford 3D Scanning Repository) into POV-Ray scene files under scenes/bunny/.

    python3 scripts/bunny-to-pov.py path/to/stanford-bunny.js

The JavaScript file holds `exports.positions=[[x,y,z],...]` and `exports.cells=[[i,j,k],...]`
(0-based). Its frame is right-handed; z is negated so that the bunny, seen from POV-Ray's
default -z side, shows the same face it shows in a right-handed viewer.

Writes:
  bunny-flat.pov    mesh { triangle { } ... }  (face normals: flat shading)
  bunny-smooth.pov  mesh2 with vertex normals  (interpolated: Phong shading)
The vertex normals are the normalised sums of the unit normals of the faces around each
vertex, the definition the shading lecture uses for Gouraud and Phong shading.
"""
import json
import math
import sys
from pathlib import Path

HEADER = """// {title}
// The Stanford bunny ({nv} vertices, {nf} triangles). Source: npm package `bunny` 1.0.1
// (public domain), from the Stanford 3D Scanning Repository; converted by
// scripts/bunny-to-pov.py (z negated for POV-Ray's left-handed frame).
// The lecture's lighting: one white light, a grey object, a white background.
#version 3.7;
global_settings {{ assumed_gamma 1.0 }}
background {{ rgb 1 }}
camera {{ location <0, 6, -24> look_at <0, 4.7, 0> angle 36 right x*image_width/image_height }}
light_source {{ <-20, 30, -40> color rgb 1 }}
"""

TEXTURE = "  texture { pigment { rgb 0.75 } finish { ambient 0.15 diffuse 0.75 phong 0.6 phong_size 30 } }\n"


def fmt(x):
    s = f"{x:.6f}".rstrip("0").rstrip(".")
    return "0" if s in ("-0", "") else s


def vec(v):
    return "<" + ",".join(fmt(c) for c in v) + ">"


def main():
    src = Path(sys.argv[1] if len(sys.argv) > 1 else "../shared/data/stanford-bunny.js").read_text()
    pos_text = src[src.index("exports.positions=") + len("exports.positions="):]
    pos = json.loads(pos_text[: pos_text.index("]]") + 2])
    cell_text = src[src.index("exports.cells=") + len("exports.cells="):]
    cells = json.loads(cell_text[: cell_text.index("]]") + 2])
    # Round once, so that the mesh{} and mesh2 files describe exactly the same vertices.
    pos = [[float(fmt(x)), float(fmt(y)), float(fmt(-z))] for x, y, z in pos]

    def sub(a, b):
        return [a[0] - b[0], a[1] - b[1], a[2] - b[2]]

    def cross(a, b):
        return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]

    def norm(v):
        l = math.sqrt(sum(c * c for c in v))
        return [c / l for c in v] if l > 0 else [0.0, 0.0, 0.0]

    sums = [[0.0, 0.0, 0.0] for _ in pos]
    for i, j, k in cells:
        n = norm(cross(sub(pos[j], pos[i]), sub(pos[k], pos[i])))
        for v in (i, j, k):
            sums[v] = [s + c for s, c in zip(sums[v], n)]
    normals = [norm(s) for s in sums]

    out = Path(__file__).resolve().parent.parent / "scenes" / "bunny"
    out.mkdir(parents=True, exist_ok=True)
    nv, nf = len(pos), len(cells)

    flat = [HEADER.format(title="Flat shading: every triangle lit with its own face normal.", nv=nv, nf=nf)]
    flat.append("mesh {\n")
    for i, j, k in cells:
        flat.append(f"  triangle {{ {vec(pos[i])}, {vec(pos[j])}, {vec(pos[k])} }}\n")
    flat.append(TEXTURE + "}\n")
    (out / "bunny-flat.pov").write_text("".join(flat))

    smooth = [HEADER.format(title="Phong shading: vertex normals interpolated across each triangle.", nv=nv, nf=nf)]
    smooth.append("mesh2 {\n  vertex_vectors {\n    %d,\n" % nv)
    smooth.append(",\n".join("    " + vec(p) for p in pos) + "\n  }\n")
    smooth.append("  normal_vectors {\n    %d,\n" % nv)
    smooth.append(",\n".join("    " + vec(n) for n in normals) + "\n  }\n")
    smooth.append("  face_indices {\n    %d,\n" % nf)
    smooth.append(",\n".join(f"    <{i},{j},{k}>" for i, j, k in cells) + "\n  }\n")
    smooth.append(TEXTURE + "}\n")
    (out / "bunny-smooth.pov").write_text("".join(smooth))
    print(f"wrote {out}/bunny-flat.pov and bunny-smooth.pov: {nv} vertices, {nf} triangles")


if __name__ == "__main__":
    main()
