# No leak across 1,000 renders: the resident set stays within a margin after a warm-up.
import gc
import os

import vkmorph

PAGE = os.sysconf("SC_PAGE_SIZE")
MARGIN = 4 << 20  # a frame leaked per render would be 16 MB (1,000 x 64 x 64 x 4 bytes)


def resident_bytes():
    with open("/proc/self/statm") as statm:
        return int(statm.read().split()[1]) * PAGE


def test_a_thousand_renders_do_not_grow_the_process(engine):
    morph = vkmorph.Morph([vkmorph.Mesh.demoSphere(), vkmorph.Mesh.demoCube()])
    renderer = vkmorph.Renderer(engine, morph, vkmorph.RenderSettings(width=64, height=64))

    def renders(count):
        times = [i / (count - 1) for i in range(count)]
        for t in times[: count - 100]:
            frame = renderer.render(t)
            assert frame.shape == (64, 64, 4)
        for frame in renderer.frames(times[count - 100 :]):  # the pipelined iterator too
            vkmorph.encodePng(frame)

    renders(200)  # warm-up: the allocator's and the driver's pools settle
    gc.collect()
    before = resident_bytes()
    renders(1000)
    gc.collect()
    grown = resident_bytes() - before
    print(f"resident set after 1,000 renders: {grown / 2**10:+.0f} KiB")  # shown with pytest -s
    assert grown < MARGIN, f"the process grew by {grown / 2**20:.1f} MiB over 1,000 renders"
