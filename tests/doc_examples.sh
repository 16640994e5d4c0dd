#!/usr/bin/env bash
# The docs' example files are real files that run (issue 19, item 2): every fenced block after a
#   <!-- example: PATH (...) -->
# marker in README.md or docs/*.md is exactly the text of PATH (a copy cannot drift from its file);
# every scenario among them validates and runs, and each of its faults fires (its onset is inside
# the run, and from the onset on the applied torque of a loss_of_effectiveness joint is the
# command times 1 - fraction, before it the command itself); every robot file among them loads
# (export-mjcf). Every file under docs/examples/ must be shown by a doc.
# Usage: doc_examples.sh PATH/TO/mrm-ftc SOURCE_DIR SCRATCH_DIR
set -u
[[ $# -eq 3 ]] || { echo "usage: $0 PATH/TO/mrm-ftc SOURCE_DIR SCRATCH_DIR" >&2; exit 64; }
cli=$(realpath "$1") src=$(realpath "$2") scratch=$3
rm -rf "$scratch" && mkdir -p "$scratch" || exit 64
scratch=$(realpath "$scratch")
exec /usr/bin/python3 - "$cli" "$src" "$scratch" <<'PY'
import csv, os, re, subprocess, sys
cli, src, scratch = sys.argv[1:]
passed = failed = 0
def result(ok, name):
    global passed, failed
    print(("ok   " if ok else "FAIL ") + name)
    if ok: passed += 1
    else: failed += 1

marker = re.compile(r"<!-- example: (\S+) \(.*?\) -->\n```[a-z]*\n(.*?)```\n", re.S)
docs = ["README.md"] + ["docs/" + f for f in sorted(os.listdir(os.path.join(src, "docs"))) if f.endswith(".md")]
shown = {}
for doc in docs:
    with open(os.path.join(src, doc), encoding="utf-8") as f:
        text = f.read()
    n_markers = text.count("<!-- example: ")
    found = marker.findall(text)
    if n_markers:
        result(len(found) == n_markers, f"{doc}: every example marker is followed by a fenced block")
    for path, block in found:
        shown[path] = doc
        try:
            with open(os.path.join(src, path), encoding="utf-8") as f:
                same = f.read() == block
        except OSError:
            same = False
        result(same, f"{doc}: the block after the marker is exactly {path}")
for f in sorted(os.listdir(os.path.join(src, "docs", "examples"))):
    result(f"docs/examples/{f}" in shown, f"docs/examples/{f} is shown by a doc")

def run(*args):
    return subprocess.run([cli, *args], capture_output=True, text=True)

import yaml
for i, path in enumerate(sorted(shown)):
    full = os.path.join(src, path)
    with open(full) as f:
        d = yaml.safe_load(f)
    if "modules" in d or "urdf" in d:  # a robot file
        r = run("export-mjcf", full)
        result(r.returncode == 0 and "<mujoco" in r.stdout, f"{path}: loads (export-mjcf)")
        continue
    r = run("validate", full)
    result(r.returncode == 0, f"{path}: validates ({(r.stdout + r.stderr).strip()})")
    out = os.path.join(scratch, f"run{i}")
    r = run("simulate", full, "--out", out)
    result(r.returncode == 0, f"{path}: runs")
    if r.returncode != 0:
        continue
    with open(os.path.join(out, "trajectory.csv")) as f:
        rows = list(csv.reader(f))
    col = {n: k for k, n in enumerate(rows[0])}
    data = [[float(x) for x in row] for row in rows[1:]]
    for k, fault in enumerate(d.get("faults") or []):
        inside = fault["at"] < d["simulation"]["duration"]
        result(inside, f"{path}: faults[{k}] starts inside the run ({fault['at']} s < {d['simulation']['duration']} s)")
        if fault["type"] != "loss_of_effectiveness" or not inside:
            continue
        j, keep = fault["joint"], 1.0 - fault["fraction"]
        u, tau = col[f"u{j}"], col[f"tau{j}"]
        before = [row for row in data if row[0] < fault["at"] and row[u] != 0.0]
        after = [row for row in data if row[0] >= fault["at"] and row[u] != 0.0]
        fired = fault["fraction"] > 0 and bool(before) and bool(after) and all(row[tau] == row[u] for row in before) and all(
            abs(row[tau] - keep * row[u]) <= 1e-12 * abs(row[u]) for row in after)
        result(fired, f"{path}: faults[{k}] fires (tau{j} = u{j} before {fault['at']} s, {keep:g} u{j} from then on)")
print(f"doc_examples: {passed} passed, {failed} failed")
sys.exit(1 if failed else 0)
PY
