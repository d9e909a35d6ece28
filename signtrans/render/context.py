"""The one place where signtrans creates an OpenGL context.

Rendering is headless: an EGL standalone context (Mesa's llvmpipe on a machine without a GPU,
the vendor driver where there is one). Nothing else in the project calls
``moderngl.create_context``; a caller that needs GL asks this module, and the error for a
machine without usable EGL says what to install.
"""

from __future__ import annotations

import os

from ..errors import RenderError

__all__ = ["create_context", "DEFAULT_GL_VERSION", "SYSTEM_PACKAGES"]

#: OpenGL core version the shaders are written for (GLSL 330).
DEFAULT_GL_VERSION = 330

#: Debian/Ubuntu packages that provide headless EGL with a software fallback.
SYSTEM_PACKAGES = "libegl1 libegl-mesa0 libgl1-mesa-dri libgbm1"


def _install_hint() -> str:
    return (
        "install the EGL/Mesa system packages (Debian/Ubuntu: "
        f"apt-get install {SYSTEM_PACKAGES}; Fedora: dnf install mesa-libEGL mesa-dri-drivers)"
    )


def create_context(*, require: int = DEFAULT_GL_VERSION, device_index: int | None = None):
    """A new headless moderngl context (EGL, standalone).

    Args:
        require: the minimum OpenGL version as ``major * 100 + minor * 10`` (330 = GL 3.3).
        device_index: the EGL device to use; defaults to ``SIGNTRANS_EGL_DEVICE`` from the
            environment, else the first device (on a machine with several GPUs).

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
    if device_index is not None:
        kwargs["device_index"] = device_index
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
