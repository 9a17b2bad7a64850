"""What the animation and report tests share: running the vkmorph tool, reading frames, comparing pixels."""
import math
import os
import shutil
import subprocess
import sys

from PIL import Image


def fail(message):
    print("FAIL: " + message, file=sys.stderr)
    sys.exit(1)


def run(cli, args, expect=0, env=None):
    """Runs `vkmorph ARGS`; fails unless it exits with `expect`. Returns (stdout, stderr)."""
    result = subprocess.run([cli] + args, capture_output=True, text=True, env=env, timeout=600)
    if result.returncode != expect:
        fail("vkmorph %s exited %d, not %d:\n%s%s" % (" ".join(args), result.returncode, expect, result.stdout,
                                                      result.stderr))
    return result.stdout, result.stderr


def fresh(directory):
    shutil.rmtree(directory, ignore_errors=True)
    os.makedirs(directory)
    return directory


def frame_starts(count, fps, units_per_second):
    """Frame i starts at round(i * units / fps), rounded half away from zero as the writers do."""
    return [int(math.floor(i * units_per_second / fps + 0.5)) for i in range(count + 1)]


def durations_ms(count, fps, units_per_second):
    """Each frame's duration in milliseconds, as the file stores it (in its own units)."""
    starts = frame_starts(count, fps, units_per_second)
    scale = 1000 // units_per_second
    return [max(1, starts[i + 1] - starts[i]) * scale for i in range(count)]


def decoded_frames(path):
    """Every frame of an animation as (RGB bytes, size, duration in ms), and the file's info (loop)."""
    image = Image.open(path)
    frames = []
    info = dict(image.info)
    for i in range(getattr(image, "n_frames", 1)):
        image.seek(i)
        frames.append((image.convert("RGB").tobytes(), image.size, image.info.get("duration")))
    return frames, info


def png_frames(directory, count):
    return [Image.open(os.path.join(directory, "frame_%04d.png" % i)).convert("RGB").tobytes() for i in range(count)]


def difference(a, b):
    """Mean and largest absolute difference of two equally long byte strings."""
    if len(a) != len(b):
        fail("frames of different sizes compared")
    total = 0
    largest = 0
    for x, y in zip(a, b):
        d = abs(x - y)
        total += d
        if d > largest:
            largest = d
    return total / len(a), largest
