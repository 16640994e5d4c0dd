#!/usr/bin/env python3
"""Compares two JSON outputs of mrm-ftc, ignoring what changes from run to run or checkout to
checkout: wall times, the provenance block, and absolute paths (compared by their last two
components). Exit 0 when equal. Used by scripts/compare_outputs.sh."""
import json
import sys

IGNORED = {"wall_time_s", "provenance", "wall_s", "elapsed_s"}


def norm(x):
    if isinstance(x, dict):
        return {k: norm(v) for k, v in x.items() if k not in IGNORED}
    if isinstance(x, list):
        return [norm(v) for v in x]
    if isinstance(x, str) and x.startswith("/"):
        return "/".join(x.split("/")[-2:])
    return x


def main():
    with open(sys.argv[1]) as f:
        a = json.load(f)
    with open(sys.argv[2]) as f:
        b = json.load(f)
    if norm(a) != norm(b):
        sys.exit(1)


if __name__ == "__main__":
    main()
