#!/usr/bin/env python3
"""The numbers the docs quote, written from the outputs of the runs that give them.

A doc holds each generated part between two markers:
    <!-- generated: NAME (scripts/doc_figures.py update GROUP; not by hand) -->
    ...
    <!-- end generated: NAME -->
docs/figures/sources.yaml lists, per group (the command whose outputs they come from), the
fragments it writes (`numbers: {NAME: DOC}`); `scripts/doc_figures.py update GROUP` reruns the
command and rewrites them, `scripts/doc_figures.py check` (ctest doc_figures) reruns the groups
marked `ci: true` and fails when a committed fragment is not what the run gives now (a number
edited by hand, or a change that moved a result). Each NAME is a function below: it takes the
group's output directory and returns the fragment's Markdown.

Also a group command itself:
  doc_numbers.py arms MRM_FTC OUT    the runs of docs/arms.md (four scenarios x three
                                     controllers, and nn_itsmc with saturation switching)
"""
import csv
import json
import math
import os
import re
import subprocess
import sys

HERE = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))

BEGIN = "<!-- generated: {name} (scripts/doc_figures.py update {group}; not by hand) -->"
END = "<!-- end generated: {name} -->"
MARKER = re.compile(r"<!-- generated: ([a-z0-9_]+) \(scripts/doc_figures\.py update ([a-z0-9_]+); not by hand\) -->")


def g3(x):
    """Three significant digits, as the tables print them; '-' for a missing value."""
    if x is None or (isinstance(x, float) and not math.isfinite(x)):
        return "-"
    return f"{x:.3g}"


def p2(x):
    return "-" if x is None else f"{x:.2g}"


# ---- docs/campaigns.md: the worked example (tests/fixtures/campaigns/fault_robustness.yaml) ----

def campaign_example(out):
    with open(os.path.join(out, "summary.json")) as f:
        s = json.load(f)
    lines = ["| controller | diverged (95 % CI) | rmse_total median | p95 | max | u_total_variation1 median |",
             "|---|---|---|---|---|---|"]
    for c in s["controllers"]:
        pc = s["per_controller"][c]
        m = pc["metrics"]["rmse_total"]
        lo, hi = pc["divergence_rate_ci95"]
        lines.append(f"| {c} | {pc['diverged']}/{pc['episodes']} [{p2(lo)}, {p2(hi)}] | {g3(m['median'])} rad | "
                     f"{g3(m['p95'])} rad | {g3(m['max'])} rad | "
                     f"{g3(pc['metrics']['u_total_variation1']['median'])} N m |")
    lines.append("")
    lines.append(f"Paired on the total RMSE, {s['episodes']} episodes (sign test, two-sided; Holm: adjusted over "
                 f"the {len(s['pairs'])} pairs):")
    lines.append("")
    for p in s["pairs"]:
        lines.append(f"- {p['a']} against {p['b']}: {p['a']} better in {p['a_wins']}, {p['b']} in {p['b_wins']}, "
                     f"ties {p['ties']}; sign test p = {p2(p['sign_test_p'])} (Holm {p2(p['sign_test_p_holm'])}), "
                     f"Wilcoxon p = {p2(p['wilcoxon_p'])} (Holm {p2(p['wilcoxon_p_holm'])}): {p['verdict']}.")
    return "\n".join(lines)


# ---- docs/arms.md: UR5 and Panda (scenarios/{ur5,panda}_fault*.yaml) ----

ARM_SCENARIOS = ["ur5_fault", "panda_fault", "ur5_fault_small_disturbance", "panda_fault_small_disturbance"]
ARM_CONTROLLERS = ["nn_itsmc", "pid_smc", "nftsmc"]


def arms_run(mrm_ftc, out):
    """The runs the arms fragments read: OUT/SCENARIO/CONTROLLER/, and OUT/SCENARIO/nn_itsmc_saturation/
    (the scenario with controller.options.switching: saturation) for the two paper-disturbance ones."""
    import yaml
    for sc in ARM_SCENARIOS:
        path = os.path.join(HERE, "scenarios", sc + ".yaml")
        for c in ARM_CONTROLLERS:
            simulate(mrm_ftc, path, os.path.join(out, sc, c), ["--controller", c])
        if not sc.endswith("small_disturbance"):
            with open(path) as f:
                d = yaml.safe_load(f)
            d["controller"] = {"type": "nn_itsmc", "options": {"switching": "saturation"}}
            variant = os.path.join(out, sc + "_saturation.yaml")  # robot: a shipped model's name
            with open(variant, "w") as f:
                yaml.safe_dump(d, f)
            simulate(mrm_ftc, variant, os.path.join(out, sc, "nn_itsmc_saturation"), [])


def simulate(mrm_ftc, scenario, out, extra):
    r = subprocess.run([mrm_ftc, "simulate", scenario, "--out", out] + extra, stdout=subprocess.DEVNULL)
    if r.returncode not in (0, 3):  # 3: diverged, outputs written (the tables say so)
        raise SystemExit(f"doc_numbers: {scenario} {extra} failed ({r.returncode})")


