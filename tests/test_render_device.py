"""Which EGL device renders: a GPU when there is one, else Mesa's software device.

No GPU is lent to the machines that run these tests, so the choice is tested with fake
device lists and a fake ``moderngl.create_context``; the real enumeration is checked only
for what every machine has (at least llvmpipe, where GL works at all).
"""

from __future__ import annotations

import pytest

from signtrans.render import context
from signtrans.render.context import EglDevice, choose_device, context_device

SOFTWARE = frozenset({"EGL_MESA_device_software", "EGL_EXT_device_drm_render_node"})
GPU = frozenset({"EGL_EXT_device_drm", "EGL_EXT_device_drm_render_node", "EGL_NV_device_cuda"})


class FakeContext:
    def __init__(self, **kwargs):
        self.kwargs = kwargs
        self.extra = None


@pytest.fixture
def fake_gl(monkeypatch):
    moderngl = pytest.importorskip("moderngl")
    calls = []
    refuse: set[int] = set()

    def create(**kwargs):
        calls.append(kwargs.get("device_index"))
        if kwargs.get("device_index") in refuse:
            raise Exception("eglInitialize failed")  # what moderngl raises
        return FakeContext(**kwargs)

    monkeypatch.setattr(moderngl, "create_context", create)
    monkeypatch.setattr(context, "mesa_cache_problem", lambda: None)
    monkeypatch.delenv("SIGNTRANS_EGL_DEVICE", raising=False)
    return calls, refuse


def test_a_gpu_is_preferred_over_the_software_device():
    devices = [EglDevice(0, SOFTWARE), EglDevice(1, GPU, "/dev/dri/card0")]
    assert choose_device(devices).index == 1
    assert choose_device([EglDevice(0, GPU), EglDevice(1, SOFTWARE)]).index == 0
    assert choose_device([EglDevice(0, SOFTWARE)]).index == 0
    assert choose_device([]) is None


def test_the_context_is_made_on_the_gpu_and_says_so(fake_gl):
    calls, _ = fake_gl
    devices = [EglDevice(0, SOFTWARE), EglDevice(1, GPU, "/dev/dri/card0")]
    ctx = context.create_context(devices=lambda: devices)
    assert ctx.kwargs["device_index"] == 1 and calls == [1]
    assert context_device(ctx) == "EGL device 1 (hardware, /dev/dri/card0)"


def test_without_a_gpu_the_default_device_is_used(fake_gl):
    calls, _ = fake_gl
    ctx = context.create_context(devices=lambda: [EglDevice(0, SOFTWARE)])
    assert ctx.kwargs["device_index"] == 0 and calls == [0]
    assert context_device(ctx) == "EGL device 0 (software)"
    ctx = context.create_context(devices=lambda: [])  # no device enumeration at all
    assert "device_index" not in ctx.kwargs
    assert context_device(ctx) == "EGL's default device"


def test_a_gpu_that_refuses_a_context_falls_back_to_the_cpu(fake_gl, caplog):
    calls, refuse = fake_gl
    refuse.add(1)
    devices = [EglDevice(0, SOFTWARE), EglDevice(1, GPU, "/dev/dri/card0")]
    with caplog.at_level("WARNING", logger="signtrans.cache"):
        ctx = context.create_context(devices=lambda: devices)
    assert calls[0] == 1 and calls[-1] == 0  # (the GPU may be asked twice: its version)
    assert context_device(ctx) == "EGL device 0 (software)"
    assert any("rendering on the CPU" in r.getMessage() for r in caplog.records)


def test_an_explicit_device_wins(fake_gl, monkeypatch):
    calls, _ = fake_gl
    devices = [EglDevice(0, SOFTWARE), EglDevice(1, GPU)]
    monkeypatch.setenv("SIGNTRANS_EGL_DEVICE", "0")
    ctx = context.create_context(devices=lambda: devices)
    assert ctx.kwargs["device_index"] == 0 and context_device(ctx) == "EGL device 0"


def test_the_machine_lists_its_devices():
    devices = context.egl_devices()
    # Wherever EGL lists devices, each has an index in order and its extensions.
    assert [d.index for d in devices] == list(range(len(devices)))
    for d in devices:
        assert all(isinstance(e, str) and e.startswith("EGL_") for e in d.extensions)
