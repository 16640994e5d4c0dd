#!/usr/bin/env python3
"""Writes docs/fair_comparison.md from an `mrm-ftc tune` output directory.

Usage: fair_comparison_report.py TUNE_DIR REPORT.md FIGURES_DIR [NOTE]
TUNE_DIR is the output of `mrm-ftc tune scenarios/fair_comparison/tuning.yaml` (tuning.json,
history.csv, held_out/CLASS/{summary.json,episodes.csv,figures/}, figures/convergence.png).
The figures are copied into FIGURES_DIR (linked from the report relative to it). Every verdict is
computed here from those numbers by the rules the report states; nothing is written by hand.
NOTE (optional) is one paragraph put under the title (e.g. which defaults were on main).
Needs only the standard library.
"""
import csv
import json
import math
import os
import shutil
import sys

ALPHA = 0.05  # the significance level of every verdict
GOOD_TRACKING = 0.01  # rad: "tracks well" = held-out median total RMSE below this, none diverged
PAPER = {"pid_smc": "PID-SMC", "nftsmc": "NFTSMC", "nn_itsmc": "the proposed controller"}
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

    def pair(self, x, y):
        """(x wins, y wins, ties, sign p, wilcoxon p, wilcoxon n) on the total RMSE."""
        for p in self.summary["pairs"]:
            if (p["a"], p["b"]) == (x, y):
                return p["a_wins"], p["b_wins"], p["ties"], p["sign_test_p"], p["wilcoxon_p"], p["wilcoxon_n"]
            if (p["a"], p["b"]) == (y, x):
                return p["b_wins"], p["a_wins"], p["ties"], p["sign_test_p"], p["wilcoxon_p"], p["wilcoxon_n"]
        fail(f"{self.name}: no pair {x} / {y}")

    def tv_pair(self, x, y):
        """(x smoother, y smoother, sign p): paired on the total variation of u, both finished."""
        by = {}
        for r in self.rows:
            if r["diverged"] == "0":
                by.setdefault(r["episode"], {})[r["controller"]] = total_variation(r, self.dof)
        xw = sum(1 for e in by.values() if x in e and y in e and e[x] < e[y])
        yw = sum(1 for e in by.values() if x in e and y in e and e[y] < e[x])
        return xw, yw, sign_test_p(xw, yw)


def verdict(x_wins, y_wins, p, x, y):
    if p is not None and p < ALPHA and x_wins > y_wins:
        return "**holds**", f"{x} better in {x_wins}, {y} in {y_wins} episodes (sign test p = {pval(p)})"
    if p is not None and p < ALPHA and y_wins > x_wins:
        return "**reversed**", f"{y} better in {y_wins}, {x} in {x_wins} episodes (sign test p = {pval(p)})"
    return "**not shown**", f"{x} better in {x_wins}, {y} in {y_wins} episodes (sign test p = {pval(p)})"


def main(argv):
    if len(argv) not in (4, 5):
        fail("usage: fair_comparison_report.py TUNE_DIR REPORT.md FIGURES_DIR [NOTE]")
    tune_dir, report, fig_dir = argv[1], argv[2], argv[3]
    note = argv[4] if len(argv) == 5 else ""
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
    w(f"- **Verdict rule**: a claim \"X is better than Y\" **holds** when X has the smaller total RMSE in more "
      f"held-out episodes than Y and the exact sign test gives p < {ALPHA} (a diverged run loses to a finished "
      f"one); **reversed** when Y wins that way; **not shown** otherwise. Tuned is compared with tuned: that is "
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
      "kp, ki span decades around the paper's 230 and 98 on a log scale (surface bandwidths from far below to "
      "above what the 10 kHz loop and the 0.5 N m limit can follow). **k_switch and nftsmc's k** span 1 to "
      "10,000 rad/s²: from far below the reaching condition (the paper's 0.3 N m disturbance is about 86 rad/s² "
      "on the motor side, docs/controllers.md) to far above the torque limit's equivalent (0.5 N m, about "
      "143 rad/s²), so a law that cannot reject the disturbance and a bang-bang law are both in the search "
      "space and the objective (with its chattering term) decides. **nftsmc** keeps the paper's p/q = 5/3 "
      "(the law needs 1 < p/q < 2); beta and alpha weight the ė and e terms over four decades, lambda >= 1 as "
      "the law requires. **nn_itsmc**: the ranges of the `nn-params` task (docs/controllers.md, \"Tuning "
      "ranges\"), every default inside. No controller tunes its switching function (all keep the paper's sign "
      "function) or the module's rotor inertia and gear ratio (the model, not gains). The budget is the same "
      "for every controller whatever the number of its gains, so the proposed controller searches a larger "
      "space with the same number of evaluations: that is part of what equal budget means.\n")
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
        w("| a | b | a better | b better | ties | sign test p | Wilcoxon p (n) |")
        w("|---|---|---|---|---|---|---|")
        shown = [(P, N), (P, F), (F, N)] + [(t, t + "_tuned") for t in by_type.keys() if t in h.summary["controllers"]] + \
            [(t + "_paper", t + "_tuned") for t in by_type.keys() if t + "_paper" in h.summary["controllers"]]
        for a, b in shown:
            aw, bw, ties, sp, wp, wn = h.pair(a, b)
            w(f"| {a} | {b} | {aw} | {bw} | {ties} | {pval(sp)} | {pval(wp)} ({wn}) |")
        w("")
        if f"rmse_total_cdf_{c}.png" in figs:
            w(f"![CDF of the total RMSE, {c}]({rel}/rmse_total_cdf_{c}.png)\n")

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
            aw, bw, _, sp, _, _ = nf.pair(x, y)
            v, why = verdict(aw, bw, sp, x, y)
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
            aw, bw, _, sp, _, _ = h.pair(P, y)
            v, why = verdict(aw, bw, sp, P, y)
            claims.append((f"Under faults ({CLASS_TITLES.get(c, c)}) the proposed controller is more robust than "
                           f"{PAPER[types[y[:-6]]]} (smaller total RMSE)", v, why))
        lost = []
        for y in (N, F):
            s = h.stats(y)
            if s["diverged"] > 0 or (s["median"] is not None and s["median"] > 0.1):
                lost.append(y)
        nums = "; ".join(f"{y}: {h.stats(y)['diverged']} diverged, median {g3(h.stats(y)['median'])} rad, "
                         f"p95 {g3(h.stats(y)['p95'])} rad" for y in (N, F))
        claims.append((f"Under faults ({CLASS_TITLES.get(c, c)}) PID-SMC and NFTSMC lose stability "
                       "(read here: a tuned baseline diverges or its median total RMSE exceeds 0.1 rad)",
                       "**holds** for " + ", ".join(lost) if lost else "**does not hold**", nums))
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
        f.write("\n".join(out))


if __name__ == "__main__":
    main(sys.argv)
