"""The handle base class every opaque C object (SgMesh, SgSurface, SgGrid, ...) will use."""

import ctypes
import gc

import pytest

from shellgrid._native import Handle


class CountingHandle(Handle):
    """A handle whose free function records the pointers it was given instead of calling C."""

    freed: list = []

    def _free(self, pointer):
        CountingHandle.freed.append(pointer.value)


@pytest.fixture(autouse=True)
def reset():
    CountingHandle.freed = []


def test_close_frees_once():
    h = CountingHandle(ctypes.c_void_p(0x1000))
    assert not h.closed
    h.close()
    h.close()
    assert h.closed and CountingHandle.freed == [0x1000]


def test_context_manager_frees_on_exit_and_on_error():
    with CountingHandle(ctypes.c_void_p(0x2000)) as h:
        assert not h.closed
    assert h.closed
    with pytest.raises(RuntimeError):
        with CountingHandle(0x3000):
            raise RuntimeError("boom")
    assert CountingHandle.freed == [0x2000, 0x3000]


def test_garbage_collection_frees():
    h = CountingHandle(0x4000)
    del h
    gc.collect()
    assert CountingHandle.freed == [0x4000]


def test_null_is_refused():
    with pytest.raises(ValueError, match="non-NULL"):
        CountingHandle(ctypes.c_void_p(None))
    gc.collect()
    assert CountingHandle.freed == []


def test_handle_passes_as_a_c_argument_until_closed():
    seen = []
    callback_type = ctypes.CFUNCTYPE(None, ctypes.c_void_p)
    c_function = callback_type(lambda p: seen.append(p))
    h = CountingHandle(0x5000)
    c_function(h)
    assert seen == [0x5000]
    h.close()
    with pytest.raises(ctypes.ArgumentError):
        c_function(h)


def test_real_free_function_is_looked_up_by_name(monkeypatch):
    """The default _free calls lib().<_free_function>(pointer)."""
    from shellgrid import _native

    calls = []

    class FakeLib:
        def sg_thing_free(self, pointer):
            calls.append(pointer.value)

    class ThingHandle(Handle):
        _free_function = "sg_thing_free"

    monkeypatch.setattr(_native, "lib", lambda: FakeLib())
    ThingHandle(0x6000).close()
    assert calls == [0x6000]
