#!/usr/bin/env python3
"""Writes docs/fair_comparison.md from an `mrm-ftc tune` output directory.

Usage: fair_comparison_report.py TUNE_DIR REPORT.md FIGURES_DIR [NOTE] [--pareto PARETO_DIR]
                                 [--bound-scan SCAN_DIR]
TUNE_DIR is the output of `mrm-ftc tune scenarios/fair_comparison/tuning.yaml` (tuning.json,
history.csv, held_out/CLASS/{summary.json,episodes.csv,figures/}, figures/convergence.png);
PARETO_DIR (optional) that of `mrm-ftc tune scenarios/fair_comparison/tuning_pareto.yaml` (the
two objectives together: NAME/front.csv, held_out_front/CLASS/episodes.csv; two_objective.py);
SCAN_DIR (optional) the runs of the tuning files `bound_scan.py plan` wrote (SCAN_DIR/NAME/).
The figures are copied into FIGURES_DIR (linked from the report relative to it). Every verdict is
computed here from those numbers by the rules the report states; nothing is written by hand.
NOTE (optional) is one paragraph put under the title (e.g. which defaults were on main).
Needs the standard library, and matplotlib for the held-out fronts' figure (with --pareto).
"""
import csv
import json
import math
import os
import re
import shutil
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import bound_scan  # noqa: E402
import doc_seal  # noqa: E402
import two_objective  # noqa: E402

ALPHA = 0.05  # the significance level of every verdict
GOOD_TRACKING = 0.01  # rad: "tracks well" = held-out median total RMSE below this, none diverged
LOST = 0.1  # rad: "loses stability" = a diverged episode or held-out median total RMSE above this
PAPER = {"pid_smc": "PID-SMC", "nftsmc": "NFTSMC", "nn_itsmc": "the proposed controller"}
# The setup's "Made from" line names every file the runs read, with the first 16 hex digits of its
# SHA-256 (from the outputs' provenance); scripts/doc_figures.py compares them with the files as they
# are, so that an edit of the study (a range, a seed, the arm) makes the page stale, not only a hand edit.
STUDY_FILE = re.compile(r"`([^`\n]+)` ([0-9a-f]{16})")
MADE_FROM = "- **Made from**"
CLASS_TITLES = {"no_fault": "no fault", "loss_of_effectiveness": "loss of effectiveness",
                "additive": "additive faults (the paper's φ)"}


def fail(message):
    print(f"fair_comparison_report.py: {message}", file=sys.stderr)
    sys.exit(2)


def load_json(path):
    try:
        with open(path) as f:
            return json.load(f)
    except (OSError, ValueError) as e:
        fail(f"{path}: {e}")


def g3(x):
    if x is None or (isinstance(x, float) and not math.isfinite(x)):
        return "–"
    return f"{x:.3g}"


def pval(p):
    return "–" if p is None else (f"{p:.2g}" if p >= 1e-3 else f"{p:.1e}")


def sign_test_p(wins, losses):
    """Exact two-sided sign test (binomial, p = 1/2; ties left out), as the campaign summary's."""
    n = wins + losses
    if n == 0:
        return None
    k = min(wins, losses)
    tail = sum(math.comb(n, i) for i in range(k + 1)) / 2.0 ** n
    return min(1.0, 2.0 * tail)


