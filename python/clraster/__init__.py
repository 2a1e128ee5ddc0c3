"""clraster: a rasterizing renderer in OpenCL kernels on the CPU; numpy in, numpy out.

    import clraster
    r = clraster.Renderer()
    img = r.render("scenes/default.json", width=320, height=180)   # (180, 320, 3) float32, linear
    img = r.render_frame(camera={"eye": [0, 2, 6], "target": [0, 0, 0]})
    print(r.stats["frame"]["device_ms"])

The API is documented in docs/python.md. A Renderer keeps its compiled
programs and device buffers between calls; render_frame renders the prepared
scene again from another camera without uploading it again. One Renderer per
thread: a Renderer is not safe to share between threads without a lock; several
Renderers in several threads are (the GIL is released while a frame renders).
"""

from __future__ import annotations

import json
import os
from typing import Any, Mapping, Optional, Sequence, Union

import numpy as np


class Error(RuntimeError):
    """Any error clraster reports (its message is one line)."""


class SceneError(Error, ValueError):
    """The input is malformed or out of range.

    Attributes: ``file`` (the scene file or the label of an in-memory scene),
    ``path`` (the JSON path of the key, such as ``lights[1].cutoff``, or a line
    of a mesh file; may be empty) and ``reason``.
    """

    def __init__(self, message: str, file: str = "", path: str = "", reason: str = ""):
        super().__init__(message)
        self.file, self.path, self.reason = file, path, reason


class DeviceError(Error):
    """The OpenCL side failed: no platform or device, a runtime that cannot start,
    a kernel build or launch, device memory. ``code`` is the OpenCL error code (0 if none)."""

    def __init__(self, message: str, code: int = 0):
        super().__init__(message)
        self.code = code


from . import _clraster  # noqa: E402  (after the exception classes it raises)

try:
    from importlib.metadata import version as _version

    __version__ = _version("clraster")
except Exception:  # not installed as a distribution (a build tree on PYTHONPATH)
    __version__ = "unknown"
STATS_SCHEMA = _clraster.STATS_SCHEMA

PathLike = Union[str, "os.PathLike[str]"]

_FORMAT = "clraster-scene/1"


def _override_strings(overrides: Optional[Mapping[str, Any]], width, height, samples) -> list[str]:
    """--set-style overrides: each value as JSON (numbers, strings, lists, objects)."""
    items = dict(overrides or {})
    for key, value in (("image.width", width), ("image.height", height), ("render.samples", samples)):
        if value is not None:
            items[key] = value
    return [f"{key}={json.dumps(value)}" for key, value in items.items()]


class Scene:
    """A scene: a dict in the scene format (docs/scene-format.md) or a scene file,
    plus objects added from numpy arrays.

        s = clraster.Scene({"image": {"width": 320, "height": 240},
                            "camera": {"eye": [0, 0, 4], "target": [0, 0, 0]},
                            "materials": {"clay": {"kd": [0.8, 0.6, 0.5]}},
                            "lights": [{"type": "point", "position": [2, 3, 4]}]})
        s.add_mesh(positions, triangles, material="clay")

    The dict (or file) is validated by the same loader as the command line's,
    each time the scene is rendered, so overrides given to render() are checked
    like the scene itself. ``format`` may be left out of a dict.
    """

    def __init__(self, source: Union[Mapping[str, Any], PathLike, None] = None):
        if source is None:
            source = {}
        if isinstance(source, Mapping):
            doc = dict(source)
            doc.setdefault("format", _FORMAT)
            self._json: Optional[str] = json.dumps(doc)
            self._path: Optional[str] = None
        else:
            self._json, self._path = None, os.fspath(source)
        self._meshes: list[dict[str, Any]] = []
        self._check = self._load([])  # errors now, not at the first render

    def add_mesh(
        self,
        positions,
        triangles,
        normals=None,
        uvs=None,
        material: Union[str, int] = 0,
        transform=None,
        shading: str = "phong",
        cull: str = "back",
        casts_shadows: bool = True,
        normal_weighting: str = "area",
    ) -> "Scene":
        """Adds an object from arrays: positions (N, 3), triangles (M, 3) of vertex
        indices (counter-clockwise = front), optional normals (N, 3) (computed
        with ``normal_weighting`` average/area/angle when absent) and UVs (N, 2);
        a scene material by name or index; a 4x4 object-to-world transform
        (row-major, numpy convention); shading flat/gouraud/phong; cull back/none."""
        mesh = dict(
            positions=np.ascontiguousarray(positions, dtype=np.float32),
            triangles=np.ascontiguousarray(triangles, dtype=np.uint32),
            normals=None if normals is None else np.ascontiguousarray(normals, dtype=np.float32),
            uvs=None if uvs is None else np.ascontiguousarray(uvs, dtype=np.float32),
            material=material,
            transform=None if transform is None else np.ascontiguousarray(transform, dtype=np.float64),
            shading=shading,
            cull=cull,
            casts_shadows=bool(casts_shadows),
            normal_weighting=normal_weighting,
        )
        self._add(self._check, mesh)  # checked now: a bad array fails here
        self._meshes.append(mesh)
        return self

    @property
    def width(self) -> int:
        return self._check.width

    @property
    def height(self) -> int:
        return self._check.height

    @property
    def material_names(self) -> list[str]:
        return list(self._check.material_names)

    @property
    def warnings(self) -> list[str]:
        return list(self._check.warnings)

    @staticmethod
    def _add(core, mesh: dict[str, Any]) -> None:
        core.add_mesh(**mesh)

    def _load(self, overrides: list[str]):
        if self._path is not None:
            core = _clraster._Scene.load_file(self._path, overrides)
        else:
            core = _clraster._Scene.load_text(self._json, os.getcwd(), "<dict>", overrides)
        for mesh in getattr(self, "_meshes", []):
            self._add(core, mesh)
        return core


