"""Stage 5: offscreen OpenGL rendering through moderngl (the only package that touches GL).

``Renderer(model, width, height, camera=…)`` draws a skinned avatar to numpy frames;
``camera.Camera`` holds the presets and framing (pure numpy); ``context.create_context`` is the
single place a GL context is made. moderngl itself is imported only when a context is created.
"""

from __future__ import annotations

from .camera import Camera
from .renderer import DEFAULT_BACKGROUND, Renderer, parse_background

__all__ = ["Camera", "Renderer", "DEFAULT_BACKGROUND", "parse_background"]
