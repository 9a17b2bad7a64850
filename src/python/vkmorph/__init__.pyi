# Type stubs of the vkmorph module: the public API of <vkmorph/vkmorph.hpp> under the same names. tests/python
# checks that they name what the module has.
import enum
import os
from typing import Any, Callable, Iterator, Optional, Sequence, Union, overload

import numpy as np
import numpy.typing as npt

__version__: str
Path = Union[str, os.PathLike[str]]
Frame = npt.NDArray[np.uint8]  # H x W x 4, RGBA, rows top to bottom
ArrayLike = npt.ArrayLike

def version() -> str: ...

class Error(RuntimeError):
    """The one error type vkmorph raises."""
    kind: Optional[ErrorKind]
    setting: str
    problem: str
    vkResult: int
    exitCode: int

class ErrorKind(enum.Enum):
    Input: int
    Usage: int
    Device: int
    Runtime: int

class Alignment(enum.Enum):
    None_: int
    Center: int
    Bounds: int
    Principal: int

class CorrespondenceMethod(enum.Enum):
    Auto: int
    VertexByVertex: int
    Index: int
    Project: int
    TwoWay: int
    Sphere: int
    Volume: int

class NormalMode(enum.Enum):
    Auto: int
    Recompute: int
    Lerp: int

class SweepAxis(enum.Enum):
    None_: int
    X: int
    Y: int
    Z: int
    NegX: int
    NegY: int
    NegZ: int

class Easing(enum.Enum):
    Linear: int
    Smoothstep: int
    QuadInOut: int
    CubicInOut: int
    SineInOut: int

class Shading(enum.Enum):
    Gouraud: int
    Flat: int
    Phong: int

class EdgeStyle(enum.Enum):
    Solid: int
    Dotted: int

class VertexShape(enum.Enum):
    None_: int
    Circle: int
    Square: int

class Projection(enum.Enum):
    Orthographic: int
    Perspective: int

class Switch(enum.Enum):
    Auto: int
    Off: int
    On: int

class RasterPath(enum.Enum):
    Auto: int
    Graphics: int
    Compute: int

Vec3Like = Union[Vec3, Sequence[float]]
ColorLike = Union[Color, Sequence[float]]

class Vec3:
    x: float
    y: float
    z: float
    def __init__(self, x: float = 0.0, y: float = 0.0, z: float = 0.0) -> None: ...

class Color:
    r: float
    g: float
    b: float
    a: float
    def __init__(self, r: float = 0.0, g: float = 0.0, b: float = 0.0, a: float = 1.0) -> None: ...

class Box:
    min: Vec3
    max: Vec3
    def __init__(self, min: Vec3Like = ..., max: Vec3Like = ...) -> None: ...

class Transform:
    translate: Vec3
    rotateDegrees: Vec3
    scale: Vec3
    def __init__(self, **fields: Any) -> None: ...

class MorphSettings:
    align: Alignment
    correspondence: CorrespondenceMethod
    normals: NormalMode
    sweep: SweepAxis
    sweepSoftness: float
    grid: int
    weightMap: list[float]
    easing: Easing
    loop: bool
    def __init__(self, **fields: Any) -> None: ...

class RenderModes:
    surface: bool
    wire: bool
    points: bool
    hiddenLine: bool
    def __init__(self, **fields: Any) -> None: ...

class ViewAngles:
    yawDegrees: float
    pitchDegrees: float
    def __init__(self, **fields: Any) -> None: ...

class CameraSettings:
    projection: Projection
    eye: Optional[Vec3]
    view: ViewAngles
    fovDegrees: float
    orbitDegrees: float
    def __init__(self, **fields: Any) -> None: ...

class LightSettings:
    position: Optional[Vec3]
    color: Color
    intensity: float
    ambient: float
    def __init__(self, **fields: Any) -> None: ...

