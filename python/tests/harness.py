"""harness.py: tests/check.h's discipline in Python: each test prints one PASS or FAIL line for tests/run.sh."""
import sys
import traceback

_results = {"passed": 0, "failed": 0}


class Test:
    """with Test("name") as t: t.check(cond, "what"), ...  An exception inside
    fails the test (with its traceback) and the run goes on."""

    def __init__(self, name):
        self.name = name
        self.checks = 0
        self.failures = []

    def check(self, ok, what):
        self.checks += 1
        if not ok and len(self.failures) < 20:
            self.failures.append(what)
        elif not ok:
            self.failures.append(None)
        return ok

    def equal(self, got, want, what):
        return self.check(got == want, "%s: got %r, want %r" % (what, got, want))

    def close(self, got, want, tol, what):
        """|got - want| <= tol |want| (tol > 0 stated by the caller)."""
        ok = abs(got - want) <= tol * abs(want)
        return self.check(ok, "%s: got %r, want %r (relative tolerance %g)" % (what, got, want, tol))

    def raises(self, exc, fn, what, check=None):
        """fn() raises exc (and check(e) holds, when given)."""
        try:
            fn()
        except exc as e:
            if check is not None:
                return self.check(check(e), "%s: raised %s but %r" % (what, type(e).__name__, e))
            return self.check(True, what)
        except Exception as e:
            return self.check(False, "%s: raised %s (%s), want %s" % (what, type(e).__name__, e, exc.__name__))
        return self.check(False, "%s: no exception, want %s" % (what, exc.__name__))

    def __enter__(self):
        return self

    def __exit__(self, et, ev, tb):
        if et is not None:
            self.failures.append("exception: %s" % "".join(traceback.format_exception(et, ev, tb)).rstrip())
        if self.failures:
            print("FAIL: python: %s (%d of %d checks failed)" % (self.name, len(self.failures), self.checks))
            for f in self.failures[:10]:
                if f is not None:
                    print("  " + f.replace("\n", "\n  "))
            _results["failed"] += 1
        else:
            print("PASS: python: %s (%d checks)" % (self.name, self.checks))
            _results["passed"] += 1
        sys.stdout.flush()
        return et is not None and issubclass(et, Exception)


def summary():
    return 1 if _results["failed"] else 0
