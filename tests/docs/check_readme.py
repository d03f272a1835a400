#!/usr/bin/env python3
"""The README stays short and true: at most 250 lines (details live in docs/), every relative
link names a file of the repository, and its map names every top-level folder of the tree (and
none that is not). Usage: check_readme.py REPOSITORY"""
import os
import re
import subprocess
import sys

MAX_LINES = 250
root = sys.argv[1]
text = open(os.path.join(root, "README.md"), encoding="utf-8").read()
lines = text.splitlines()
files = set(subprocess.check_output(["git", "-C", root, "ls-files"], text=True).split())
fail = []

if len(lines) > MAX_LINES:
    fail.append(f"README.md has {len(lines)} lines, more than {MAX_LINES}: move details to docs/")

for target in re.findall(r"\]\(([^)\s]+)\)", text):
    path = target.split("#")[0]
    if not path or re.match(r"[a-z]+:", path):  # an anchor here, or a URL
        continue
    if path not in files and not any(f.startswith(path.rstrip("/") + "/") for f in files):
        fail.append(f"README.md links to {target}, which is not in the repository")

layout = re.search(r"## Layout\n.*?```\n(.*?)```", text, re.S)
if not layout:
    fail.append("README.md has no map (a ```block``` under ## Layout)")
else:
    named = set(re.findall(r"^([\w-]+)/", layout.group(1), re.M))
    top = {f.split("/")[0] for f in files if "/" in f and not f.startswith(".")}
    for folder in sorted(top - named):
        fail.append(f"the README's map does not name {folder}/")
    for folder in sorted(named - top):
        fail.append(f"the README's map names {folder}/, which is not in the tree")

for f in fail:
    print("FAIL " + f)
print(f"README.md: {len(lines)} lines, {len(fail)} problem(s)")
sys.exit(1 if fail else 0)
