#!/usr/bin/env python3
"""Builds a mesh in numpy (a torus), morphs it into a sphere built the same way, and writes the middle frame and
the morphed geometry at t = 0.5.

    numpy_mesh.py OUT.png OUT.obj     (VKMORPH_VALIDATE=1: under the validation layer, any message fails)
"""
import os
import sys

import numpy as np

import vkmorph


def grid(rows, columns):
    """Triangles of a rows x columns grid of vertices that wraps around in both directions."""
    r, c = np.meshgrid(np.arange(rows), np.arange(columns), indexing="ij")
    a = r * columns + c
    b = r * columns + (c + 1) % columns
    d = ((r + 1) % rows) * columns + c
    e = ((r + 1) % rows) * columns + (c + 1) % columns
    return np.concatenate([np.stack([a, d, b], -1), np.stack([b, d, e], -1)]).reshape(-1, 3)


def torus(rows=48, columns=24, major=1.0, minor=0.4):
    u, v = np.meshgrid(np.linspace(0, 2 * np.pi, rows, endpoint=False),
                       np.linspace(0, 2 * np.pi, columns, endpoint=False), indexing="ij")
    ring = major + minor * np.cos(v)
    positions = np.stack([ring * np.cos(u), minor * np.sin(v), ring * np.sin(u)], -1).reshape(-1, 3)
    return vkmorph.Mesh.fromArrays(positions, grid(rows, columns), name="numpy torus")


def main(png, obj):
    engine = vkmorph.Engine(validation=os.environ.get("VKMORPH_VALIDATE") == "1")
    mesh = torus()
    info = mesh.info()
    print(f"{info['source']}: {info['vertices']} vertices, {info['triangles']} triangles, genus {info['genus']}")
    # A torus and a sphere differ in topology: the morph projects each onto the other (CorrespondenceMethod.TwoWay).
    morph = vkmorph.Morph([mesh, vkmorph.Mesh.demoSphere()])
    renderer = vkmorph.Renderer(engine, morph, vkmorph.RenderSettings(width=128, height=128))
    vkmorph.savePng(png, renderer.render(0.5))
    geometry = morph.geometry(engine, 0.5)
    vkmorph.saveObj(obj, geometry)
    print(f"{morph.report(0).description}; at t = 0.5: {len(geometry.positions)} vertices, "
          f"bounds {geometry.positions.min(0).round(2)} .. {geometry.positions.max(0).round(2)}")
    return 0 if engine.validationMessages() == 0 else 1


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    try:
        sys.exit(main(*sys.argv[1:]))
    except vkmorph.Error as e:
        print(f"numpy_mesh: {e}", file=sys.stderr)
        sys.exit(e.exitCode)