def read_episodes(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def total_variation(row, dof):
    return sum(float(row[f"u_total_variation{j}"]) for j in range(1, dof + 1))


class HeldOut:
    def __init__(self, tune_dir, name):
        self.name = name
        d = os.path.join(tune_dir, "held_out", name)
        self.summary = load_json(os.path.join(d, "summary.json"))
        self.rows = read_episodes(os.path.join(d, "episodes.csv"))
        self.dof = self.summary["dof"]
        self.figures = os.path.join(d, "figures")

    def stats(self, ctl):
        pc = self.summary["per_controller"][ctl]
        m = pc["metrics"]["rmse_total"]
        tv = [total_variation(r, self.dof) / 1.0 for r in self.rows if r["controller"] == ctl and r["diverged"] == "0"]
        tv.sort()
        med_tv = None
        if tv:
            h = (len(tv) - 1) * 0.5
            lo = int(math.floor(h))
            med_tv = tv[lo] + (h - lo) * (tv[min(lo + 1, len(tv) - 1)] - tv[lo])
        return {"n": pc["episodes"], "diverged": pc["diverged"], "ci": pc["divergence_rate_ci95"],
                "median": m["median"], "p95": m["p95"], "max": m["max"], "tv": med_tv}

    def _pair(self, x, y):
        for p in self.summary["pairs"]:
            if (p["a"], p["b"]) == (x, y):
                return p, False
            if (p["a"], p["b"]) == (y, x):
                return p, True
        fail(f"{self.name}: no pair {x} / {y}")

    def pair(self, x, y):
        """(x wins, y wins, ties, sign p, Holm-adjusted sign p, wilcoxon p, wilcoxon n) on the total RMSE."""
        p, swap = self._pair(x, y)
        xw, yw = (p["b_wins"], p["a_wins"]) if swap else (p["a_wins"], p["b_wins"])
        return xw, yw, p["ties"], p["sign_test_p"], p["sign_test_p_holm"], p["wilcoxon_p"], p["wilcoxon_n"]

    def tv_pair(self, x, y):
        """(x smoother, y smoother, Holm-adjusted sign p): the summary's smoothness pair (total
        variation of u, episodes where neither diverged)."""
        p, swap = self._pair(x, y)
        xs, ys = (p["b_smoother"], p["a_smoother"]) if swap else (p["a_smoother"], p["b_smoother"])
        return xs, ys, p["smoothness_sign_test_p_holm"]


def verdict(x_wins, y_wins, p, x, y):
    """p: the Holm-adjusted sign test p-value (None or NaN: no test)."""
    ok = p is not None and math.isfinite(p) and p < ALPHA
    if ok and x_wins > y_wins:
        return "**holds**", f"{x} better in {x_wins}, {y} in {y_wins} episodes (Holm-adjusted sign test p = {pval(p)})"
    if ok and y_wins > x_wins:
        return "**reversed**", f"{y} better in {y_wins}, {x} in {x_wins} episodes (Holm-adjusted sign test p = {pval(p)})"
    return "**not shown**", f"{x} better in {x_wins}, {y} in {y_wins} episodes (Holm-adjusted sign test p = {pval(p)})"

BOOTSTRAP_RESAMPLES = 2000
BOOTSTRAP_SEED = 2026
U_RATED = 0.5  # N m, motor side: mrm3's rated torque limit (models/mrm3.yaml), every joint


def read_front(path, episodes):
    """[(row, training rmse, training tv rate)] of NAME/front.csv (rows 1-based), both as means
    over the `episodes` training episodes (front.csv holds their sums)."""
    rows = read_episodes(path)
    return [(k + 1, float(r["rmse"]) / episodes, float(r["total_variation"]) / episodes) for k, r in enumerate(rows)]


def episodes_by_controller(rows, dof, duration):
    """{controller: [(rmse_total, tv per second) or None when diverged] by episode}."""
    out = {}
    for r in rows:
        e = int(r["episode"])
        v = None if r["diverged"] == "1" else (float(r["rmse_total"]), total_variation(r, dof) / duration)
        lst = out.setdefault(r["controller"], [])
        while len(lst) <= e:
            lst.append(None)
        lst[e] = v
    return out


def two_objective_section(pareto_dir, classes, fig_dir, rel):
    """(lines, claims) of the section "Tracking and smoothness together"."""
    tuning = load_json(os.path.join(pareto_dir, "tuning.json"))
    if tuning["objective"]["form"] != "pareto" or not tuning.get("held_out_front"):
        fail(f"{pareto_dir}: not a two-objective tuning with held_out_front")
    tr = tuning["training"]
    duration, dt = tr[0]["duration_s"], tr[0]["control_period_s"]
    ctls = list(tuning["controllers"].keys())
    types = {c: tuning["controllers"][c]["type"] for c in ctls}
    by_type = {t: c for c, t in types.items()}
    P, N, F = (by_type[t] for t in ("nn_itsmc", "pid_smc", "nftsmc"))
    n_train = sum(t["episodes"] for t in tr)
    fronts = {c: read_front(os.path.join(pareto_dir, c, "front.csv"), n_train) for c in ctls}
    # the matched-smoothness choice is among the points that ran held out
    held_rows = {c: set(tuning["controllers"][c]["held_out_front_rows"]) for c in ctls}
    held_fronts = {c: [r for r in fronts[c] if r[0] in held_rows[c]] for c in ctls}
    dof = None
    per_class = {}
    for k in classes:
        rows = read_episodes(os.path.join(pareto_dir, "held_out_front", k, "episodes.csv"))
        if dof is None:
            dof = max(int(c[len("rmse"):]) for c in rows[0] if c.startswith("rmse") and c[len("rmse"):].isdigit())
        per_class[k] = episodes_by_controller(rows, dof, duration)
    v_ref = dof * 2 * U_RATED / dt  # N m/s: every joint switching between the rated limits every period
    ref = (LOST, v_ref)
    L = []
    w = L.append
    claims = []
    w("## Tracking and smoothness together (two objectives)\n")
    w("The verdicts above judge tracking (total RMSE) and smoothness (total variation of u) apart. Here they "
      "are judged together, by a second tuning (`scenarios/fair_comparison/tuning_pareto.yaml`): the same "
      f"classes, training episodes, seed, ranges and budget ({tuning['budget']} evaluations per controller), "
      f"with {tuning['algorithm']['name']} (population {tuning['algorithm']['population']}) on the two "
      "objectives (total RMSE, total variation of u per second, each summed over the training episodes). "
      "Each controller's front (its non-dominated evaluations) has its points spread along it "
      f"(up to {tuning['held_out_front']}, both ends) run on every held-out episode (`held_out_front/`). "
      "The measures (scripts/two_objective.py, hand-checked by tests/two_objective_check.py):\n")
    w("- a point's **held-out objectives** on a class: the means over the class's held-out episodes of the total "
      "RMSE (rad) and of the total variation of u summed over the joints per second (N m/s, motor side); a "
      "point that diverges in any of them is left out of that class;")
    w(f"- **hypervolume**: the area a controller's held-out front dominates up to the reference point "
      f"R = ({LOST:g} rad, {v_ref:g} N m/s), measured in decades of both objectives (log10: they span "
      f"several decades). {LOST:g} rad is where this report calls a controller's tracking lost (below); "
      f"{v_ref:g} N m/s is a bang-bang command on every joint, switching between the rated limits "
      f"(±{U_RATED:g} N m, motor side) every control period ({dt:g} s); commands beyond the limits (u is the "
      "command before saturation) can chatter more. Points beyond R in either objective add nothing; larger "
      "is better;")
    w(f"- **interval**: {BOOTSTRAP_RESAMPLES} bootstrap resamples of the class's held-out episodes (the same "
      "resample for every controller, so comparisons stay paired; seed "
      f"{BOOTSTRAP_SEED}), the 2.5 and 97.5 percentiles. \"X's hypervolume is larger than Y's\" **holds** "
      "when the paired difference is positive in all but a Bonferroni share of the resamples: its "
      "(α/2m)-percentile above 0, α = 0.05, m the number of such claims;")
    w("- **at matched smoothness**: for a smoothness budget V (N m/s), each controller's front point with the "
      "least *training* mean total RMSE among those (of the points run held out) whose *training* mean total "
      "variation of u per second is at most V (chosen on training, judged on the held-out episodes); the proposed controller is compared with each baseline by "
      "the exact sign test on the held-out total RMSE, Bonferroni over those comparisons.\n")
    hv = {}
    draws = {}
    for k in classes:
        pts = {c: {name: eps for name, eps in per_class[k].items() if name.startswith(c + "_f")} for c in ctls}
        n = len(next(iter(per_class[k].values())))
        hv[k], draws[k] = two_objective.bootstrap_hypervolumes(pts, n, ref, BOOTSTRAP_RESAMPLES,
                                                               BOOTSTRAP_SEED)
    m = len(classes) * 2
    q = ALPHA / (2 * m)
    w("| class | controller | front (training) | held-out points finished | hypervolume (decades²) | 95 % interval |")
    w("|---|---|---|---|---|---|")
    for k in classes:
        for c in (P, N, F):
            pts = [name for name in per_class[k] if name.startswith(c + "_f")]
            done = sum(1 for name in pts if all(e is not None for e in per_class[k][name]))
            h, lo, hi = hv[k][c]
            w(f"| {k} | {c} | {len(fronts[c])} | {done} of {len(pts)} | {h:.3f} | [{lo:.3f}, {hi:.3f}] |")
    w("")
    for k in classes:
        for y in (N, F):
            diff = sorted(a - b for a, b in zip(draws[k][P], draws[k][y]))
            lo_q, hi_q = two_objective.percentile(diff, q), two_objective.percentile(diff, 1 - q)
            d0 = hv[k][P][0] - hv[k][y][0]
            why = (f"hypervolume {hv[k][P][0]:.3f} vs {hv[k][y][0]:.3f} decades² (difference {d0:+.3f}, "
                   f"{100 * (1 - 2 * q):.2f} % paired interval [{lo_q:+.3f}, {hi_q:+.3f}])")
            v = "**holds**" if lo_q > 0 else ("**reversed**" if hi_q < 0 else "**not shown**")
            claims.append((f"Tracking and smoothness together ({CLASS_TITLES.get(k, k)}): the proposed "
                           f"controller's front dominates more than {PAPER[types[y]]}'s", v, why))
    # matched smoothness
    budgets = [v_ref / 1000, v_ref / 100, v_ref / 10]
    w("At matched smoothness (held-out mean total RMSE in rad of each controller's point chosen on training; "
      "the point's row of `NAME/front.csv` in brackets; – where no front point is that smooth on training):\n")
    w("| V (N m/s) | class | " + " | ".join(f"{c}" for c in (P, N, F)) + " |")
    w("|---|---|---|---|---|")
    chosen = {V: {c: two_objective.matched_point(held_fronts[c], V) for c in (P, N, F)} for V in budgets}
    tests = []
    for V in budgets:
        for k in classes:
            cells = []
            for c in (P, N, F):
                row = chosen[V][c]
                eps = per_class[k].get(f"{c}_f{row}") if row else None
                if eps is None:
                    cells.append("–")
                    continue
                fin = [e[0] for e in eps if e is not None]
                div = sum(1 for e in eps if e is None)
                cells.append(f"{sum(fin) / len(fin):.3g} [{row}]" + (f", {div} diverged" if div else "")
                             if fin else f"all diverged [{row}]")
            w(f"| {V:g} | {k} | " + " | ".join(cells) + " |")
            for y in (N, F):
                a, b = chosen[V][P], chosen[V][y]
                ea = per_class[k].get(f"{P}_f{a}") if a else None
                eb = per_class[k].get(f"{y}_f{b}") if b else None
                if ea is None or eb is None:
                    continue
                aw = sum(1 for x, z in zip(ea, eb) if x is not None and (z is None or x[0] < z[0]))
                bw = sum(1 for x, z in zip(ea, eb) if z is not None and (x is None or z[0] < x[0]))
                tests.append((V, k, y, aw, bw, sign_test_p(aw, bw)))
    w("")
    mt = max(1, len(tests))
    for V, k, y, aw, bw, p in tests:
        padj = None if p is None else min(1.0, p * mt)
        v, why = verdict(aw, bw, padj, P, y)
        claims.append((f"At matched smoothness (V = {V:g} N m/s, {CLASS_TITLES.get(k, k)}) the proposed controller "
                       f"tracks better than {PAPER[types[y]]}", v,
                       why.replace("Holm-adjusted", f"Bonferroni ({mt} tests)")))
    lines_fig = fronts_figure(pareto_dir, per_class, classes, ctls, types, ref, fig_dir)
    for name in lines_fig:
        w(f"![held-out fronts]({rel}/{name})\n")
    return L, claims


def fronts_figure(pareto_dir, per_class, classes, ctls, types, ref, fig_dir):
    """figures: each class's held-out fronts (mean total RMSE against mean TV rate per point)."""
    try:
        from mrm_plot_style import Palette, plt, save
    except ImportError as e:
        fail(f"the held-out fronts' figure needs matplotlib (Debian python3-matplotlib): {e}")
    palette = Palette(ctls, types)
    fig, axes = plt.subplots(1, len(classes), figsize=(4.2 * len(classes), 3.8), sharey=True)
    for ax, k in zip(axes, classes):
        for c in palette.names:
            pts = []
            for name, eps in per_class[k].items():
                if name.startswith(c + "_f"):
                    mp = two_objective.point_means(eps, range(len(eps)))
                    if mp is not None:
                        pts.append(mp)
            pts.sort(key=lambda p: p[1])
            if not pts:
                continue
            ax.plot([p[1] for p in pts], [p[0] for p in pts], palette.marker(c), ls="-", lw=0.8, ms=4,
                    color=palette.color(c), label=palette.label(c))
        ax.axhline(ref[0], color="0.5", lw=0.8, ls=":")
        ax.axvline(ref[1], color="0.5", lw=0.8, ls=":")
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_title(CLASS_TITLES.get(k, k), fontsize=10)
        ax.set_xlabel("mean total variation of u (N m/s, motor side)")
        ax.grid(True, which="both", alpha=0.3)
    axes[0].set_ylabel("mean total RMSE (rad)")
    axes[-1].legend(fontsize=8, loc="upper left", bbox_to_anchor=(1.02, 1.0), frameon=False)
    fig.suptitle("Fronts on the held-out episodes (dotted: the hypervolume's reference point)", fontsize=10)
    made = os.path.join(pareto_dir, "figures")  # beside the run's own figures, then copied into the docs
    os.makedirs(made, exist_ok=True)
    save(fig, made, "fronts_held_out")
    shutil.copyfile(os.path.join(made, "fronts_held_out.png"), os.path.join(fig_dir, "fronts_held_out.png"))
    return ["fronts_held_out.png"]


def made_from(runs, scan_dir):
    """The setup's "Made from" line: the programs and the files of the runs (tuning.json provenance),
    but the scans' own tuning files (in SCAN_DIR: written from the outputs) and files outside the
    source tree."""
    programs, files = [], {}
    scans = os.path.realpath(scan_dir) + os.sep if scan_dir else None
    for what, tuning in runs:
        p = tuning["provenance"]
        programs.append(f"{what}: {p['program']} {p['version']} (revision {p['revision']}, {p['build_type']})")
        for src in p["sources"]:
            path = os.path.relpath(src["path"], p["working_directory"])
            if path.startswith("..") or (scans and os.path.realpath(src["path"]).startswith(scans)):
                continue
            if files.setdefault(path, src["sha256"][:16]) != src["sha256"][:16]:
                fail(f"the runs read two versions of {path}")
    return (f"{MADE_FROM}: " + "; ".join(programs) + ". The files they read (SHA-256, first 16 hex digits; "
            "`doc_figures` fails when one of them has changed since): " +
            ", ".join(f"`{path}` {h}" for path, h in sorted(files.items())) + ".")


def bound_scan_section(tuning, found, scan_dir, fig_dir, rel):
    """The lines of "Beyond the bounds" from FOUND, bound_scan.results() of the runs in SCAN_DIR."""
    L = ["### Beyond the bounds\n"]
    if not found:
        return L + ["No tuned gain sits at a bound: nothing to scan.\n"]
    scanned = [r for r in found if r["scanned"]]
    budget = {r["evaluations"] for r in scanned}
    L.append("For each tuned gain at a bound of a log range, `scripts/bound_scan.py` fixes the controller's other "
             "gains at the tuned point and searches that gain alone over a range two decades beyond the bound and "
             "one decade inside it, with the training episodes, objective and seed of the tuning above "
             f"(pso_gen, population {bound_scan.POPULATION}, "
             f"{' or '.join(str(b) for b in sorted(budget)) or 'no'} evaluations). The bound is **binding** when "
             f"a point beyond it beats the tuned objective by more than {100 * bound_scan.MATERIAL:g} % of it; the "
             "last column is the objective's spread along the scan (its largest less its smallest sample, as a share "
             "of the tuned objective), against which that threshold can be judged. Linear "
             "ranges are not scanned: here they are the laws' own bounds.\n")
    L.append("| gain | tuned | bound | scanned over | evaluations (beyond the bound) | tuned objective | best beyond "
             "the bound (at) | better by | verdict | spread along the scan |")
    L.append("|---|---|---|---|---|---|---|---|---|---|")
    for r in found:
        head = f"| {r['controller']} {r['gain']} | {r['tuned']:.4g} | {r['side']} of [{r['range'][0]:g}, {r['range'][1]:g}] |"
        if not r["scanned"]:
            L.append(head + f" not scanned ({r['why_not']}) | | | | | | |")
            continue
        b = r["best_beyond"]
        best = "none sampled" if b is None else f"{b[1]:.6g} ({b[0]:.4g})"
        share = "" if r["gain_share"] is None else f"{100 * r['gain_share']:.3g} %"
        verdict = "**binding**" if r["binding"] else "not binding"
        L.append(head + f" [{r['scan_range'][0]:g}, {r['scan_range'][1]:g}] | {r['evaluations']} ({r['beyond']}) | "
                 f"{r['tuned_objective']:.6g} | {best} | {share} | {verdict} | {100 * r['spread']:.3g} % |")
    L.append("")
    binding = [f"{r['controller']} {r['gain']}" for r in scanned if r["binding"]]
    free = [f"{r['controller']} {r['gain']}" for r in scanned if not r["binding"]]
    objectives = sorted(info["best_objective"][0] for info in tuning["controllers"].values())
    gap = (objectives[1] - objectives[0]) / objectives[0] if len(objectives) > 1 else None
    most = max((r["gain_share"] or 0.0) for r in scanned) if scanned else 0.0
    L.append("Read: " + (f"beyond the bounds of {', '.join(free)} the objective improves by at most "
                         f"{100 * most:.2g} %: under the threshold" +
                         (f", {gap / most:.2g} times less than the gap between the two best tuned controllers' "
                          f"objectives ({100 * gap:.2g} %)" if gap and most > 0 else "") +
                         ", and less than the objective's own spread along the scans (up to "
                         f"{100 * max(r['spread'] for r in scanned if not r['binding']):.2g} %). These bounds "
                         "do not hold the tuning back by more than the threshold; the tuner stopped at them "
                         "because the objective barely changes there. " if free else "") +
             (f"The bounds of {', '.join(binding)} are binding: their ranges are too narrow and the tuning should "
              "be rerun with them widened." if binding else "") + "\n")
    made = bound_scan.figure(found, scan_dir)
    if made:
        shutil.copyfile(made, os.path.join(fig_dir, "bound_scan.png"))
        L.append(f"![the objective along each gain tuned to a bound]({rel}/bound_scan.png)\n")
    return L


def take_option(args, name):
    """The value after NAME in ARGS (both removed), or None when NAME is absent."""
    if name not in args:
        return None
    k = args.index(name)
    if k + 1 >= len(args):
        fail(f"{name} needs a directory")
    value = args[k + 1]
    del args[k:k + 2]
    return value


def main(argv):
    args = list(argv[1:])
    pareto_dir = take_option(args, "--pareto")
    scan_dir = take_option(args, "--bound-scan")
    if len(args) not in (3, 4):
        fail("usage: fair_comparison_report.py TUNE_DIR REPORT.md FIGURES_DIR [NOTE] [--pareto PARETO_DIR] "
             "[--bound-scan SCAN_DIR]")
    tune_dir, report, fig_dir = args[0], args[1], args[2]
    note = args[3] if len(args) == 4 else ""
    tuning = load_json(os.path.join(tune_dir, "tuning.json"))
    classes = [t["class"] for t in tuning["training"]]
    held = {c: HeldOut(tune_dir, c) for c in classes}
    tuned = {c: info for c, info in tuning["controllers"].items()}
    types = {c: info["type"] for c, info in tuned.items()}
    by_type = {t: c for c, t in types.items()}
    for need in ("nn_itsmc", "pid_smc", "nftsmc"):
        if need not in by_type:
            fail(f"the tuning has no {need} controller")
    P, N, F = (by_type[t] + "_tuned" for t in ("nn_itsmc", "pid_smc", "nftsmc"))
    fault_classes = [c for c in classes if c != "no_fault"]

    os.makedirs(fig_dir, exist_ok=True)
    rel = os.path.relpath(fig_dir, os.path.dirname(os.path.abspath(report)))
    figs = []
    for src, dst in [(os.path.join(tune_dir, "figures", "convergence.png"), "convergence.png")] + [
            (os.path.join(held[c].figures, "rmse_total_cdf.png"), f"rmse_total_cdf_{c}.png") for c in classes]:
        if os.path.exists(src):
            shutil.copyfile(src, os.path.join(fig_dir, dst))
            figs.append(dst)

    out = []
    w = out.append
    w("# A fair comparison: equal-budget tuning, held-out verdicts\n")
    w("Generated by `scripts/fair_comparison.sh` (`mrm-ftc tune scenarios/fair_comparison/tuning.yaml`, then "
      "`scripts/fair_comparison_report.py`); every number and every verdict below is computed from that run's "
      "outputs by the rules stated here. Do not edit by hand: rerun the script.\n")
    if note:
        w(note + "\n")

    # ---- setup
    ep = sum(t["episodes"] for t in tuning["training"])
    w("## Setup\n")
    w(f"- **Tuning** (docs/tuning.md): every controller gets the same {tuning['budget']} objective evaluations "
      f"({tuning['algorithm']['name']}, population {tuning['algorithm']['population']}, "
      f"{tuning['algorithm']['generations']} generations after the first; seed {tuning['seed']}), on the same "
      f"{ep} training episodes of 2 s: " + ", ".join(f"{t['episodes']} of class `{t['class']}` (seed {t['seed']})"
                                                    for t in tuning["training"]) + ".")
    o = tuning["objective"]
    w(f"- **Objective** ({o['form']}): per episode the total RMSE (rad) plus {o['chattering_weight']:g} rad per N m/s "
      f"of total variation of u (motor side, summed over the joints, per second), capped at {o['rmse_cap']:g} rad; "
      "a diverged episode costs 1.5-2 times the cap (it never wins); summed over the episodes.")
    n_held = {c: held[c].summary["episodes"] for c in classes}
    w("- **Held-out verdict**: per fault class a campaign with the training campaign's base and distributions and "
      "another seed (" + ", ".join(f"`{c}`: {n_held[c]} episodes, seed {held[c].summary['seed']}" for c in classes) +
      "), run with each controller's **default** gains (the names without a suffix) and its **tuned** gains "
      "(`_tuned`), and where the held-out file lists them, the paper's gains (`_paper`, preset: paper). Paired on "
      "every episode (the same draws for every controller).")
    runs = [("the tuning", tuning)]
    if pareto_dir:
        runs.append(("the two-objective tuning", load_json(os.path.join(pareto_dir, "tuning.json"))))
    scans = bound_scan.results(tune_dir, scan_dir) if scan_dir else []
    if scan_dir:
        for r in scans:
            scan = os.path.join(scan_dir, f"{r['controller']}__{r['gain']}", "tuning.json")
            if r["scanned"]:
                runs.append((f"the scan of {r['controller']} {r['gain']}", load_json(scan)))
    w(made_from(runs, scan_dir))
    w(f"- **Verdict rule**: a claim \"X is better than Y\" **holds** when X has the smaller total RMSE in more "
      f"held-out episodes than Y and the exact sign test, **Holm-adjusted** over the family of all the class's "
      f"pairs (36 for nine controllers; the campaign summary's `sign_test_p_holm`, docs/campaigns.md), gives "
      f"p < {ALPHA} (a diverged run loses to a finished one); **reversed** when Y wins that way; **not shown** "
      "otherwise. \"Smoother\" is judged the same way on the total variation of u (the summary's "
      "`smoothness_sign_test_p_holm`, its own family). Tuned is compared with tuned: that is "
      "the equal-budget comparison. \"Tracks well\" means: held-out median total RMSE below "
      f"{GOOD_TRACKING} rad (twice the paper's worst no-fault result, PID-SMC's 0.0047 rad total) and no "
      "divergence.\n")

    # ---- tuning result
    w("## What the tuner found\n")
    w("| controller | best objective | at evaluation | diverged training episodes | invalid evaluations | tuned gains |")
    w("|---|---|---|---|---|---|")
    for c, info in tuned.items():
        gains = ", ".join(f"{k} = {v:.4g}" for k, v in info["best_gains"].items())
        w(f"| {c} | {g3(info['best_objective'][0])} | {info['best_evaluation']} of {info['evaluations']} | "
          f"{info['best_diverged_episodes']} | {info['invalid_evaluations']} | {gains} |")
    w("")
    w("Search ranges (each gain one value for all joints; the rest of each controller at its defaults):\n")
    for c, info in tuned.items():
        w(f"- {c}: " + ", ".join(f"{r['gain']} in [{r['range'][0]:g}, {r['range'][1]:g}] ({r['scale']})"
                                 for r in info["tuned"]))
    w("")
    w("Why these ranges. **pid_smc**: on the surface s = kp e + ki ∫e + kd ė = 0 the error obeys "
      "kd ë + kp ė + ki e = 0, so only kp/kd and ki/kd shape the sliding dynamics: kd stays at the paper's 10 and "
      "kp, ki span decades around the paper's 230 and 98 on a log scale. Their tops are the loop's: kp = kd/dt "
      "= 1e5 makes the surface's time constant kd/kp one control period (dt = 1e-4 s), and ki = kd (0.1/dt)² "
      "= 1e7 puts its natural frequency √(ki/kd) at a tenth of the control rate; beyond them the continuous "
      "law the gains describe is not what the 10 kHz loop runs. **k_switch and nftsmc's k** span 1 to "
      "10,000 rad/s²: from far below the reaching condition (the paper's 0.3 N m disturbance is about 86 rad/s² "
      "on the motor side, docs/controllers.md) to far above the torque limit's equivalent (0.5 N m, about "
      "143 rad/s²), so a law that cannot reject the disturbance and a bang-bang law are both in the search "
      "space and the objective decides. **nftsmc** keeps the paper's p/q = 5/3 "
      "(the law needs 1 < p/q < 2); beta and alpha weight the ė and e terms over four and seven decades, "
      "lambda >= 1 as the law requires. **nn_itsmc**: the ranges of the `nn-params` task (docs/controllers.md, "
      "\"Tuning ranges\"), every default inside, widened where an earlier run's tuned gains sat at a bound "
      "(mu and k1 to 1e4, xi_f to 1e6, alpha2 down to 1.01, sigma up to 1000 1/s; then, where the tuned gains "
      "of the run before this one sat at a bound: nu down to 1e-4, alpha1 up to 3 (the paper's value), alpha2 "
      "up to 1.99, p_width down to 0.005 rad/s, xi_gamma down to 1e-7, leakage up to 1000 1/s, p_centre_max "
      "up to 30 rad/s). Bounds with a reason: alpha2 < 2 (the law needs 1 < alpha2 < 2), alpha1 >= 0.3 (below "
      "it the discrete chatter band (mu dt/2)^(1/(1-alpha1)) grows), sigma dt <= 0.1 and leakage dt <= 0.1 "
      "(an observer's bandwidth or a σ-modification's rate against the loop's), and two bottoms that switch a "
      "term off within an episode: nu = 1e-4 (the nu sig^a2 term of the surface) and xi_gamma = 1e-7 (the Gamma "
      "network's adaptation). "
      "The others are search ranges only: a tuned gain at one of them (listed below) is searched beyond it "
      "(\"Beyond the bounds\"). No controller tunes its switching "
      "function (all keep the paper's sign function) or the module's rotor inertia and gear ratio (the model, "
      "not gains). The budget is the same for every controller whatever the number of its gains, so the "
      "proposed controller searches a larger space with the same number of evaluations: that is part of what "
      "equal budget means.\n")
    at_bound = [f"{c} {g} = {v:.4g} ({side} of [{lo:g}, {hi:g}])"
                for c, g, v, lo, hi, _, side in bound_scan.gains_at_bound(tuning)]
    w("Tuned gains within 1 % of a bound of their range (of the range's span, on its scale): " +
      ("; ".join(at_bound) if at_bound else "none") + ". A gain at a bound the paragraph above gives a reason "
      "for is where the loop or the law ends; any other is a range still too narrow for this budget, unless "
      "the scan below finds no material gain beyond it.\n")
    if scan_dir:
        out.extend(bound_scan_section(tuning, scans, scan_dir, fig_dir, rel))
    if "convergence.png" in figs:
        w(f"![best objective against evaluations]({rel}/convergence.png)\n")

    # ---- held-out tables
    w("## Held-out results\n")
    for c in classes:
        h = held[c]
        w(f"### {CLASS_TITLES.get(c, c)} (`{c}`, {h.summary['episodes']} episodes)\n")
        w("| controller | diverged (95 % CI) | median total RMSE (rad) | p95 (rad) | max (rad) | median total variation of u (N m) |")
        w("|---|---|---|---|---|---|")
        for ctl in h.summary["controllers"]:
            s = h.stats(ctl)
            w(f"| {ctl} | {s['diverged']}/{s['n']} [{g3(s['ci'][0])}, {g3(s['ci'][1])}] | {g3(s['median'])} | "
              f"{g3(s['p95'])} | {g3(s['max'])} | {g3(s['tv'])} |")
        w("")
        w("| a | b | a better | b better | ties | sign test p | Holm | Wilcoxon p (n) |")
        w("|---|---|---|---|---|---|---|---|")
        shown = [(P, N), (P, F), (F, N)] + [(t, t + "_tuned") for t in by_type.keys() if t in h.summary["controllers"]] + \
            [(t + "_paper", t + "_tuned") for t in by_type.keys() if t + "_paper" in h.summary["controllers"]]
        for a, b in shown:
            aw, bw, ties, sp, hp, wp, wn = h.pair(a, b)
            w(f"| {a} | {b} | {aw} | {bw} | {ties} | {pval(sp)} | {pval(hp)} | {pval(wp)} ({wn}) |")
        w("")
        if f"rmse_total_cdf_{c}.png" in figs:
            w(f"![CDF of the total RMSE, {c}]({rel}/rmse_total_cdf_{c}.png)\n")

    # ---- two objectives together (its claims join the table below)
    pareto_claims = []
    if pareto_dir:
        lines, pareto_claims = two_objective_section(pareto_dir, classes, fig_dir, rel)
        out.extend(lines)

    # ---- claims
    w("## The paper's claims after a fair comparison\n")
    w("| claim (paper, Section \"Simulation\") | verdict | the numbers (held-out, tuned vs tuned) |")
    w("|---|---|---|")
    nf = held.get("no_fault")
    claims = []
    if nf:
        bad = []
        for ctl in (P, N, F):
            s = nf.stats(ctl)
            if not (s["median"] is not None and s["median"] < GOOD_TRACKING and s["diverged"] == 0):
                bad.append(ctl)
        nums = "; ".join(f"{ctl}: median {g3(nf.stats(ctl)['median'])} rad, {nf.stats(ctl)['diverged']} diverged"
                         for ctl in (P, N, F))
        claims.append(("Without fault all three methods track well", "**holds**" if not bad else
                       "**does not hold** for " + ", ".join(bad), nums))
        # the defaults too: the paper compares its tuned controller with baselines it did not tune
        for suffix, which in (("", "the shipped default gains"), ("_paper", "the paper's gains (preset: paper)")):
            names = [t + suffix for t in ("nn_itsmc", "pid_smc", "nftsmc") if t + suffix in nf.summary["controllers"]]
            if not names:
                continue
            dbad = [t for t in names if not (nf.stats(t)["median"] < GOOD_TRACKING and nf.stats(t)["diverged"] == 0)]
            claims.append((f"(the same with {which}, untuned)", "**holds**" if not dbad else
                           "**does not hold** for " + ", ".join(dbad),
                           "; ".join(f"{t}: median {g3(nf.stats(t)['median'])} rad" for t in names)))
        for x, y, text in [(F, N, "Without fault NFTSMC tracks better than PID-SMC"),
                           (P, F, "Without fault the proposed controller tracks better than NFTSMC"),
                           (P, N, "Without fault the proposed controller tracks better than PID-SMC")]:
            aw, bw, _, _, hp, _, _ = nf.pair(x, y)
            v, why = verdict(aw, bw, hp, x, y)
            claims.append((text, v, why))
        for y in (N, F):
            xw, yw, sp = nf.tv_pair(P, y)
            v, why = verdict(xw, yw, sp, P, y)
            claims.append((f"The proposed controller's command is smoother than {PAPER[types[y[:-6]]]}'s "
                           "(less chattering; total variation of u, no fault)", v,
                           why.replace("better", "smoother")))
    for c in fault_classes:
        h = held[c]
        for y in (N, F):
            aw, bw, _, _, hp, _, _ = h.pair(P, y)
            v, why = verdict(aw, bw, hp, P, y)
            claims.append((f"Under faults ({CLASS_TITLES.get(c, c)}) the proposed controller is more robust than "
                           f"{PAPER[types[y[:-6]]]} (smaller total RMSE)", v, why))
        lost = []
        for y in (N, F):
            s = h.stats(y)
            if s["diverged"] > 0 or (s["median"] is not None and s["median"] > LOST):
                lost.append(y)
        nums = "; ".join(f"{y}: {h.stats(y)['diverged']} diverged, median {g3(h.stats(y)['median'])} rad, "
                         f"p95 {g3(h.stats(y)['p95'])} rad" for y in (N, F))
        claims.append((f"Under faults ({CLASS_TITLES.get(c, c)}) PID-SMC and NFTSMC lose stability "
                       f"(read here: a tuned baseline diverges or its median total RMSE exceeds {LOST:g} rad)",
                       "**holds** for " + ", ".join(lost) if lost else "**does not hold**", nums))
    claims += pareto_claims
    for text, v, why in claims:
        w(f"| {text} | {v} | {why} |")
    w("")
    held_ = [t for t, v, _ in claims if v.startswith("**holds**")]
    notheld = [t for t, v, _ in claims if not v.startswith("**holds**")]
    w("**In short.** Survive the fair comparison: " + ("; ".join(held_) if held_ else "none") + ". "
      "Do not (reversed, not shown, or failing): " + ("; ".join(notheld) if notheld else "none") + ".\n")
    w("What this does not show: the verdicts hold for the drawn ranges of the campaign files "
      "(`scenarios/fair_comparison/`), 2 s episodes on the shipped arm mrm3 and the search ranges above; "
      "a p-value below 0.05 says the split is unlikely to be chance in these episodes, not that it holds "
      "outside them. The tuner optimised a sum over only " + str(ep) + " training episodes, so a controller's "
      "tuned gains can be worse than its defaults on held-out episodes (the `X` vs `X_tuned` rows say where).\n")
    with open(report, "w") as f:
        f.write(doc_seal.seal_whole("\n".join(out), "scripts/fair_comparison.sh (scripts/fair_comparison_report.py)"))


if __name__ == "__main__":
    main(sys.argv)
