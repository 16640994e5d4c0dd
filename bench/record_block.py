#!/usr/bin/python3
"""Writes a measurement into a doc: replaces what stands between "<!-- begin LABEL -->" and
"<!-- end LABEL -->" in FILE with REPORT's text, dated and naming the script that measured it.
Usage: record_block.py FILE LABEL REPORT SCRIPT  (bench/campaign_overhead.sh, bench/compare_builds.sh)"""
import datetime
import os
import sys

path, label, report, script = sys.argv[1:]
begin, end = f"<!-- begin {label} -->", f"<!-- end {label} -->"
text = open(path).read()
if begin not in text or end not in text:
    sys.exit(f"record_block.py: {path} has no {begin} ... {end} block")
day = datetime.datetime.now(datetime.timezone.utc).strftime("%Y-%m-%d")
block = (f"{begin}\nMeasured {day} on {os.cpu_count()} cores (written by {script}):\n\n"
         f"```\n{open(report).read().rstrip()}\n```\n{end}")
head, rest = text.split(begin, 1)
open(path, "w").write(head + block + rest.split(end, 1)[1])
