#!/usr/bin/env python3
"""The figures the docs show, the numbers they quote, and the commands that make them
(docs/figures/sources.yaml; the numbers are written by scripts/doc_numbers.py between markers).

Usage:
  doc_figures.py check [--mrm-ftc BIN] [--listed-only] [GROUP...]
      Fails (exit 1) when a doc (README.md, docs/*.md) shows an image under docs/figures/ that
      sources.yaml does not list or that is not committed, or a listed figure is shown by no doc;
      then reruns every group marked `ci: true` into a scratch directory and fails unless each of
      its figures has the committed bytes and each of its number fragments the committed text
      (--listed-only: skip the reruns; GROUP...: rerun only these). A generated fragment that sources.yaml does not list, or
      a listed one without its markers, fails too.
  doc_figures.py update [--mrm-ftc BIN] GROUP...
      Reruns the groups' commands, copies their figures into docs/figures/ and rewrites their
      number fragments in the docs.
BIN defaults to build/mrm-ftc. Needs PyYAML (Debian python3-yaml); the reruns need what the
commands need (matplotlib, numpy).
"""
import filecmp
import hashlib
import os
import re
import shutil
import subprocess
import sys
import tempfile

import yaml

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import doc_numbers  # noqa: E402

HERE = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
FIGURES = os.path.join(HERE, "docs", "figures")


def shown_images():
    """{image path relative to docs/figures: [docs showing it]} for every image link of the docs."""
    docs = [os.path.join(HERE, "README.md")] + sorted(
        os.path.join(HERE, "docs", f) for f in os.listdir(os.path.join(HERE, "docs")) if f.endswith(".md"))
    shown = {}
    for doc in docs:
        with open(doc, encoding="utf-8") as f:
            text = f.read()
        for target in re.findall(r"!\[[^\]]*\]\(([^)\s]+)\)", text):
            path = os.path.normpath(os.path.join(os.path.dirname(doc), target))
            rel = os.path.relpath(path, FIGURES)
            shown.setdefault(rel, []).append(os.path.relpath(doc, HERE))
    return shown


def load_sources():
    with open(os.path.join(FIGURES, "sources.yaml")) as f:
        return yaml.safe_load(f)["groups"]


def doc_text(doc):
    with open(os.path.join(HERE, doc), encoding="utf-8") as f:
        return f.read()


def number_problems(groups):
    """Markers in the docs that sources.yaml does not list (or under another group), and listed
    fragments whose doc lacks their markers."""
    problems = []
    listed = {name: (n, doc) for n, g in groups.items() for name, doc in (g.get("numbers") or {}).items()}
    docs = ["README.md"] + ["docs/" + f for f in sorted(os.listdir(os.path.join(HERE, "docs"))) if f.endswith(".md")]
    for doc in docs:
        for name, group in doc_numbers.markers_in(doc_text(doc)):
            if name not in listed or listed[name] != (group, doc):
                problems.append(f"{doc} has a generated fragment {name} (group {group}) that docs/figures/sources.yaml "
                                "does not list there")
    for name, (group, doc) in listed.items():
        if doc_numbers.fragment_span(doc_text(doc), name) is None:
            problems.append(f"docs/figures/sources.yaml lists the fragment {name} in {doc}, which lacks its markers")
    return problems


def run_group(name, group, mrm_ftc, scratch):
    out = os.path.join(scratch, name)
    command = group["command"].format(mrm_ftc=mrm_ftc, out=out, python=sys.executable)
    print(f"doc_figures: {name}: {command}", flush=True)
    subprocess.run(command, shell=True, check=True, cwd=HERE, stdout=subprocess.DEVNULL)
    return out


def firmware_problems(mrm_ftc):
    """docs/embedded.md against the build's firmware images: the page names the images it measured
    (scripts/embedded_report.py); other images mean a change to the laws or the firmware since."""
    import embedded_report
    named = dict(embedded_report.IMAGE_DIGEST.findall(doc_text("docs/embedded.md")))
    if sorted(named) != ["m4f", "m7"]:
        return ["docs/embedded.md does not name the two firmware images it measured (rerun scripts/embedded_figures.sh)"]
    fw = os.path.join(os.path.dirname(mrm_ftc), "share", "mrm", "firmware")
    objcopy = shutil.which("arm-none-eabi-objcopy")
    if objcopy is None or not os.path.isfile(os.path.join(fw, "mrm_joint_m4f.elf")):
        print(f"doc_figures: docs/embedded.md's images not compared (no firmware in {fw} or no arm-none-eabi-objcopy)")
        return []
    problems = []
    with tempfile.TemporaryDirectory(prefix="doc_figures.") as scratch:
        for t, recorded in sorted(named.items()):
            binary = os.path.join(scratch, f"mrm_joint_{t}.bin")
            subprocess.run([objcopy, "-O", "binary", os.path.join(fw, f"mrm_joint_{t}.elf"), binary], check=True)
            if embedded_report.image_digest(binary) != recorded:
                problems.append(f"docs/embedded.md measured mrm_joint_{t} {recorded}, the build's is "
                                f"{embedded_report.image_digest(binary)}: the laws or the firmware changed since "
                                "(rerun scripts/embedded_figures.sh)")
    return problems


