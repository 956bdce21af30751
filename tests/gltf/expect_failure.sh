#!/bin/sh
# expect_failure.sh PATTERN COMMAND...: passes when a glTF check rejects a defective file as it
# should: COMMAND exits 1 and prints a line matching the extended regex PATTERN. A skip (77)
# stays a skip; a pass, a crash or another reason fails, since then the check catches nothing.
[ $# -ge 2 ] || { echo "usage: expect_failure.sh PATTERN COMMAND..." >&2; exit 2; }
pattern=$1
shift
out=$("$@" 2>&1)
rc=$?
printf '%s\n' "$out"
[ $rc -eq 77 ] && exit 77
if [ $rc -eq 0 ]; then
  echo "FAIL: the check passed a file it must reject ($*)"
  exit 1
fi
line=$(printf '%s\n' "$out" | grep -E "^FAIL: .*($pattern)" | head -n 1)
if [ $rc -ne 1 ] || [ -z "$line" ]; then
  echo "FAIL: the check exited $rc without a FAIL line matching '$pattern' ($*)"
  exit 1
fi
echo "PASS: rejected as it should be: $line"
