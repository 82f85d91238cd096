"""_handle.py: a C handle owned by one Python object: freed exactly once, never while a call is using it."""
import threading


class Handle:
    """Owns a C pointer and its free function.

    Calls that only read the object (a scene's evaluations) run under
    shared(): several threads at once.  Calls that change it (re-planning a
    scene, stepping a simulation) and close() run under exclusive(): they
    wait for the readers to leave and keep everyone else out, so that
    Python code can never make the library free or re-plan an object that
    another thread is using.  The library releases the GIL inside every
    call (ctypes), so shared calls do run in parallel.  A waiting exclusive
    call holds new shared calls back, so that a stream of readers cannot
    starve it."""

    def __init__(self, ptr, free, what):
        self._ptr = ptr
        self._free = free
        self._what = what
        self._lock = threading.Lock()
        self._idle = threading.Condition(self._lock)
        self._readers = 0
        self._waiting = 0  # exclusive calls waiting for the readers to leave

    def _closed(self):
        return ValueError("sphstab: the %s is closed" % self._what)

    def shared(self, fn, *args):
        """fn(ptr, *args) with the pointer held open."""
        with self._lock:
            while self._waiting:
                self._idle.wait()
            if self._ptr is None:
                raise self._closed()
            self._readers += 1
            ptr = self._ptr
        try:
            return fn(ptr, *args)
        finally:
            with self._lock:
                self._readers -= 1
                if self._readers == 0 and self._waiting:
                    self._idle.notify_all()

    def _wait_readers(self):
        """With the lock held: wait until no shared call runs."""
        if not self._readers:
            return  # nobody to wait for, so no reader was held back either
        self._waiting += 1
        try:
            while self._readers:
                self._idle.wait()
        finally:
            self._waiting -= 1
            self._idle.notify_all()  # the readers held back while waiting

    def exclusive(self, fn, *args):
        """fn(ptr, *args) alone."""
        with self._lock:
            self._wait_readers()
            if self._ptr is None:
                raise self._closed()
            return fn(self._ptr, *args)

    def close(self):
        """Free the C object (once; later calls raise ValueError)."""
        with self._lock:
            self._wait_readers()
            ptr, self._ptr = self._ptr, None
        if ptr is not None:
            self._free(ptr)

    @property
    def closed(self):
        return self._ptr is None

    def __del__(self):
        # No other reference exists here, so no call can be running.
        ptr = getattr(self, "_ptr", None)
        if ptr is not None:
            self._ptr = None
            try:
                self._free(ptr)
            except Exception:  # interpreter shutdown: the library may be gone
                pass
