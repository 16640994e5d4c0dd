#!/usr/bin/env python3
"""Seals on the generated text of the docs, so that a hand edit turns ctest doc_seals red.

CI reruns the cheap groups of docs/figures/sources.yaml and compares (scripts/doc_figures.py);
what it cannot rerun in its time (the fair comparison, the firmware figures, the benchmark's
scorecards, the machine-dependent measurements of bench/record_block.py) carries a seal instead:
the first 16 hex digits of the SHA-256 of the generated text, written by the script that wrote the
text, in the marker that closes it:
    <!-- end generated: NAME sha256=H -->         a fragment (scripts/doc_numbers.py)
    <!-- end LABEL sha256=H -->                   a measurement block (bench/record_block.py)
    <!-- sealed sha256=H ... -->                  the last line of a doc a script writes whole
                                                  (H covers every line above it)
A seal is a guard against edits by hand, not against a new run: whoever reruns the script gets a
new seal with the new text. Whether the run is still current is another check (ci groups are
rerun; docs/embedded.md records the firmware images it measured, scripts/doc_figures.py).

Usage:
  doc_seal.py check [--root DIR]   fails (exit 1) on a generated region without a seal or whose
                                   text no longer has its seal's digest; DIR defaults to the
                                   source tree (the red test checks an edited copy)
"""
import hashlib
import os
import re
import sys

HERE = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))

FRAGMENT = re.compile(r"<!-- generated: ([a-z0-9_]+) \(.*?\) -->\n(.*?)<!-- end generated: \1(?: sha256=([0-9a-f]+))? -->",
                      re.S)
BLOCK = re.compile(r"<!-- begin ([^>\n]+?) -->\n(.*?)<!-- end \1(?: sha256=([0-9a-f]+))? -->", re.S)
WHOLE = re.compile(r"\n<!-- sealed sha256=([0-9a-f]+)[^\n]*-->\n?\Z")


def digest(text):
    return hashlib.sha256(text.encode("utf-8")).hexdigest()[:16]


def seal_whole(text, script):
    """TEXT (a whole doc) with its seal line appended, naming SCRIPT that wrote it."""
    text = text.rstrip("\n") + "\n"
    return text + (f"<!-- sealed sha256={digest(text)}: written by {script}; "
                   "ctest doc_seals fails when the text above is edited by hand -->\n")


def whole_seal_valid(text):
    """None when TEXT has no seal line, else whether the line's digest is that of the text above it."""
    m = WHOLE.search(text)
    return None if m is None else m.group(1) == digest(text[:m.start() + 1])


def docs_of(root):
    docs = ["README.md"] + ["docs/" + f for f in sorted(os.listdir(os.path.join(root, "docs"))) if f.endswith(".md")]
    return [d for d in docs if os.path.isfile(os.path.join(root, d))]


def whole_docs(root):
    """{doc: group} for the docs sources.yaml says a group's command writes whole."""
    import yaml  # here, so that bench/record_block.py needs no PyYAML
    with open(os.path.join(root, "docs", "figures", "sources.yaml")) as f:
        groups = yaml.safe_load(f)["groups"]
    return {d: n for n, g in groups.items() for d in (g.get("docs") or [])}


def problems(root):
    found = []
    whole = whole_docs(root)
    for doc in docs_of(root):
        with open(os.path.join(root, doc), encoding="utf-8") as f:
            text = f.read()
        for kind, pattern in (("fragment", FRAGMENT), ("block", BLOCK)):
            for m in pattern.finditer(text):
                name, body, seal = m.group(1), m.group(2), m.group(3)
                line = text.count("\n", 0, m.start()) + 1
                if seal is None:
                    found.append(f"{doc}:{line}: the generated {kind} {name} has no seal (regenerate it with its script)")
                elif seal != digest(body):
                    found.append(f"{doc}:{line}: the generated {kind} {name} was edited after its script wrote it "
                                 "(regenerate it; do not edit generated text by hand)")
        valid = whole_seal_valid(text)
        if doc in whole and valid is None:
            found.append(f"{doc}: has no seal line; group {whole[doc]} writes it whole (rerun that group's command)")
        elif valid is False:
            found.append(f"{doc}: was edited after its script wrote it (rerun group {whole.get(doc, '?')}'s command)")
    return found


def main(argv):
    if len(argv) < 2 or argv[1] != "check" or len(argv) not in (2, 4) or (len(argv) == 4 and argv[2] != "--root"):
        print(__doc__, file=sys.stderr)
        return 64
    root = argv[3] if len(argv) == 4 else HERE
    found = problems(root)
    for p in found:
        print(f"FAIL {p}")
    print(f"doc_seal: {len(docs_of(root))} docs, {'all sealed' if not found else str(len(found)) + ' problem(s)'}")
    return 1 if found else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
