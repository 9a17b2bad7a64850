"""Animated WebP and GIF, and mp4 and webm videos, as vkmorph writes them, read back by independent decoders
(Pillow, ffprobe) and checked against the PNG frames of the same job: frame count, size, each frame's duration, the
loop count and the pixels (lossless WebP exactly; GIF and lossy WebP within the tolerances below).

    check_animations.py VKMORPH WORKDIR
"""
import json
import os
import subprocess
import sys

from anim_common import decoded_frames, difference, durations_ms, fail, fresh, png_frames, run

# Tolerances, in 8-bit levels per channel, mean over a frame and largest: GIF, 256 colours a frame (median cut)
# against the 24-bit frames (measured 0.16 and 4; dithered 0.36 and 10); lossy WebP at quality 90 (1.2 and 40).
GIF_MEAN, GIF_MAX = 1.0, 16
DITHER_MEAN, DITHER_MAX = 2.0, 24
LOSSY_MEAN, LOSSY_MAX = 3.0, 64

cli, work = sys.argv[1], fresh(sys.argv[2])
W, H, N, FPS = 129, 96, 6, 12  # an odd width (the videos pad it to 130), and over 256 colours a frame
job = ["render", "-s", "%dx%d" % (W, H), "-n", str(N), "--fps", str(FPS), "-q"]

run(cli, job + ["-o", os.path.join(work, "png") + "/"])
reference = png_frames(os.path.join(work, "png"), N)
if len(set(reference)) != N:
    fail("the reference frames are not all different: the checks below would not see a frame out of place")
colours = min(len(set(zip(f[0::3], f[1::3], f[2::3]))) for f in reference)
if colours <= 256:
    fail("the frames have %d colours or fewer: the GIF's palettes would be exact, its quantisation untested" % colours)


def check_animation(name, extra, lossless, mean_limit=0.0, max_limit=0, units=1000):
    path = os.path.join(work, name)
    run(cli, job + ["-o", path] + extra)
    frames, info = decoded_frames(path)
    if len(frames) != N:
        fail("%s: %d frames decoded, not %d" % (name, len(frames), N))
    expected = durations_ms(N, FPS, units)
    worst = (0.0, 0)
    for i, (pixels, size, duration) in enumerate(frames):
        if size != (W, H):
            fail("%s: frame %d is %dx%d, not %dx%d" % (name, i, size[0], size[1], W, H))
        if duration != expected[i]:
            fail("%s: frame %d lasts %s ms, not %d" % (name, i, duration, expected[i]))
        mean, largest = difference(pixels, reference[i])
        if lossless and pixels != reference[i]:
            fail("%s: frame %d differs from frame_%04d.png (mean %.3f, largest %d)" % (name, i, i, mean, largest))
        if mean > mean_limit or largest > max_limit:
            fail("%s: frame %d differs from frame_%04d.png by %.3f on average, %d at most (limits %.1f, %d)" %
                 (name, i, i, mean, largest, mean_limit, max_limit))
        worst = (max(worst[0], mean), max(worst[1], largest))
    print("%s: %d frames of %dx%d, durations %s ms, loop %s, difference mean %.3f, largest %d" %
          (name, N, W, H, expected, info.get("loop"), worst[0], worst[1]))
    return info


# Without --loop the morph plays once: WebP's loop count 1, a GIF without the NETSCAPE loop extension.
info = check_animation("lossless.webp", [], lossless=True)
if info.get("loop") != 1:
    fail("lossless.webp: loop count %s, not 1 (played once)" % info.get("loop"))
check_animation("lossy.webp", ["--quality", "90"], lossless=False, mean_limit=LOSSY_MEAN, max_limit=LOSSY_MAX)
lossless_size = os.path.getsize(os.path.join(work, "lossless.webp"))
info = check_animation("morph.gif", [], lossless=False, mean_limit=GIF_MEAN, max_limit=GIF_MAX, units=100)
if "loop" in info:
    fail("morph.gif: has a loop extension (loop %s) though the morph plays once" % info["loop"])
check_animation("dither.gif", ["--dither"], lossless=False, mean_limit=DITHER_MEAN, max_limit=DITHER_MAX, units=100)

# --loop: the morph returns to its start, and the files loop for ever (a different job: its own frames).
for name in ("loop.webp", "loop.gif"):
    path = os.path.join(work, name)
    run(cli, job + ["--loop", "-o", path])
    frames, info = decoded_frames(path)
    if len(frames) != N or info.get("loop") != 0:
        fail("%s: %d frames, loop %s; expected %d frames looping for ever (0)" % (name, len(frames), info.get("loop"), N))
    print("%s: loops for ever" % name)

# Videos: ffprobe counts the frames; yuv420p at even sizes.
for name, codec in (("morph.mp4", "h264"), ("morph.webm", "vp9")):
    path = os.path.join(work, name)
    run(cli, job + ["-o", path])
    probe = subprocess.run(["ffprobe", "-v", "error", "-count_frames", "-select_streams", "v:0", "-show_entries",
                            "stream=codec_name,width,height,pix_fmt,nb_read_frames,avg_frame_rate", "-of", "json",
                            path], capture_output=True, text=True)
    if probe.returncode != 0:
        fail("ffprobe %s: %s" % (name, probe.stderr))
    stream = json.loads(probe.stdout)["streams"][0]
    want = {"codec_name": codec, "width": W + 1, "height": H, "pix_fmt": "yuv420p", "nb_read_frames": str(N),
            "avg_frame_rate": "%d/1" % FPS}
    got = {key: stream.get(key) for key in want}
    if got != want:
        fail("%s: ffprobe reads %s, expected %s" % (name, got, want))
    print("%s: %s" % (name, got))

# mp4 without ffmpeg on PATH: a clear error naming the program, exit 2, no file.
path = os.path.join(work, "missing.mp4")
env = dict(os.environ, PATH="/nonexistent")
_, err = run(cli, job + ["-o", path], expect=2, env=env)
if "ffmpeg" not in err or os.path.exists(path):
    fail("without ffmpeg: the message does not name it, or a file was left: %s" % err)
print("without ffmpeg: %s" % err.strip())

# Animated PNG is refused, naming the reason; nothing is written.
path = os.path.join(work, "morph.apng")
_, err = run(cli, job + ["-o", path], expect=2)
if "not supported" not in err or os.path.exists(path):
    fail("apng: expected a 'not supported' error and no file: %s" % err)
# Options for the wrong format are errors.
_, err = run(cli, job + ["-o", os.path.join(work, "q.gif"), "--quality", "50"], expect=2)
if "quality" not in err:
    fail("--quality with a GIF: %s" % err)
# An animation takes every frame: a shard of one is refused before anything is written.
path = os.path.join(work, "shard.webp")
_, err = run(cli, job + ["-o", path, "--shard", "0/2"], expect=2)
if "--shard" not in err or os.path.exists(path):
    fail("--shard with an animation: %s" % err)
leftovers = [f for f in os.listdir(work) if ".tmp-" in f]
if leftovers:
    fail("temporary files left: %s" % leftovers)
print("ok: WebP (lossless %d bytes), GIF, mp4 and webm read back as written" % lossless_size)
