#!/usr/bin/env python3
"""Checks that a newer episodes.csv only ADDS columns: every column of OLD is in NEW with the same
name and byte-identical values, row for row (issue 21: the benchmark's measures were added as new
columns). Prints the added columns. Exit 1 on any difference.

Usage: bench/compare_episode_columns.py OLD/episodes.csv NEW/episodes.csv
"""
import csv
import sys


def main(old_path: str, new_path: str) -> int:
    with open(old_path, newline="") as f:
        old = list(csv.reader(f))
    with open(new_path, newline="") as f:
        new = list(csv.reader(f))
    if len(old) != len(new):
        print(f"{len(old) - 1} rows in {old_path}, {len(new) - 1} in {new_path}")
        return 1
    at = {name: k for k, name in enumerate(new[0])}
    missing = [c for c in old[0] if c not in at]
    if missing:
        print(f"columns of {old_path} missing in {new_path}: {missing}")
        return 1
    order = [at[c] for c in old[0]]
    if order != sorted(order):
        print("the old columns are not in their old relative order")
        return 1
    for r, (a, b) in enumerate(zip(old[1:], new[1:]), start=2):
        for k, name in enumerate(old[0]):
            if a[k] != b[at[name]]:
                print(f"line {r}, column {name}: {a[k]!r} became {b[at[name]]!r}")
                return 1
    added = [c for c in new[0] if c not in set(old[0])]
    print(f"{len(old) - 1} rows: all {len(old[0])} old columns byte-identical; {len(added)} added: {', '.join(added)}")
    return 0


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    sys.exit(main(sys.argv[1], sys.argv[2]))
