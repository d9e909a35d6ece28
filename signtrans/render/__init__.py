"""Stage 5: offscreen OpenGL rendering through moderngl (the only package that touches GL)."""
