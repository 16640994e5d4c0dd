#!/usr/bin/python3
"""The issue-23 rows of docs/performance.md's Summary, written from the page's measurement blocks.

Each row reads one block (`<!-- begin LABEL -->`, written by a bench script through
bench/record_block.py), takes its figures with a pattern, and judges them against the goal by a
rule written here, so the table cannot say "met" for a figure the block does not give. The table
stands between `<!-- begin performance_summary.py -->` and its sealed end marker.

Usage:
  performance_summary.py write [DOC]   rewrite the table from the blocks (bench/record_block.py
                                       does this after writing a block of a page that has the table)
  performance_summary.py check [DOC]   exit 1 when the table is not what the blocks give now (a block
                                       re-measured without the table written again); ctest
                                       performance_summary
DOC defaults to docs/performance.md of this tree. A block or figure a row needs that is missing is
an error naming the block and the pattern (exit 2).
"""
import os
import re
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))), "scripts"))
import doc_seal  # noqa: E402

HERE = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
LABEL = "performance_summary.py"
BLOCK = re.compile(r"<!-- begin ([^>\n]+?) -->\n(.*?)<!-- end \1(?: sha256=[0-9a-f]+)? -->", re.S)


class Missing(Exception):
    pass


def blocks_of(text):
    return {m.group(1): m.group(2) for m in BLOCK.finditer(text) if m.group(1) != LABEL}


def need(blocks, label):
    if label not in blocks:
        raise Missing(f"no block <!-- begin {label} --> (run the bench script that writes it)")
    return blocks[label]


def find(body, label, pattern, what):
    m = re.search(pattern, body, re.M)
    if m is None:
        raise Missing(f"block {label}: no {what} (pattern {pattern!r})")
    return m


def provenance(body):
    """'date, commit C, load L' from a block's own lines."""
    day = re.search(r"^Measured (\d{4}-\d{2}-\d{2})", body, re.M)
    commit = re.search(r"[Cc]ommit ([0-9a-f]{7,40})", body)
    loads = [float(x) for x in re.findall(r"[Ll]oad(?: average)?(?: before| after)?:? (\d+\.\d+)", body)]
    loads += [float(x) for x in re.findall(r"[Ll]oads? (\d+\.\d+)", body)]
    parts = [day.group(1) if day else "undated"]
    if commit:
        parts.append("commit " + commit.group(1)[:7])
    if loads:
        lo, hi = min(loads), max(loads)
        parts.append(f"load {lo:.1f}" if round(lo, 1) == round(hi, 1) else f"load {lo:.1f}-{hi:.1f}")
    return ", ".join(parts)


def verdict(ok):
    return "met" if ok else "**not met**"


# ---- the rows: each returns (target, result, block label(s), verdict) ----

def lanes_throughput(blocks):
    label = "lanes_throughput.sh"
    body = need(blocks, label)
    rows = re.findall(r"^(\S+\.yaml)\s+(\d+)\s+([\d.]+)\s+([\d.]+)\s+([\d.]+)x$", body, re.M)
    if not rows:
        raise Missing(f"block {label}: no table rows 'campaign lanes CPU episodes/s vs 1'")
    widest = {}
    for campaign, lanes, _cpu, _rate, ratio in rows:
        if campaign not in widest or int(lanes) > widest[campaign][0]:
            widest[campaign] = (int(lanes), float(ratio))
    result = "; ".join(f"{os.path.basename(c)} **{r:.2f}x** ({n} lanes)" for c, (n, r) in widest.items())
    return ("issue 23: episodes per second per core in lockstep >= 3x one at a time", result, label,
            verdict(all(r >= 3.0 for _n, r in widest.values())))


def tuning(blocks):
    label = "tuning_lanes.sh full"
    body = need(blocks, label)
    one = find(body, label, r"^1\s+([\d.]+)\s+1\.00x", "'--lanes 1' row")
    default = find(body, label, r"^default\s+([\d.]+)\s+([\d.]+)x", "'default' row")
    t1, td, gain = float(one.group(1)), float(default.group(1)), float(default.group(2))
    result = (f"3 x 1,000 evaluations x 9 episodes: **{td:.1f} s** ({td / 60:.1f} min) in lockstep, "
              f"{t1:.1f} s one at a time ({gain:.2f}x)")
    return ("issue 23: the fair comparison's tuning < 5 min on 2 cores", result, label, verdict(td < 300.0))