class RasterSettings:
    path: RasterPath
    computeCull: Switch
    cullCapacity: int
    backFaceCulling: bool
    lineEdges: bool
    vertexCacheOrder: bool
    def __init__(self, **fields: Any) -> None: ...

class RenderSettings:
    """Everything about the frames; the defaults are the CLI's. RenderSettings(width=64, shading="flat", ...)."""
    width: int
    height: int
    samples: int
    modes: RenderModes
    shading: Shading
    baseColor: Color
    vertexColors: bool
    edgeWidth: float
    edgeStyle: EdgeStyle
    edgeColor: Optional[Color]
    vertexShape: VertexShape
    vertexSize: float
    vertexColor: Color
    background: Color
    scene: Transform
    models: list[Transform]
    camera: CameraSettings
    light: LightSettings
    fitBounds: Optional[Box]
    raster: RasterSettings
    def __init__(self, **fields: Any) -> None: ...

class OutputSettings:
    out: str
    format: str
    sheet: str
    sheetColumns: int
    frameCount: int
    width: int
    height: int
    fps: float
    encoderThreads: int
    def __init__(self, **fields: Any) -> None: ...

class CorrespondenceReport:
    method: CorrespondenceMethod
    description: str
    sphereRefusal: str
    vertices: int
    triangles: int
    tornEdges: int
    edgesLeftOff: int
    seconds: float
    volumeGridX: int
    volumeGridY: int
    volumeGridZ: int
    volumeGrid: int
    volumeGridAutomatic: bool
    volumeGridSteppedUp: bool
    volumeGridMet: bool
    volumeFieldStart: Optional[float]
    volumeFieldEnd: Optional[float]
    volumeGridReason: str

class Fidelity:
    start: float
    end: float
    middleVolume: float

class GltfTargetReport:
    name: str
    keyframe: int
    carried: bool
    fidelity: float

class GltfMorphReport:
    targets: list[GltfTargetReport]

class MorphPosition:
    segment: int
    local: float

class FrameTimings:
    morphMs: float
    cullMs: float
    rasterMs: float
    readbackMs: float
    triangles: int
    trianglesKept: int
    culled: bool
    morphBytesPerVertex: float

class DeviceDescription:
    index: int
    name: str
    type: str
    driver: str
    apiVersion: int
    usable: bool
    whyNotUsable: str

class Mesh:
    """A triangle mesh; immutable, cheap to copy. Its arrays are read-only views."""
    def __init__(self) -> None: ...
    @staticmethod
    def load(path: Path) -> Mesh: ...
    @staticmethod
    def parse(data: bytes, name: str) -> Mesh: ...
    @staticmethod
    def fromArrays(positions: ArrayLike, triangles: ArrayLike, normals: Optional[ArrayLike] = None,
                   name: str = "mesh from memory") -> Mesh: ...
    @staticmethod
    def demoSphere() -> Mesh: ...
    @staticmethod
    def demoCube() -> Mesh: ...
    @staticmethod
    def generatedPair(vertices: int, withEdges: bool = True) -> tuple[Mesh, Mesh]: ...
    def source(self) -> str: ...
    def vertexCount(self) -> int: ...
    def triangleCount(self) -> int: ...
    def edgeCount(self) -> int: ...
    def positions(self) -> npt.NDArray[np.float32]: ...
    def normals(self) -> npt.NDArray[np.float32]: ...
    def triangles(self) -> npt.NDArray[np.uint32]: ...
    def info(self) -> dict[str, Any]: ...
    def targetCount(self) -> int: ...
    def target(self, k: int) -> Mesh: ...
    def defaultWeights(self) -> list[float]: ...
    def animationWeights(self, animation: int, seconds: float) -> list[float]: ...

def loadMesh(path: Path) -> Mesh: ...
def meshFromArrays(positions: ArrayLike, triangles: ArrayLike, normals: Optional[ArrayLike] = None,
                   name: str = "mesh from memory") -> Mesh: ...