class Run:
    """One run's summary.json and trajectory.csv (every written row)."""

    def __init__(self, out, scenario, controller):
        d = os.path.join(out, scenario, controller)
        with open(os.path.join(d, "summary.json")) as f:
            self.summary = json.load(f)
        with open(os.path.join(d, "trajectory.csv")) as f:
            rows = list(csv.reader(f))
        self.columns = {name: i for i, name in enumerate(rows[0])}
        self.rows = [[float(x) for x in r] for r in rows[1:]]
        self.dof = len(self.summary["joints"])

    def column(self, name):
        i = self.columns[name]
        return [r[i] for r in self.rows]

    def rmse(self):
        return [j["rmse_rad"] for j in self.summary["joints"]]

    def window_rmse(self, j, t0, t1):
        """RMSE of e{j} over the written rows with t0 <= t < t1 (s)."""
        t = self.column("t")
        e = self.column(f"e{j}")
        x = [ei for ti, ei in zip(t, e) if t0 - 1e-9 <= ti < t1 - 1e-9]
        return math.sqrt(sum(v * v for v in x) / len(x))

    def max_abs_u(self):
        return max(j["max_abs_tau_Nm"] for j in self.summary["joints"])

    def saturated(self):
        return max(j["saturated_fraction"] for j in self.summary["joints"])

    def total_variation(self):
        return sum(j["u_total_variation_Nm"] for j in self.summary["joints"])


def arms_table(out, scenario):
    runs = {c: Run(out, scenario, c) for c in ARM_CONTROLLERS}
    n = runs[ARM_CONTROLLERS[0]].dof
    head = "| controller | window | " + " | ".join(f"j{j}" for j in range(1, n + 1)) + \
        " | max \\|tau\\| (N m) | saturated (max over joints) | total variation of u (N m) |"
    lines = [head, "|" + "---|" * (n + 5)]
    for c, r in runs.items():
        diverged = " (diverged)" if r.summary["diverged"] else ""
        lines.append(f"| {c}{diverged} | 0–10 s | " + " | ".join(g3(x) for x in r.rmse()) +
                     f" | {r.max_abs_u():.2f} | {100 * r.saturated():.0f}% | {g3(r.total_variation())} |")
        lines.append(f"| {c} | 1–10 s | " + " | ".join(g3(r.window_rmse(j, 1.0, 10.0)) for j in range(1, n + 1)) +
                     " | | | |")
    return "\n".join(lines)


def arms_table_ur5_fault(out):
    return arms_table(out, "ur5_fault")


def arms_table_panda_fault(out):
    return arms_table(out, "panda_fault")


def arms_table_ur5_fault_small_disturbance(out):
    return arms_table(out, "ur5_fault_small_disturbance")


def arms_table_panda_fault_small_disturbance(out):
    return arms_table(out, "panda_fault_small_disturbance")


def contact_rmse(out):
    """The RMSE tables of the contact study (docs/arms.md): reproduce's contact_rmse.md, its
    two scenario tables (without its title and the paper-ratio note, which has no paper here)."""
    with open(os.path.join(out, "contact_rmse.md")) as f:
        lines = f.read().splitlines()
    keep = [line.replace("## ", "#### ", 1) if line.startswith("## ") else line
            for line in lines if not line.startswith("# ") and not line.startswith("Each cell:")]
    return "\n".join(keep).strip("\n") + "\n"


def span(values):
    return f"{g3(min(values))}–{g3(max(values))}"


def arms_findings(out):
    """The numbers the prose of docs/arms.md draws on, each with the runs it comes from."""
    lines = []
    for sc in ARM_SCENARIOS:
        runs = {c: Run(out, sc, c) for c in ARM_CONTROLLERS}
        order = sorted(ARM_CONTROLLERS, key=lambda c: max(runs[c].rmse()))
        parts = [f"{c} {span(runs[c].rmse())} rad" for c in ARM_CONTROLLERS]
        lines.append(f"- `{sc}`: RMSE over 0–10 s, range over the joints: {', '.join(parts)}; "
                     f"by the largest joint RMSE: {' < '.join(order)}.")
        after = [f"{c} {span([runs[c].window_rmse(j, 1.0, 10.0) for j in range(1, runs[c].dof + 1)])} rad"
                 for c in ARM_CONTROLLERS]
        lines.append(f"  Over 1–10 s: {', '.join(after)}.")
    # The start-up transient: the proposed controller's joint 2 on the UR5, small disturbance.
    r = Run(out, "ur5_fault_small_disturbance", "nn_itsmc")
    lines.append(f"- nn_itsmc's start-up (`ur5_fault_small_disturbance`, joint 2): RMSE {g3(r.window_rmse(2, 0.0, 1.0))} "
                 f"rad over 0–1 s, {g3(r.window_rmse(2, 1.0, 10.0))} rad over 1–10 s.")
    # Chattering: the literal sgn against saturation switching (paper-disturbance scenarios).
    for sc in ("ur5_fault", "panda_fault"):
        sign, sat = Run(out, sc, "nn_itsmc"), Run(out, sc, "nn_itsmc_saturation")
        lines.append(f"- nn_itsmc on `{sc}`, sign switching (the default) against `switching: saturation`: total "
                     f"variation of u {g3(sign.total_variation())} against {g3(sat.total_variation())} N m, "
                     f"largest saturated fraction {100 * sign.saturated():.0f}% against {100 * sat.saturated():.1f}%, "
                     f"RMSE {span(sign.rmse())} against {span(sat.rmse())} rad.")
    # The faults (4 s and 6 s): each joint's RMSE over the second after the onset against the
    # second before, and the largest change between neighbouring seconds before the onset.
    for sc in ("ur5_fault", "panda_fault"):
        for c in ARM_CONTROLLERS:
            r = Run(out, sc, c)
            worst = []
            for tf in (4.0, 6.0):
                ratio = max(r.window_rmse(j, tf, tf + 1) / r.window_rmse(j, tf - 1, tf) for j in range(1, r.dof + 1))
                worst.append(f"{g3(ratio)} at {tf:g} s")
            before = max(max(r.window_rmse(j, k + 1, k + 2) / r.window_rmse(j, k, k + 1) for k in range(1, 3))
                         for j in range(1, r.dof + 1))
            lines.append(f"- `{sc}` {c}: the largest ratio of a joint's RMSE over the second after a fault to the "
                         f"second before: {', '.join(worst)}; between neighbouring seconds before the first fault "
                         f"(1–2, 2–3, 3–4 s): up to {g3(before)}.")
    return "\n".join(lines)