def mpi_efficiency(blocks):
    label = "campaign_scaling.sh"
    body = need(blocks, label)
    m = find(body, label, r"^2 ranks' efficiency: median ([\d.]+) %, range ([\d.]+)-([\d.]+) %", "median efficiency")
    run = find(body, label, r"^campaign_scaling\.sh: (\S+), (\d+) rounds", "campaign and round count")
    result = (f"**{float(m.group(1)):.1f} %** median of {run.group(2)} rounds (range {m.group(2)}-{m.group(3)} %), "
              f"{os.path.basename(run.group(1))}")
    return ("issue 23: MPI, 2 ranks at >= 85 % efficiency on 40 episodes", result, label,
            verdict(float(m.group(1)) >= 85.0))


def mpi_scaleout(blocks):
    label = "mpi_scaleout.py"
    body = need(blocks, label)
    row64 = find(body, label, r"^\s+64\s+([\d.]+)%\s+([\d.]+)%\s+([\d.]+)%\s+([\d.]+)%\s+([\d.]+)%\s+([\d.]+)%$",
                 "64-rank row")
    header = find(body, label, r"episodes per rank n\s+([\d\s]+)$", "header of episodes per rank")
    ns = header.group(1).split()
    cells = ", ".join(f"n = {n}: {v} %" for n, v in zip(ns, row64.groups()))
    result = f"modelled up to 64 ranks; at 64 ranks {cells}"
    return ("issue 23: a simulated scale-out figure up to 64 ranks", result, label, "in the page")


def in_process(blocks, which):
    label = "mujoco_compare_builds.sh fourth round"
    body = need(blocks, label)
    line = find(body, label, r"^new: closed loop ours (\d+) ns, MuJoCo (\d+) ns, MuJoCo/ours median ([\d.]+) "
                r"\[([\d.]+)\.\.([\d.]+)\] \(goal 2\); open-loop step ours (\d+) ns, MuJoCo (\d+) ns, "
                r"MuJoCo/ours median ([\d.]+) \[([\d.]+)\.\.([\d.]+)\] \(goal 4\)", "'new:' summary line")
    g = line.groups()
    if which == "closed":
        return float(g[2]), f"in process {float(g[2]):.2f}x median [{g[3]}..{g[4]}]", label
    return float(g[7]), f"in process {float(g[7]):.2f}x median [{g[8]}..{g[9]}]", label


def outside(blocks, label):
    body = need(blocks, label)
    fast = re.search(r"^new, fast state[^:]*: (\d+) pairs, CPU ratio median ([\d.]+) \[([\d.]+)\.\.([\d.]+)\]", body, re.M)
    slow = re.search(r"^new, slow state[^:]*: (\d+) pairs, CPU ratio median ([\d.]+) \[([\d.]+)\.\.([\d.]+)\]", body, re.M)
    if fast is None and slow is None:
        raise Missing(f"block {label}: no 'new, fast state' or 'new, slow state' line")
    states = {}
    text = []
    for name, m in (("fast", fast), ("slow", slow)):
        if m is None:
            text.append(f"{name} state not seen")
        else:
            states[name] = float(m.group(2))
            text.append(f"{name} state {float(m.group(2)):.2f}x [{m.group(3)}..{m.group(4)}], {m.group(1)} pairs")
    return states, "from outside " + ", ".join(text), label


def single_episode(blocks, which):
    goal = 2.0 if which == "closed" else 4.0
    v_in, t_in, l_in = in_process(blocks, which)
    states, t_out, l_out = outside(blocks, "closed_loop_vs_mujoco.sh fourth round" if which == "closed"
                                   else "closed_loop_vs_mujoco.sh --open-loop fourth round")
    seen = [v_in] + list(states.values())
    both_states = "slow" in states and "fast" in states
    ok = all(v >= goal for v in seen)
    v = ("met" if ok and both_states else
         "met in the states seen (slow state not seen)" if ok else "**not met**")
    if which == "closed":
        target = "issue 23 item 5: one closed-loop period (nn_itsmc defaults, mrm3) >= 2x faster than MuJoCo's open-loop step, in process and from outside, both machine states"
    else:
        target = "issue 23 item 5: one open-loop RK4 step of mrm3_viscous >= 4x faster than MuJoCo's, in process and from outside, both machine states"
    return target, f"{t_in}; {t_out}", f"{l_in}; {l_out}", v


def firmware(blocks):
    label = "firmware_update_cost.sh before the split"
    body = need(blocks, label)
    parts, ok = [], True
    for core in ("m7", "m4f"):
        m = find(body, label, rf"^nn_itsmc {core}: old mean (\d+) \(max \d+\), new mean (\d+)", f"nn_itsmc {core} line")
        old, new = int(m.group(1)), int(m.group(2))
        ok = ok and new <= old
        name = "Cortex-M7" if core == "m7" else "Cortex-M4F"
        parts.append(f"{name} {new:,} instructions per update (before the split {old:,}, {100.0 * (new - old) / old:+.1f} %)")
    return ("firmware: the nn_itsmc update back to its count before the lockstep split", "; ".join(parts), label,
            verdict(ok))


