#!/usr/bin/env python3
"""Renders a morph into numpy arrays and writes PNGs with the module's own writer.

    render_morph.py A.obj B.obj OUT_DIR     (VKMORPH_VALIDATE=1: under the validation layer, any message fails)
"""
import os
import sys

import vkmorph


def main(a, b, out_dir):
    # The application decides; this one follows VKMORPH_VALIDATE=1, as the vkmorph tool does.
    engine = vkmorph.Engine(validation=os.environ.get("VKMORPH_VALIDATE") == "1")
    morph = vkmorph.Morph([vkmorph.loadMesh(a), vkmorph.loadMesh(b)], vkmorph.MorphSettings(easing="smoothstep"))
    settings = vkmorph.RenderSettings(width=160, height=120, shading="phong", background=(1, 1, 1, 0))
    renderer = vkmorph.Renderer(engine, morph, settings)

    os.makedirs(out_dir, exist_ok=True)
    frames = renderer.frames(vkmorph.sequenceTimes(morph, 5))  # pipelined: the device draws ahead
    for i, frame in enumerate(frames):                         # each a 120 x 160 x 4 uint8 array
        coverage = (frame != frame[0, 0]).any(axis=2).mean()   # the share of pixels the model covers
        vkmorph.savePng(os.path.join(out_dir, f"frame_{i}.png"), frame)
        print(f"frame {i}: {coverage:.0%} covered")
    print(f"{morph.report(0).description} on {engine.deviceName()}")
    return 0 if engine.validationMessages() == 0 else 1


if __name__ == "__main__":
    if len(sys.argv) != 4:
        sys.exit(__doc__)
    try:
        sys.exit(main(*sys.argv[1:]))
    except vkmorph.Error as e:
        print(f"render_morph: {e}", file=sys.stderr)
        sys.exit(e.exitCode)
