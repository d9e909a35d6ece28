"""The one place where signtrans creates an OpenGL context.

Rendering is headless: an EGL standalone context (Mesa's llvmpipe on a machine without a GPU,
the vendor driver where there is one). Nothing else in the project calls
``moderngl.create_context``; a caller that needs GL asks this module, and the error for a
machine without usable EGL says what to install.

It is also where Mesa's on-disk shader cache is checked, because Mesa reads its settings from
the environment when the context's screen is created. Mesa 22.3 (Debian 12) keeps the cache's
index as a 1.3 MB memory-mapped file that it grows with ``ftruncate`` (it is built without
``posix_fallocate``): on a full disk the first write into a page of it kills the process with
SIGBUS. So where Mesa's cache folder cannot be written or has too little room, the cache is
switched off (``MESA_SHADER_CACHE_DISABLE``) for the context, and the skip is reported.
"""

from __future__ import annotations

import os
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

from ..cache import free_bytes, report_skipped
from ..errors import RenderError

__all__ = ["create_context", "mesa_cache_dir", "mesa_cache_problem", "DEFAULT_GL_VERSION",
           "SYSTEM_PACKAGES", "MESA_INDEX_BYTES", "MESA_MIN_FREE_BYTES", "EglDevice",
           "egl_devices", "choose_device", "context_device"]

#: OpenGL core version the shaders are written for (GLSL 330).
DEFAULT_GL_VERSION = 330

#: Debian/Ubuntu packages that provide headless EGL with a software fallback.
SYSTEM_PACKAGES = "libegl1 libegl-mesa0 libgl1-mesa-dri libgbm1"


#: Mesa's multi-file cache index: a 64-bit size counter and 65536 keys of 20 bytes (disk_cache).
MESA_INDEX_BYTES = 8 + 65536 * 20
#: Free room below which Mesa's shader cache is switched off, besides what its index still
#: needs: the index is written through a memory map long after this check, so the margin is
#: what keeps another writer filling the disk in between from turning into SIGBUS.
MESA_MIN_FREE_BYTES = 16 * 1024 * 1024

_TRUE = ("1", "true", "yes", "y")  # what Mesa's env_var_as_boolean reads as true


def _mesa_flag(environ, name: str) -> bool:
    return environ.get(name, "").strip().lower() in _TRUE


def mesa_cache_dir(environ=None) -> Path | None:
    """The folder Mesa would put its shader cache in, as Mesa 22.3's ``disk_cache`` finds it
    (``None`` where it finds none, which leaves the cache off anyway).

    Args:
        environ: the environment to read (default ``os.environ``).
    """
    env = os.environ if environ is None else environ
    if _mesa_flag(env, "MESA_DISK_CACHE_SINGLE_FILE"):
        name = "mesa_shader_cache_sf"
    elif _mesa_flag(env, "MESA_DISK_CACHE_DATABASE"):
        name = "mesa_shader_cache_db"
    else:
        name = "mesa_shader_cache"
    base = env.get("MESA_SHADER_CACHE_DIR") or env.get("MESA_GLSL_CACHE_DIR") \
        or env.get("XDG_CACHE_HOME")
    if base:
        return Path(base) / name
    try:  # Mesa asks the password database, not $HOME
        import pwd

        return Path(pwd.getpwuid(os.getuid()).pw_dir) / ".cache" / name
    except (ImportError, KeyError, OSError):
        return None


def mesa_cache_problem(environ=None) -> str | None:
    """Why Mesa's shader cache must be switched off for a context created now, or ``None``
    when it is safe to use (or already off).

    Args:
        environ: the environment to read (default ``os.environ``).
    """
    env = os.environ if environ is None else environ
    if _mesa_flag(env, "MESA_SHADER_CACHE_DISABLE") or _mesa_flag(env, "MESA_GLSL_CACHE_DISABLE"):
        return None  # the user switched it off already
    folder = mesa_cache_dir(env)
    if folder is None:
        return None
    index = folder / "index"
    unallocated = MESA_INDEX_BYTES
    try:
        st = index.stat()
    except OSError:
        pass  # no index yet: Mesa creates it, all of it to be allocated
    else:
        if not os.access(index, os.W_OK):
            return f"{index} cannot be written"
        # Pages of the index that are already on disk need no room when Mesa writes them.
        unallocated = max(0, MESA_INDEX_BYTES - st.st_blocks * 512)
    free = free_bytes(folder)
    if free is None:
        return f"{folder} cannot be written"
    if free < unallocated + MESA_MIN_FREE_BYTES:
        return f"only {free // 1024} KiB free under {folder}"
    return None


