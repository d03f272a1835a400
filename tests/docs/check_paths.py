#!/usr/bin/env python3
"""Nothing in the tree refers to a file that is not in it: every repository path named in a
tracked file (docs, comments, scripts) names a file or folder of the repository, or the stem of
one (`learn/tflite/gemm` for gemm.hpp and gemm.cpp; `bench/http_load`, the program built from
http_load.cpp). Words that only look like paths are listed below with the reason.
Usage: check_paths.py REPOSITORY"""
import os
import re
import subprocess
import sys

root = sys.argv[1]
NOT_PATHS = {
    "bench/pick": "a skill name (library bench, skill pick)",
    "core/imgproc/imgcodecs": "OpenCV's modules",
    "examples/NN_name.cpp": "a pattern",
    "tests/data/hands/oracle_": "a file-name prefix (refresh_oracle.sh writes oracle_*.json)",
}
SKIP = ("tests/fuzz/corpus/", "tests/fuzz/regressions/", "tests/data/")
TOP = r"(?:core|learn|storage|server|client|sim|schema|docs|tests|bench|docker|scripts|examples|cmake)"
# A path starts a word. After a variable (${CMAKE_CURRENT_SOURCE_DIR}/docs/...) its base is not
# known here, so such paths are left to the build, which fails on a missing one.
pattern = re.compile(r"(?<![\w./-])(" + TOP + r"/[\w./-]*\w)")

files = subprocess.check_output(["git", "-C", root, "ls-files"], text=True).split()
names = set(files) | {os.path.dirname(f) for f in files}
for f in files:  # every folder on the way
    while f:
        f = os.path.dirname(f)
        names.add(f)

missing = {}
for f in files:
    if f.startswith(SKIP):
        continue
    try:
        text = open(os.path.join(root, f), encoding="utf-8").read()
    except (UnicodeDecodeError, IsADirectoryError, FileNotFoundError):
        continue
    for m in pattern.finditer(text):
        path = m.group(1).split("#")[0].rstrip(".")
        if path in names or path in NOT_PATHS or any(c in path for c in "*<>{}$"):
            continue
        if any(n.startswith(path + ".") for n in names):  # a stem: gemm -> gemm.cpp, http_load -> http_load.cpp
            continue
        missing.setdefault(path, set()).add(f)

for path, where in sorted(missing.items()):
    print(f"FAIL {path}: named in {', '.join(sorted(where))}, not in the repository")
print(f"{len(files)} files read, {len(missing)} missing path(s)")
sys.exit(1 if missing else 0)