class Geometry:
    """Geometry as arrays (the morph at some t); immutable, its arrays are read-only views."""
    def __init__(self, positions: ArrayLike, triangles: ArrayLike, normals: Optional[ArrayLike] = None,
                 colors: Optional[ArrayLike] = None, texcoords: Optional[ArrayLike] = None,
                 edges: Optional[ArrayLike] = None) -> None: ...
    @property
    def positions(self) -> npt.NDArray[np.float32]: ...
    @property
    def normals(self) -> npt.NDArray[np.float32]: ...
    @property
    def colors(self) -> npt.NDArray[np.float32]: ...
    @property
    def texcoords(self) -> npt.NDArray[np.float32]: ...
    @property
    def triangles(self) -> npt.NDArray[np.uint32]: ...
    @property
    def edges(self) -> npt.NDArray[np.uint32]: ...

def saveObj(path: Path, geometry: Geometry) -> None: ...
@overload
def saveGltf(path: Path, geometry: Geometry) -> None: ...
@overload
def saveGltf(path: Path, morph: Morph, times: Sequence[float] = ..., fps: float = 30.0) -> GltfMorphReport: ...
def saveFile(path: Path, data: bytes) -> None: ...
def savePng(path: Path, image: Frame) -> None: ...
def encodePng(image: Frame) -> bytes: ...

def listDevices() -> list[DeviceDescription]: ...

class Engine:
    """The Vulkan device vkmorph renders with (its own instance and device)."""
    def __init__(self, *, validation: bool = False, device: str = "",
                 pipelineCacheDirectory: Optional[Path] = None) -> None: ...
    def device(self) -> DeviceDescription: ...
    def deviceName(self) -> str: ...
    def validationMessages(self) -> int: ...

class Morph:
    """A morph through keyframes A -> B -> C ..., built once on the CPU."""
    def __init__(self, keyframes: Sequence[Mesh], settings: Union[MorphSettings, dict[str, Any]] = ...,
                 progress: Optional[Callable[[int, int, str, float], None]] = None) -> None: ...
    @staticmethod
    def blendShapes(base: Mesh, targets: Sequence[Mesh]) -> Morph: ...
    def segmentCount(self) -> int: ...
    def keyframeCount(self) -> int: ...
    def keyframeSource(self, keyframe: int) -> str: ...
    def report(self, segment: int) -> CorrespondenceReport: ...
    def fidelity(self, segment: int) -> Fidelity: ...
    def segmentStart(self, segment: int) -> Geometry: ...
    def segmentEnd(self, segment: int) -> Geometry: ...
    def geometry(self, engine: Engine, t: float) -> Geometry: ...

def locate(morph: Morph, t: float) -> MorphPosition: ...
def sequenceTimes(morph: Morph, frames: int, hold: int = 0) -> list[float]: ...

class FrameIterator:
    def __iter__(self) -> Iterator[Frame]: ...
    def __next__(self) -> Frame: ...
    def __len__(self) -> int: ...

class Renderer:
    """Renders frames of a morph as H x W x 4 uint8 arrays that own their pixels."""
    def __init__(self, engine: Engine, morph: Morph,
                 settings: Union[RenderSettings, dict[str, Any]] = ...) -> None: ...
    @overload
    def render(self, t: float) -> Frame: ...
    @overload
    def render(self, weights: Sequence[float]) -> Frame: ...
    def frames(self, times: Sequence[float]) -> FrameIterator: ...
    def renderFrames(self, times: Sequence[float], take: Callable[[int, Frame], None]) -> None: ...
    def renderMeasured(self, t: float) -> tuple[Frame, FrameTimings]: ...

class FrameWriter:
    """Writes frames 0 .. frameCount - 1 as the OutputSettings say, atomically."""
    def __init__(self, settings: Union[OutputSettings, dict[str, Any]]) -> None: ...
    def write(self, index: int, frame: Frame) -> None: ...
    def finish(self) -> None: ...
    def describe(self) -> str: ...