SceneLike = Union[Scene, Mapping[str, Any], PathLike]


class OutOfMemoryError(Error, MemoryError):
    """A render over its memory budget (found before it starts: the message
    names the largest buffer, its size, the budget and the knob that sizes it),
    or an allocation the OpenCL runtime or the host refused. ``needed`` and
    ``budget`` are bytes (0 when not known), ``code`` the OpenCL error code."""

    def __init__(self, message: str, needed: int = 0, budget: int = 0, code: int = 0):
        super().__init__(message)
        self.needed, self.budget, self.code = needed, budget, code


def _memory_limit(limit: Union[None, int, str]) -> int:
    """Bytes from an int or a size such as "512M" (K, M, G, T: binary multiples); 0 for None."""
    if limit is None:
        return 0
    if isinstance(limit, str):
        return _clraster.parse_memory_size(limit)
    if isinstance(limit, bool) or not isinstance(limit, int) or limit <= 0:
        raise ValueError(f"memory_limit must be a positive number of bytes or a size such as '512M', not {limit!r}")
    return limit


def _camera(camera: Mapping[str, Any]):
    """A camera dict in the scene format's ``camera`` form, checked by the loader."""
    doc = {"format": _FORMAT, "image": {"width": 1, "height": 1}, "camera": dict(camera)}
    return _clraster._Scene.load_text(json.dumps(doc), os.getcwd(), "<camera>", []).camera


class Renderer:
    """Renders scenes to numpy arrays, keeping programs and buffers between calls.

    device: None (CLRASTER_DEVICE or the first CPU device), "platform:device"
    or a substring of the device name. cache: keep compiled programs on disk
    (cache_dir overrides the default ~/.cache/clraster). oit_memory_mib caps the
    transparency fragment pool (default 2048). memory_limit (bytes, or a size such as "512M")
    caps what a render plans and grows to, host plus device: over it, render
    raises OutOfMemoryError before it starts. lanes (8 or 16; None: the width
    measured fastest, 16) and tile_height (8 or 16 rows; None: 16) shape the
    kernels' work (docs/performance.md): the images are the same either way.
    """

    def __init__(
        self,
        device: Optional[str] = None,
        cache: bool = True,
        cache_dir: Optional[PathLike] = None,
        oit_memory_mib: Optional[float] = None,
        memory_limit: Union[None, int, str] = None,
        lanes: Optional[int] = None,
        tile_height: Optional[int] = None,
    ):
        for name, value in (("lanes", lanes), ("tile_height", tile_height)):
            if value is not None and (isinstance(value, bool) or value not in (8, 16)):
                raise ValueError(f"{name} must be 8 or 16, not {value!r}")
        self._options = dict(
            device=device or "",
            disk_cache=bool(cache),
            cache_dir=os.fspath(cache_dir) if cache_dir else "",
            oit_memory_mib=2048.0 if oit_memory_mib is None else float(oit_memory_mib),
            memory_limit=_memory_limit(memory_limit),
            lanes=0 if lanes is None else int(lanes),
            tile_height=16 if tile_height is None else int(tile_height),
        )
        limit = self._options["memory_limit"]
        if limit and oit_memory_mib is not None and float(oit_memory_mib) * 2**20 > limit:
            raise ValueError("oit_memory_mib is above memory_limit: the node pool is a part of the budget")
        self._renderers: dict[str, Any] = {}  # one C++ renderer per AOV (its programs differ)
        self._current: Optional[Any] = None
        self._core("")  # the device is chosen (and can fail) here

    def _core(self, aov: str):
        if aov not in self._renderers:
            self._renderers[aov] = _clraster._Renderer(aov=aov, **self._options)
        return self._renderers[aov]

    def render(
        self,
        scene: SceneLike,
        width: Optional[int] = None,
        height: Optional[int] = None,
        samples: Optional[int] = None,
        aov: Optional[str] = None,
        quality: Optional[str] = None,
        overrides: Optional[Mapping[str, Any]] = None,
    ) -> np.ndarray:
        """The scene as an (H, W, 3) float32 array of linear colour (row 0 at the top).

        scene: a Scene, a dict in the scene format, or a scene file path.
        width/height/samples override image.width/height and render.samples;
        overrides maps JSON paths to values ({"render.samples": 4,
        "lights[0].shadow.method": "volume"}), applied before validation;
        quality is a preset (draft, balanced, exact) applied after them; aov a
        debug view (docs/aov.md) instead of the colour."""
        strings = _override_strings(overrides, width, height, samples)
        if not isinstance(scene, Scene):
            scene = Scene(scene) if isinstance(scene, Mapping) else Scene(os.fspath(scene))
        core_scene = scene._load(strings)
        if quality is not None:
            core_scene.apply_quality(quality)
        self._current = self._core(aov or "")
        self._current.prepare(core_scene)
        return self._current.render_frame()

    def render_frame(self, camera: Optional[Mapping[str, Any]] = None) -> np.ndarray:
        """The last rendered scene again, from ``camera`` (a dict in the scene
        format's camera form) or its own; nothing but the camera is uploaded."""
        if self._current is None:
            raise Error("render_frame: no scene rendered yet (call render first)")
        return self._current.render_frame(None if camera is None else _camera(camera))

    @property
    def stats(self) -> dict[str, Any]:
        """The last frame's statistics (schema STATS_SCHEMA, docs/stats.md): plan,
        per-stage device times, counters, compile times."""
        core = self._current or self._core("")
        return json.loads(core.stats_json())

    @property
    def device(self) -> str:
        return (self._current or self._core("")).device_description()


