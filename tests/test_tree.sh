#!/bin/sh
# test_tree.sh: tests/run.sh fails a run that leaves a file git neither
# tracks nor ignores, and only then.  In a scratch git repository with the
# project's run.sh and a .gitignore of /build/: a test that writes only
# under build/ passes; one that writes stray.txt at the top or in a new
# directory fails, naming the file; an untracked file that was there before
# the run is not counted.
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
ok=1
fail() { echo "FAIL: $1"; ok=0; }
command -v git > /dev/null 2>&1 || { echo "FAIL: git is needed"; exit 1; }
r=$tmp/repo
mkdir -p "$r/tests"
cp tests/run.sh "$r/tests/"
printf '/build/\n' > "$r/.gitignore"
printf '#!/bin/sh\nmkdir -p build && echo x > build/out && echo "PASS: writes under build/"\n' > "$r/tests/clean.sh"
printf '#!/bin/sh\necho x > stray.txt && echo "PASS: writes stray.txt"\n' > "$r/tests/stray.sh"
printf '#!/bin/sh\nmkdir -p docs/new && echo x > docs/new/f.png && echo "PASS: writes docs/new/f.png"\n' > "$r/tests/deep.sh"
(cd "$r" && git init -q . && git add . && git -c user.name=t -c user.email=t@t commit -q -m init) ||
  { echo "FAIL: git init in $r"; exit 1; }
run() { (cd "$r" && sh tests/run.sh "$@") > "$tmp/out" 2>&1; }

run tests/clean.sh || fail "a test writing under build/ (ignored) failed: $(cat "$tmp/out")"
if run tests/stray.sh; then
  fail "a test leaving stray.txt passed: $(cat "$tmp/out")"
elif ! grep -q '^FAIL: the tests left files that git neither tracks nor ignores: stray.txt' "$tmp/out"; then
  fail "no FAIL line naming stray.txt: $(cat "$tmp/out")"
fi
# stray.txt is now there before the next run: not counted again.
run tests/clean.sh || fail "an untracked file from before the run was counted: $(cat "$tmp/out")"
if run tests/deep.sh || ! grep -q 'docs/new/f.png' "$tmp/out"; then
  fail "a test leaving docs/new/f.png was not caught: $(cat "$tmp/out")"
fi
[ $ok = 1 ] && echo "PASS: run.sh fails a run that leaves files git neither tracks nor ignores (top level, new directory), not one that writes under an ignored build/"
