# The GIL is released while the library works: another Python thread runs while a frame renders. Measured by a
# counter, not by time: with forced switches between threads made rare, the counting thread can only run where the
# rendering thread lets go of the GIL.
import sys
import threading

import numpy as np

import vkmorph


def counter_during(work):
    """How far a second thread counts while work() runs (the GIL changes hands only where a thread releases it)."""
    count = [0]
    stop = threading.Event()

    def counting():
        while not stop.is_set():
            count[0] += 1
            stop.wait(0.0002)  # lets go of the GIL: the main thread takes it back as soon as work() returns

    interval = sys.getswitchinterval()
    sys.setswitchinterval(30)  # no forced switch while the main thread holds the GIL
    thread = threading.Thread(target=counting)
    try:
        thread.start()  # returns once the thread has run
        before = count[0]
        work()
        after = count[0]
    finally:
        stop.set()
        thread.join()
        sys.setswitchinterval(interval)
    return after - before


def test_a_second_thread_runs_while_a_frame_renders(engine):
    morph = vkmorph.Morph([vkmorph.Mesh.demoSphere(), vkmorph.Mesh.demoCube()])
    renderer = vkmorph.Renderer(engine, morph, vkmorph.RenderSettings(width=256, height=256, samples=4))
    renderer.render(0.5)
    assert counter_during(lambda: [renderer.render(t) for t in (0.1, 0.5, 0.9)]) > 0
    assert counter_during(lambda: list(renderer.frames([0.2, 0.4]))) > 0
    assert counter_during(lambda: morph.geometry(engine, 0.5)) > 0


def test_the_counter_does_not_run_while_the_gil_is_held():
    # The measure itself: Python work that keeps the GIL lets the second thread count nothing.
    assert counter_during(lambda: sum(range(2_000_000))) == 0


def test_two_threads_rendering_with_one_engine_get_their_own_frames(engine):
    morph = vkmorph.Morph([vkmorph.Mesh.demoSphere(), vkmorph.Mesh.demoCube()])
    renderers = [vkmorph.Renderer(engine, morph, vkmorph.RenderSettings(width=32, height=32)) for _ in range(2)]
    expected = {t: renderers[0].render(t) for t in (0.25, 0.75)}
    results, errors = {}, []

    def work(renderer, t):
        try:
            results[t] = [renderer.render(t) for _ in range(20)]
        except Exception as e:  # pragma: no cover - reported below
            errors.append(e)

    threads = [threading.Thread(target=work, args=(r, t)) for r, t in zip(renderers, expected)]
    for thread in threads:
        thread.start()
    for thread in threads:
        thread.join()
    assert not errors
    for t, frames in results.items():
        assert all(np.array_equal(frame, expected[t]) for frame in frames)