def devices() -> list[dict[str, Any]]:
    """Every OpenCL device: id ("platform:device"), platform, name, cpu, memory..."""
    return _clraster.devices()


def quality_presets() -> list[str]:
    return list(_clraster.quality_preset_names())


def compare(a, b, threshold: float = 1.5 / 255.0, flip: bool = False) -> dict[str, Any]:
    """Error metrics between two images: (H, W, C) arrays or image file paths.

    Keys follow `clraster compare`'s lines: rmse, psnr, max_abs, over_threshold
    (share of pixels whose max-channel error exceeds ``threshold``),
    pixels_over, ssim, nan_a/nan_b, inf_a/inf_b, and flip when asked for
    (NVIDIA FLIP through the flip-evaluator package: pip install clraster[flip])."""
    arrays = [read_image(x) if isinstance(x, (str, os.PathLike)) else np.asarray(x, dtype=np.float32) for x in (a, b)]
    for name, x in zip("ab", arrays):
        if x.ndim == 2:
            arrays["ab".index(name)] = x[:, :, None]
    if arrays[0].shape[:2] != arrays[1].shape[:2]:
        raise ValueError(f"image sizes differ: {arrays[0].shape[:2]} and {arrays[1].shape[:2]}")
    result = _clraster.compare_arrays(arrays[0], arrays[1], threshold)
    if flip:
        result["flip"] = _flip(arrays[0], arrays[1])
    return result


def read_image(path: PathLike) -> np.ndarray:
    """An image file (PNG, EXR, anything OpenImageIO reads) as (H, W, C) float32;
    8-bit values v become v / 255 (no gamma is undone)."""
    return _clraster.read_image(os.fspath(path))


def write_image(path: PathLike, image, srgb: bool = False) -> None:
    """Writes (H, W, C) floats (C 1..4) as the path's format: .exr/.hdr/.tif keep
    floats, .png stores round(255 * clamp(v, 0, 1)) (sRGB-encoded when srgb).
    Written whole or not at all: a failure leaves any old file as it was."""
    a = np.asarray(image, dtype=np.float32)
    if a.ndim == 2:
        a = a[:, :, None]
    _clraster.write_image(os.fspath(path), a, bool(srgb))


def _flip(a: np.ndarray, b: np.ndarray) -> float:
    try:
        import flip_evaluator
    except ImportError as e:
        raise Error("FLIP needs the flip-evaluator package: pip install clraster[flip]") from e
    rgb = [np.clip(x[:, :, :3] if x.shape[2] >= 3 else np.repeat(x[:, :, :1], 3, axis=2), 0, 1) for x in (a, b)]
    _, mean, _ = flip_evaluator.evaluate(rgb[0], rgb[1], "LDR")
    return float(mean)


__all__ = [
    "Error",
    "SceneError",
    "DeviceError",
    "OutOfMemoryError",
    "Scene",
    "Renderer",
    "devices",
    "quality_presets",
    "compare",
    "read_image",
    "write_image",
    "STATS_SCHEMA",
]