# ---- the markers ----

# ---- docs/benchmark.md: the shipped controllers' scorecards (mrm-ftc benchmark, standard suite) ----

def benchmark_scorecards(out):
    """From scorecard.json of `mrm-ftc benchmark --controller nn_itsmc --suite standard`: per fault
    class, every controller's failures and total RMSE (mean / CVaR90) and recovery per arm (all from
    the committed reference rows but the submitted one, whose rows equal the reference nn_itsmc's);
    then the proposed law's Holm-adjusted verdicts."""
    with open(os.path.join(out, "scorecard.json")) as f:
        card = json.load(f)
    sub = card["submitted"]["name"]
    entries = card["entries"]
    classes = []
    for e in entries:
        if e["class"] not in classes:
            classes.append(e["class"])
    lines = [f"Suite `{card['suite']}` ({len(entries)} entries), program {card['provenance']['version']} "
             f"(revision {card['provenance']['revision']}); reference rows of revision "
             f"{card['provenance']['reference']['revision']}. Cells: failed/episodes; total RMSE mean / CVaR90 (rad); "
             "recovery time median (s) and, in brackets, the episodes never recovered.", ""]
    for cls in classes:
        es = [e for e in entries if e["class"] == cls]
        lines.append(f"**{cls}**")
        lines.append("")
        lines.append("| controller | " + " | ".join(f"{e['arm']} ({e['episodes']} episodes)" for e in es) + " |")
        lines.append("|---|" + "---|" * len(es))
        for c in es[0]["controllers"]:
            if c == sub:
                continue
            cells = []
            for e in es:
                s = e["controllers"][c]
                m = s["measures"]
                rt = m["rmse_total"]
                cells.append(f"{s['failed']}/{s['episodes']}; {g3(rt['mean'])} / {g3(rt['cvar90'])}; "
                             f"{g3(m['recovery_time_s']['median'])} [{s['never_recovered']}]")
            lines.append(f"| {c} | " + " | ".join(cells) + " |")
        lines.append("")
    lines.append(f"The proposed law ({sub}, default gains) against each reference controller, sign test "
                 f"Holm-adjusted over each entry's {len(entries[0]['pairs'])} comparisons (p < 0.05): "
                 "shown better than / worse than.")
    lines.append("")
    lines.append("| class | arm | better than | worse than |")
    lines.append("|---|---|---|---|")
    for e in entries:
        better = [p["b"] for p in e["pairs"] if p["verdict"] == f"{sub} better"]
        worse = [p["b"] for p in e["pairs"] if p["verdict"] == f"{p['b']} better"]
        lines.append(f"| {e['class']} | {e['arm']} | {', '.join(better) or '-'} | {', '.join(worse) or '-'} |")
    return "\n".join(lines)


def fragment_span(text, name):
    """(start, end) of the text between NAME's markers (the lines after BEGIN up to END), or None."""
    m = re.search(r"<!-- generated: " + re.escape(name) + r" \(.*?\) -->\n", text)
    if not m:
        return None
    end = text.find(END.format(name=name), m.end())
    if end < 0:
        return None
    return m.end(), end


def render(name, out):
    fn = globals().get(name)
    if fn is None or name.startswith("_"):
        raise SystemExit(f"doc_numbers: no fragment {name} in scripts/doc_numbers.py")
    return fn(out).rstrip("\n") + "\n"


def markers_in(text):
    """[(name, group)] of every BEGIN marker in the text."""
    return MARKER.findall(text)


def main(argv):
    if len(argv) == 4 and argv[1] == "arms":
        arms_run(argv[2], argv[3])
        return 0
    print(__doc__, file=sys.stderr)
    return 64


if __name__ == "__main__":
    sys.exit(main(sys.argv))