def study_problems(groups):
    """docs/fair_comparison.md against the files it was made from: its "Made from" line names each
    with its digest (scripts/fair_comparison_report.py); another digest now means the study (a
    range, a seed, a campaign, the arm) changed since the page was made."""
    import fair_comparison_report as report
    problems = []
    for doc in (groups.get("fair_comparison") or {}).get("docs") or []:
        lines = [ln for ln in doc_text(doc).splitlines() if ln.startswith(report.MADE_FROM)]
        named = report.STUDY_FILE.findall(lines[0]) if lines else []
        if not named:
            problems.append(f"{doc} does not name the files it was made from (rerun scripts/fair_comparison.sh)")
        for path, recorded in named:
            full = os.path.join(HERE, path)
            now = hashlib.sha256(open(full, "rb").read()).hexdigest()[:16] if os.path.isfile(full) else None
            if now != recorded:
                problems.append(f"{doc} was made from {path} {recorded}, which is "
                                f"{'gone' if now is None else now} now: the study changed since "
                                "(rerun scripts/fair_comparison.sh)")
    return problems


def main(argv):
    args = argv[1:]
    if not args or args[0] not in ("check", "update"):
        print(__doc__, file=sys.stderr)
        return 64
    mode, args = args[0], args[1:]
    mrm_ftc = os.path.join(HERE, "build", "mrm-ftc")
    listed_only = False
    names = []
    while args:
        a = args.pop(0)
        if a == "--mrm-ftc" and args:
            mrm_ftc = os.path.abspath(args.pop(0))
        elif a == "--listed-only":
            listed_only = True
        else:
            names.append(a)
    groups = load_sources()

    if mode == "update":
        unknown = [n for n in names if n not in groups]
        if unknown or not names:
            print(f"doc_figures.py: name groups of {', '.join(groups)} (got {', '.join(unknown) or 'none'})",
                  file=sys.stderr)
            return 64
        with tempfile.TemporaryDirectory(prefix="doc_figures.") as scratch:
            for n in names:
                out = run_group(n, groups[n], mrm_ftc, scratch)
                for dst, src in (groups[n].get("figures") or {}).items():
                    os.makedirs(os.path.dirname(os.path.join(FIGURES, dst)), exist_ok=True)
                    shutil.copyfile(os.path.join(out, src), os.path.join(FIGURES, dst))
                    print(f"  docs/figures/{dst}")
                for name, doc in (groups[n].get("numbers") or {}).items():
                    text = doc_text(doc)
                    where = doc_numbers.fragment_span(text, name)
                    if where is None:
                        print(f"doc_figures.py: {doc} lacks the markers of {name}:\n  "
                              f"{doc_numbers.BEGIN.format(name=name, group=n)}\n  {doc_numbers.END.format(name=name)}",
                              file=sys.stderr)
                        return 1
                    text = doc_numbers.replace_fragment(text, name, doc_numbers.render(name, out))
                    with open(os.path.join(HERE, doc), "w", encoding="utf-8") as f:
                        f.write(text)
                    print(f"  {doc}: {name}")
        return 0

    problems = number_problems(groups) + firmware_problems(mrm_ftc) + study_problems(groups)
    listed = {dst: n for n, g in groups.items() for dst in (g.get("figures") or {})}
    shown = shown_images()
    for image, docs in sorted(shown.items()):
        if image.startswith(".."):
            problems.append(f"{', '.join(docs)} shows {image}, which is not under docs/figures/")
        elif image not in listed:
            problems.append(f"{', '.join(docs)} shows docs/figures/{image}, which docs/figures/sources.yaml "
                            "does not list (say which command makes it)")
        elif not os.path.isfile(os.path.join(FIGURES, image)):
            problems.append(f"{', '.join(docs)} shows docs/figures/{image}, which is not committed")
    for image in sorted(set(listed) - set(shown)):
        problems.append(f"docs/figures/sources.yaml lists {image}, which no doc shows")
    if not listed_only and not problems:
        with tempfile.TemporaryDirectory(prefix="doc_figures.") as scratch:
            for n, g in groups.items():
                if names and n not in names:
                    continue
                if not g.get("ci"):
                    print(f"doc_figures: {n}: not rerun here ({g['command']}: not in CI's time)")
                    continue
                out = run_group(n, g, mrm_ftc, scratch)
                for name, doc in (g.get("numbers") or {}).items():
                    where = doc_numbers.fragment_span(doc_text(doc), name)
                    if doc_text(doc)[where[0]:where[1]] != doc_numbers.render(name, out):
                        problems.append(f"{doc}: the numbers of {name} are not what `{g['command']}` gives now "
                                        f"(run scripts/doc_figures.py update {n})")
                for dst, src in (g.get("figures") or {}).items():
                    made = os.path.join(out, src)
                    if not os.path.isfile(made):
                        problems.append(f"{n}: the command made no {src}")
                    elif not filecmp.cmp(made, os.path.join(FIGURES, dst), shallow=False):
                        problems.append(f"docs/figures/{dst} is not what `{g['command']}` makes now "
                                        f"(run scripts/doc_figures.py update {n})")
    for p in problems:
        print(f"FAIL {p}")
    fragments = sum(len(g.get("numbers") or {}) for g in groups.values())
    print(f"doc_figures: {len(shown)} figures shown, {len(listed)} listed, {fragments} number fragments, "
          f"{'all fine' if not problems else str(len(problems)) + ' problem(s)'}")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
