# pyasan.mk: make test-python-asan, the Python binding's tests and its randomised driver under ASan and UBSan.
#   The library is built with SANITIZE=1 (build/sanitize/libsphstab.so.2, with sphstab-map and
#   bench_pymap, which the tests run), then tests/test_python.sh and tests/test_python_fuzz.sh run
#   against it through tests/run.sh with B=build/sanitize: the scripts preload the sanitizer
#   runtimes into /usr/bin/python3 when the library carries them (ASAN_OPTIONS=detect_leaks=0: the
#   interpreter's own allocations are not ours).  A sanitizer report aborts the interpreter, which
#   the scripts report as a FAIL line, and run.sh fails the target on any FAIL line.  .ci/run runs
#   it after make test SANITIZE=1 (which runs the same scripts among all the others).
.PHONY: test-python-asan

test-python-asan:
	@$(MAKE) --no-print-directory SANITIZE=1 lib build/sanitize/sphstab-map build/sanitize/bench/bench_pymap
	@B=build/sanitize sh tests/run.sh tests/test_python.sh tests/test_python_fuzz.sh