def _install_hint() -> str:
    return (
        "install the EGL/Mesa system packages (Debian/Ubuntu: "
        f"apt-get install {SYSTEM_PACKAGES}; Fedora: dnf install mesa-libEGL mesa-dri-drivers)"
    )


@dataclass(frozen=True)
class EglDevice:
    """One EGL device, as ``eglQueryDevicesEXT`` lists it (moderngl's ``device_index``).

    Attributes:
        index: its place in EGL's list.
        extensions: its device extensions (``EGL_EXT_device_drm``, ``EGL_MESA_device_software``…).
        drm_file: its DRM device file (``/dev/dri/card0``), or ``""`` for none.
    """

    index: int
    extensions: frozenset[str]
    drm_file: str = ""

    @property
    def software(self) -> bool:
        """Mesa's software rasteriser (llvmpipe) rather than a GPU."""
        return "EGL_MESA_device_software" in self.extensions

    def describe(self) -> str:
        kind = "software" if self.software else "hardware"
        return f"EGL device {self.index} ({kind}{', ' + self.drm_file if self.drm_file else ''})"


_EGL_EXTENSIONS = 0x3055
_EGL_DRM_DEVICE_FILE_EXT = 0x3233


def egl_devices() -> list[EglDevice]:
    """The machine's EGL devices, in EGL's order; empty when EGL or its device enumeration
    (``EGL_EXT_device_enumeration``) is missing. A few milliseconds: no context is made."""
    import ctypes
    import ctypes.util

    name = ctypes.util.find_library("EGL") or "libEGL.so.1"
    try:
        egl = ctypes.CDLL(name)
    except OSError:
        return []
    get_proc = egl.eglGetProcAddress
    get_proc.restype = ctypes.c_void_p
    get_proc.argtypes = [ctypes.c_char_p]
    query_devices = get_proc(b"eglQueryDevicesEXT")
    query_string = get_proc(b"eglQueryDeviceStringEXT")
    if not query_devices or not query_string:
        return []
    query_devices = ctypes.CFUNCTYPE(ctypes.c_uint, ctypes.c_int, ctypes.POINTER(ctypes.c_void_p),
                                     ctypes.POINTER(ctypes.c_int))(query_devices)
    query_string = ctypes.CFUNCTYPE(ctypes.c_char_p, ctypes.c_void_p, ctypes.c_int)(query_string)
    count = ctypes.c_int(0)
    if not query_devices(0, None, ctypes.byref(count)) or count.value <= 0:
        return []
    handles = (ctypes.c_void_p * count.value)()
    if not query_devices(count.value, handles, ctypes.byref(count)):
        return []
    out = []
    for i in range(count.value):
        ext = (query_string(handles[i], _EGL_EXTENSIONS) or b"").decode("ascii", "replace")
        drm = b""
        if "EGL_EXT_device_drm" in ext:
            drm = query_string(handles[i], _EGL_DRM_DEVICE_FILE_EXT) or b""
        out.append(EglDevice(i, frozenset(ext.split()), drm.decode("utf-8", "replace")))
    return out


def choose_device(devices: list[EglDevice]) -> EglDevice | None:
    """The device to render on: the first hardware one (a GPU) if there is one, else the
    first device; None when there are none (EGL's default display then)."""
    for d in devices:
        if not d.software:
            return d
    return devices[0] if devices else None


def context_device(ctx) -> str:
    """Which EGL device a context from :func:`create_context` renders on, in words
    (``"EGL device 1 (hardware, /dev/dri/renderD128)"``; ``"EGL's default device"`` where
    EGL could not list its devices)."""
    extra = getattr(ctx, "extra", None)
    return (extra or {}).get("signtrans_device", "EGL's default device")


def _mark(ctx, device: str):
    # moderngl's Context.extra is the slot for the caller's own data.
    try:
        ctx.extra = dict(getattr(ctx, "extra", None) or {}, signtrans_device=device)
    except AttributeError:  # not a moderngl context (a test's stand-in)
        pass
    return ctx


