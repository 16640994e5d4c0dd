#!/usr/bin/python3
"""Writes a measurement into a doc: replaces what stands between "<!-- begin LABEL -->" and
"<!-- end LABEL -->" in FILE with REPORT's text, dated and naming the script that measured it, and
seals the end marker with the text's digest (scripts/doc_seal.py: ctest doc_seals fails when the
block is then edited by hand).
When FILE holds the table of bench/performance_summary.py (docs/performance.md's Summary), the
table is written again from the blocks, so that it never lags behind one.
Usage: record_block.py FILE LABEL REPORT SCRIPT  (bench/campaign_overhead.sh, bench/compare_builds.sh)"""
import datetime
import os
import re
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))), "scripts"))
import doc_seal  # noqa: E402

path, label, report, script = sys.argv[1:]
begin = f"<!-- begin {label} -->"
end = re.compile(r"<!-- end " + re.escape(label) + r"(?: sha256=[0-9a-f]+)? -->")
text = open(path).read()
if begin not in text or not end.search(text, text.find(begin) + 1):
    sys.exit(f"record_block.py: {path} has no {begin} ... <!-- end {label} --> block")
day = datetime.datetime.now(datetime.timezone.utc).strftime("%Y-%m-%d")
body = (f"Measured {day} on {os.cpu_count()} cores (written by {script}):\n\n"
        f"```\n{open(report).read().rstrip()}\n```\n")
head, rest = text.split(begin, 1)
tail = rest[end.search(rest).end():]
open(path, "w").write(f"{head}{begin}\n{body}<!-- end {label} sha256={doc_seal.digest(body)} -->{tail}")
if "<!-- begin performance_summary.py -->" in open(path).read():
    import subprocess
    summary = os.path.join(os.path.dirname(os.path.abspath(__file__)), "performance_summary.py")
    sys.exit(subprocess.call([sys.executable, summary, "write", path]))
