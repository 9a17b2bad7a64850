"""vkmorph: a headless Vulkan renderer that morphs 3D models, frames as numpy arrays.

The library's public API (src/vkmorph/vkmorph.hpp) under the same names::

    import vkmorph
    engine = vkmorph.Engine()
    morph = vkmorph.Morph([vkmorph.loadMesh("a.obj"), vkmorph.loadMesh("b.obj")])
    renderer = vkmorph.Renderer(engine, morph, vkmorph.RenderSettings(width=640, height=480))
    frame = renderer.render(0.5)        # a 480 x 640 x 4 uint8 numpy array
    vkmorph.savePng("frame.png", frame)

Errors are vkmorph.Error, carrying kind (ErrorKind) and, for a bad value, setting and problem.
"""

from ._vkmorph import *  # noqa: F401,F403  (the extension's public names)
from ._vkmorph import version
from . import _vkmorph

# The classes say they are vkmorph's (help(), repr), not the extension's.
for _name in dir(_vkmorph):
    _value = getattr(_vkmorph, _name)
    if isinstance(_value, type) and getattr(_value, "__module__", "") == "vkmorph._vkmorph":
        _value.__module__ = "vkmorph"
del _name, _value

__version__ = version()