def create_context(*, require: int = DEFAULT_GL_VERSION, device_index: int | None = None,
                   devices: Callable[[], list[EglDevice]] | None = None):
    """A new headless moderngl context (EGL, standalone).

    Args:
        require: the minimum OpenGL version as ``major * 100 + minor * 10`` (330 = GL 3.3).
        device_index: the EGL device to use; defaults to ``SIGNTRANS_EGL_DEVICE`` from the
            environment, else the first hardware device (a GPU) that gives a context, else
            the first device (Mesa's llvmpipe on a machine without a GPU).
        devices: lists the EGL devices (default :func:`egl_devices`; tests pass fakes).

    Returns:
        a ``moderngl.Context``; release it with ``ctx.release()`` when done.

    Raises:
        RenderError: moderngl is not installed, no EGL context can be created, or the driver
            offers an older OpenGL than ``require``; the message says what to install.
    """
    try:
        import moderngl
    except ImportError as exc:
        raise RenderError(f"moderngl is not installed ({exc}); pip install moderngl") from None
    kwargs: dict = {"standalone": True, "backend": "egl", "require": require}
    if device_index is None:
        env = os.environ.get("SIGNTRANS_EGL_DEVICE")
        if env:
            try:
                device_index = int(env)
            except ValueError:
                raise RenderError(
                    f"SIGNTRANS_EGL_DEVICE={env!r} is not a device number"
                ) from None
    chosen = None
    if device_index is None:
        listed = (devices or egl_devices)()
        chosen = choose_device(listed)
        if chosen is not None and not chosen.software:
            ctx = _try_device(moderngl, kwargs, chosen)
            if ctx is not None:
                return ctx
            # A GPU whose driver cannot give a GL 3.3 context: the software device will do.
            report_skipped(f"{chosen.describe()} gives no OpenGL {require // 100}."
                           f"{require % 100 // 10} context; rendering on the CPU")
            chosen = next((d for d in listed if d.software), None)
        if chosen is not None:
            kwargs["device_index"] = chosen.index
    else:
        chosen = EglDevice(device_index, frozenset())
        kwargs["device_index"] = device_index
    ctx = _create(moderngl, kwargs, require)
    return _mark(ctx, f"EGL device {device_index}" if device_index is not None
                 else chosen.describe() if chosen is not None else "EGL's default device")


def _try_device(moderngl, kwargs: dict, device: EglDevice):
    """A context on ``device``, or None if its driver refuses one."""
    try:
        ctx = _create(moderngl, dict(kwargs, device_index=device.index), kwargs["require"])
    except RenderError:
        return None
    return _mark(ctx, device.describe())


def _create(moderngl, kwargs: dict, require: int):
    problem = mesa_cache_problem()
    saved = os.environ.get("MESA_SHADER_CACHE_DISABLE")
    if problem is not None:
        report_skipped(f"Mesa's shader cache is off for this run ({problem}); shaders are "
                       "compiled every time")
        os.environ["MESA_SHADER_CACHE_DISABLE"] = "true"
    try:
        ctx = moderngl.create_context(**kwargs)
    except Exception as exc:  # moderngl raises plain Exception for every EGL failure
        detail = " ".join(str(exc).split()) or type(exc).__name__
        offered = _offered_version(moderngl, kwargs)
        if offered is not None:
            raise RenderError(
                f"the OpenGL driver offers version {offered // 100}.{offered % 100 // 10}, "
                f"signtrans needs {require // 100}.{require % 100 // 10}; {_install_hint()}"
            ) from None
        raise RenderError(
            f"cannot create a headless OpenGL (EGL) context: {detail}; {_install_hint()}"
        ) from None
    finally:
        # Mesa has read it by now; the caller's environment (and its child processes) keep
        # their own setting.
        if problem is not None:
            if saved is None:
                os.environ.pop("MESA_SHADER_CACHE_DISABLE", None)
            else:
                os.environ["MESA_SHADER_CACHE_DISABLE"] = saved
    return ctx


def _offered_version(moderngl, kwargs: dict) -> int | None:
    """The driver's GL version when a context without a version floor works, else None.

    EGL reports a too-high ``require`` with the same opaque error as a missing driver; a
    second, unconstrained attempt tells the two apart.
    """
    try:
        probe = moderngl.create_context(**{k: v for k, v in kwargs.items() if k != "require"})
    except Exception:
        return None
    try:
        return int(probe.version_code)
    finally:
        probe.release()