def roofline(blocks):
    label = "roofline.sh"
    body = need(blocks, label)
    rows = re.findall(r"^(\S+\.yaml)\s+(\d+)\s+[\d.]+\s+(\d+)\s+([\d.]+)\s+[\d.]+\s+\S+\s+[\d.]+\s+([\d.]+)%\s+([\d.]+)%$",
                      body, re.M)
    flops = re.findall(r"^(\S+\.yaml)\s+mean\s+(\d+)\s", body, re.M)
    if not rows or not flops:
        raise Missing(f"block {label}: no per-campaign rows")
    per = dict(flops)
    text = []
    for campaign, lanes, ns, gflops, share, fma in rows:
        if int(lanes) == 1:
            continue
        text.append(f"{os.path.basename(campaign)}: {int(per[campaign]):,} FLOPs per period, {gflops} GFLOP/s per core "
                    f"at {lanes} lanes, {share} % of the ISA's no-FMA peak ({fma} % of the FMA peak)")
    return ("issue 23: a roofline line (FLOPs per period counted, GFLOP/s per core, share of the peak)", "; ".join(text),
            label, "in the page")


def controllers(blocks):
    label = "compare_controllers.sh second round"
    body = need(blocks, label)
    d = find(body, label, r"^median BM_NnItsmcUpdate: old [\d.]+, new ([\d.]+)", "BM_NnItsmcUpdate median")
    p = find(body, label, r"^median BM_NnItsmcUpdatePaper: old [\d.]+, new ([\d.]+)", "BM_NnItsmcUpdatePaper median")
    result = f"paper gains **{float(p.group(1)):.1f} ns**, engineered defaults {float(d.group(1)):.1f} ns (one joint)"
    return ("controllers: nn_itsmc update <= 150 ns median", result, label,
            verdict(float(p.group(1)) <= 150.0 and float(d.group(1)) <= 150.0))


ROWS = [
    lambda b: single_episode(b, "closed"),
    lambda b: single_episode(b, "open"),
    lanes_throughput,
    tuning,
    mpi_efficiency,
    mpi_scaleout,
    roofline,
    firmware,
    controllers,
]


def table(text):
    blocks = blocks_of(text)
    lines = ["*Written by bench/performance_summary.py from the measurement blocks named in the last column (each "
             "with its date, commit and load); ctest performance_summary fails when a block changes and this table "
             "is not written again.*", "",
             "| target | result | block (measured) | |", "|---|---|---|---|"]
    for row in ROWS:
        target, result, label, v = row(blocks)
        labels = [x.strip() for x in label.split(";")]
        where = "; ".join(f"`{x}` ({provenance(blocks[x])})" for x in labels)
        lines.append(f"| {target} | {result} | {where} | {v} |")
    return "\n".join(lines) + "\n"


def with_table(text):
    begin = f"<!-- begin {LABEL} -->"
    end = re.compile(r"<!-- end " + re.escape(LABEL) + r"(?: sha256=[0-9a-f]+)? -->")
    if begin not in text:
        raise Missing(f"no {begin} ... <!-- end {LABEL} --> in the page")
    head, rest = text.split(begin, 1)
    m = end.search(rest)
    if m is None:
        raise Missing(f"no <!-- end {LABEL} --> after {begin}")
    body = table(text)
    return f"{head}{begin}\n{body}<!-- end {LABEL} sha256={doc_seal.digest(body)} -->{rest[m.end():]}"


def main(argv):
    if len(argv) not in (2, 3) or argv[1] not in ("write", "check"):
        sys.exit(__doc__)
    doc = argv[2] if len(argv) == 3 else os.path.join(HERE, "docs", "performance.md")
    with open(doc, encoding="utf-8") as f:
        text = f.read()
    try:
        new = with_table(text)
    except Missing as e:
        print(f"performance_summary.py: {doc}: {e}", file=sys.stderr)
        return 2
    if argv[1] == "write":
        if new != text:
            with open(doc, "w", encoding="utf-8") as f:
                f.write(new)
        return 0
    if new != text:
        print(f"performance_summary.py: {doc}: the Summary's generated table is not what the measurement blocks give "
              "now (a block was re-measured or edited): run bench/performance_summary.py write", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
