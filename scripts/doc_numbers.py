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
  doc_numbers.py mujoco_agreement MRM_FTC OUT
                                     the MuJoCo plant's agreement test (the build's
                                     tests/test_mujoco_plant beside MRM_FTC), its report kept
"""
import csv
import json
import math
import os
import re
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import doc_seal  # noqa: E402

HERE = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))

BEGIN = "<!-- generated: {name} (scripts/doc_figures.py update {group}; not by hand) -->"
END = "<!-- end generated: {name} -->"  # sealed when written: replace_fragment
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
    """One run's summary.json and trajectory.csv (every written row; columns as lists of float,
    the file read when a column is first asked for)."""

    def __init__(self, out, scenario, controller):
        self.dir = os.path.join(out, scenario, controller)
        with open(os.path.join(self.dir, "summary.json")) as f:
            self.summary = json.load(f)
        self.rows = None  # text; each column is converted once, when it is read
        self._column = {}
        self.dof = len(self.summary["joints"])

    def column(self, name):
        if self.rows is None:
            with open(os.path.join(self.dir, "trajectory.csv")) as f:
                rows = list(csv.reader(f))
            self.columns = {n: i for i, n in enumerate(rows[0])}
            self.rows = rows[1:]
        if name not in self._column:
            i = self.columns[name]
            self._column[name] = [float(r[i]) for r in self.rows]
        return self._column[name]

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


# ---- docs/controllers.md: the design decisions (scenarios/design/controller_decisions.yaml, a
# study on scenarios/paper_no_fault.yaml: runs in OUT/no_fault/NAME/) and the paper-against-default
# table (the paper's study, scenarios/paper_study.yaml: runs in OUT/SCENARIO/CONTROLLER/) ----

_runs = {}


def _run(out, scenario, name):
    key = (out, scenario, name)
    if key not in _runs:
        _runs[key] = Run(out, scenario, name)
    return _runs[key]


def _design(out, name):
    return _run(out, "no_fault", name)


def sci(x):
    """Two significant digits, as docs/controllers.md writes them: 0.28, 12, 1.4e-4, 2.1e3."""
    if x is None or not math.isfinite(x):
        return "-"
    if x == 0:
        return "0"
    if 100 <= abs(x) < 1000:
        return f"{x:.0f}"
    if 0.01 <= abs(x) < 100:
        return f"{x:.2g}"
    m, e = f"{x:.1e}".split("e")
    return f"{m}e{int(e)}"


def _j(values, fmt=sci):
    """Per-joint values as the doc writes them: a / b / c."""
    return " / ".join(fmt(v) for v in values)


def _pct(x):
    """A fraction in per cent, two significant digits ("0", "0.62", "29", "100")."""
    v = 100 * x
    return "0" if v == 0 else f"{v:.0f}" if v >= 10 else f"{v:.2g}"


def _after(r, t0=1.0):
    return [r.window_rmse(j, t0, r.summary["duration_s"] + 1.0) for j in range(1, r.dof + 1)]


def _gain(r, name, j=0):
    return r.summary["provenance"]["controller"]["gains"][name][j]


def _b(r, j=0):
    """B = 1/(I_m gamma) of joint j+1, from the gains the run recorded (1/(kg m^2))."""
    return 1.0 / (_gain(r, "rotor_inertia", j) * _gain(r, "gear_ratio", j))


def _median(values):
    v = sorted(values)
    n = len(v)
    return v[n // 2] if n % 2 else 0.5 * (v[n // 2 - 1] + v[n // 2])


def _quantile(values, q):
    v = sorted(values)
    return v[min(len(v) - 1, int(q * (len(v) - 1) + 0.5))]


def _rms(values):
    return math.sqrt(sum(x * x for x in values) / len(values))


def _tv(r):
    return [j["u_total_variation_Nm"] for j in r.summary["joints"]]


def _sat(r):
    return [j["saturated_fraction"] for j in r.summary["joints"]]


def _max_abs(r, column):
    return [max(abs(x) for x in r.column(f"{column}{j}")) for j in range(1, r.dof + 1)]


def _at(r, column, j, t):
    """The value of column j at the written row nearest to t (s)."""
    ts = r.column("t")
    k = min(range(len(ts)), key=lambda i: abs(ts[i] - t))
    return r.column(f"{column}{j}")[k]


def controllers_loop_resolution(out):
    full, manifold = _design(out, "paper_full"), _design(out, "nn_itsmc_paper")
    return (f"- *Measured* (`scenarios/paper_no_fault.yaml`, `preset: paper`, whole-run RMSE, joints 1–3): "
            f"`full` {_j(full.rmse())} rad, `manifold` {_j(manifold.rmse())} rad.")


def controllers_alpha1(out):
    paper, dflt = _design(out, "nn_itsmc_paper"), _design(out, "nn_itsmc")
    rates = []
    for j in range(1, paper.dof + 1):
        mu, a1 = _gain(paper, "mu", j - 1), _gain(paper, "alpha1", j - 1)
        rates.append(_median([mu * abs(c) ** (a1 - 1) for c in paper.column(f"chi{j}") if c != 0.0]))
    chi = [_median([abs(c) for c in dflt.column(f"chi{j}")]) for j in range(1, dflt.dof + 1)]
    lines = [f"- *Paper values, measured:* the median of mu \\|chi\\|^(a1−1) over the run is {_j(rates)} 1/s on "
             f"joints 1–3, a time constant of {_j([1 / x for x in rates])} s. After 1 s the RMSE is still "
             f"{_j(_after(paper))} rad. With the defaults the median \\|chi\\| is {_j(chi)} rad/s.",
             "- *Measured, with the other defaults held:* the RMSE after 1 s, joints 1–3, is"]
    for name, label in (("alpha1_3", "3"), ("alpha1_1", "1"), ("alpha1_2_3", "2/3"), ("nn_itsmc", "1/2 (default)")):
        lines.append(f"  - alpha1 = {label}: {_j(_after(_design(out, name)))} rad;")
    lines[-1] = lines[-1][:-1] + "."
    return "\n".join(lines)


def controllers_f_network(out):
    paper, paper_off = _design(out, "nn_itsmc_paper"), _design(out, "paper_f_off")
    dflt, off, big = _design(out, "nn_itsmc"), _design(out, "f_off"), _design(out, "xi_f_2500")

    def share(r):
        return [x / _b(r, j) for j, x in enumerate(_max_abs(r, "f_hat"))]

    def rms_ratio(r):
        return [_rms(r.column(f"f_hat{j}")) / _b(r, j - 1) / _rms(r.column(f"u{j}")) for j in range(1, r.dof + 1)]

    same = max(abs(a - b) / b for a, b in zip(paper.rmse(), paper_off.rmse()))
    u_rms = [_rms(paper.column(f"u{j}")) for j in range(1, paper.dof + 1)]
    ratios = rms_ratio(dflt)
    return "\n".join([
        f"- *Paper values, measured:* max \\|F_hat\\|/B, the F network's share of the command, is {_j(share(paper))} "
        f"N m; the RMS command is {_j(u_rms)} N m. Runs with and without the network (`f_network: false`) differ "
        f"in RMSE by at most {sci(same)} relative.",
        f"- *Measured, defaults:* max \\|F_hat\\|/B is {_j(share(dflt))} N m, and its RMS is "
        f"{100 * min(ratios):.2g}–{100 * max(ratios):.2g} % of the RMS command. Whole-run RMSE with and without "
        "the network:",
        "",
        "  | F network | RMSE joints 1–3 (rad) |",
        "  |---|---|",
        f"  | on (default) | {_j(dflt.rmse())} |",
        f"  | off (`f_network: false`) | {_j(off.rmse())} |",
        "",
        f"  xi_f = 2500 gives {_j(big.rmse())} rad."])


def _p_rank(r, samples):
    """Singular values of [Phi_p(|s_k|)] (5 nodes of the run's p layout) over the visited |s|, and
    how many are above 1 % of the largest; the largest variation of one activation."""
    import numpy as np
    out = []
    for j in range(1, r.dof + 1):
        lo, hi, b = (_gain(r, n, j - 1) for n in ("p_centre_min", "p_centre_max", "p_width"))
        centres = np.linspace(lo, hi, 5)
        x = np.abs(np.array(r.column(f"s{j}")))[samples]
        phi = np.exp(-(x[:, None] - centres[None, :]) ** 2 / (2 * b * b))
        sv = np.linalg.svd(phi, compute_uv=False)
        out.append((int((sv > 0.01 * sv[0]).sum()), sv[1] / sv[0], float((phi.max(0) - phi.min(0)).max())))
    return out


def controllers_p_network(out):
    paper, dflt = _design(out, "nn_itsmc_paper"), _design(out, "nn_itsmc")
    layout, unscaled = _design(out, "p_paper_layout"), _design(out, "p_unscaled")
    abs_s = [[abs(x) for x in dflt.column(f"s{j}")] for j in range(1, dflt.dof + 1)]
    p99 = [_quantile(a, 0.99) for a in abs_s]
    smax = [max(a) for a in abs_s]
    everything = slice(None)
    rp, rd = _p_rank(paper, everything), _p_rank(dflt, everything)
    return "\n".join([
        f"- *Visited input, measured (defaults):* \\|s\\| has a 99th percentile of {_j(p99)} rad/s and a maximum "
        f"(the start-up) of {_j(smax)} rad/s.",
        f"- *Paper values, measured:* the largest variation of one activation over the visited \\|s\\| is "
        f"{_j([x[2] for x in rp], p2)}; the effective rank (singular values of [Phi(\\|s_k\\|)] above 1 % of the "
        f"largest) is **{_j([x[0] for x in rp], str)}** (the second singular value is {_j([x[1] for x in rp], p2)} "
        "of the first).",
        f"- *Measured, defaults:* the effective rank is {_j([x[0] for x in rd], str)}.",
        f"- *Effect on tracking, measured:* with the paper's layout (and xi_p = 500, other defaults held) the RMSE "
        f"after 1 s is {_j(_after(layout))} rad; with the default layout it is {_j(_after(dflt))} rad. The default "
        f"layout *without* the xi_p scaling has a whole-run RMSE of {sci(unscaled.rmse()[1])} rad on joint 2, "
        f"against {sci(dflt.rmse()[1])} with it."])


def controllers_windup(out):
    paper, dflt = _design(out, "nn_itsmc_paper"), _design(out, "nn_itsmc")
    growth = [f"{sci(_at(paper, 'p_hat', j, 5.0))} → {sci(_at(paper, 'p_hat', j, 20.0))}" for j in range(1, paper.dof + 1)]
    lines = [f"*Paper values, no fault, measured:* p_hat reaches {', '.join(growth)} rad/s² on joints 1–3 (5 s → "
             "20 s). The sgn command chatters between the limits:",
             "",
             "| joint | 1 | 2 | 3 |",
             "|---|---|---|---|",
             "| time saturated | " + " | ".join(f"{_pct(x)} %" for x in _sat(paper)) + " |",
             "| TV of u (N m) | " + " | ".join(sci(x) for x in _tv(paper)) + " |"]
    return "\n".join(lines)


def controllers_leakage(out):
    lines = ["| leakage (1/s) | time saturated, joints 2 / 3 | TV of u, joint 2 (N m) | RMSE after 1 s, joint 3 (rad) |",
             "|---|---|---|---|"]
    for name, label in (("leakage_0", "0"), ("leakage_0_3", "0.3"), ("nn_itsmc", "1 (default)"), ("leakage_3", "3")):
        r = _design(out, name)
        s = _sat(r)
        lines.append(f"| {label} | {_pct(s[1])} % / {_pct(s[2])} % | {sci(_tv(r)[1])} | {sci(_after(r)[2])} |")
    d = _design(out, "nn_itsmc")
    lines += ["", f"Defaults, no fault: saturated {' / '.join(_pct(x) + ' %' for x in _sat(d))}, TV of u "
              f"{_j(_tv(d))} N m on joints 1–3."]
    return "\n".join(lines)


def controllers_observation4(out):
    rows = [("nn_itsmc_paper", "nn_itsmc (paper; manifold, sign)"), ("paper_saturation", "nn_itsmc, switching: saturation"),
            ("paper_p_off", "nn_itsmc, p_network: false"),
            ("paper_p_eps_off", "nn_itsmc, p_network and eps_adaptation false"),
            ("paper_full", "nn_itsmc, loop_resolution: full"), ("pd_jtf", "pd_jtf"),
            ("computed_torque", "computed_torque"), ("pid_smc_paper", "pid_smc (paper, k = 20 rad/s²)"),
            ("nftsmc_paper", "nftsmc (paper, k = 20 rad/s²)")]
    lines = ["   | controller | RMSE, joints 1–3 (rad) | saturated (%) | TV of u (N m) |", "   |---|---|---|---|"]
    for name, label in rows:
        r = _design(out, name)
        lines.append(f"   | {label} | {_j(r.rmse())} | {_j(_sat(r), _pct)} | {_j(_tv(r))} |")
    return "\n".join(lines)


def controllers_switching(out):
    rows = [("pid_smc", "pid_smc, default (117 rad/s², sign)"),
            ("pid_smc_saturation", "pid_smc, 117 rad/s², saturation (φ = 0.05)"),
            ("nftsmc", "nftsmc, default (117 rad/s², sign)"),
            ("nftsmc_saturation", "nftsmc, 117 rad/s², saturation (φ = 1e-3)")]
    lines = ["| controller | joint 1 | joint 2 | joint 3 |", "|---|---|---|---|"]
    for name, label in rows:
        r = _design(out, name)
        lines.append(f"| {label} | " + " | ".join(f"{sci(e)} / {_pct(s)} % / {sci(v)}" for e, s, v in
                                                  zip(r.rmse(), _sat(r), _tv(r))) + " |")
    return "\n".join(lines)


def controllers_paper_vs_default(out):
    """Reads the paper's study (group reproduce): nn_itsmc_paper and nn_itsmc on each scenario."""
    lines = ["| scenario | gains | RMSE, joints 1 / 2 / 3 | RMSE after 1 s | saturated (%) | TV of u (N m) | max \\|u\\| (N m) |",
             "|---|---|---|---|---|---|---|"]
    for sc in ("no_fault", "fault", "fault_physical"):
        for name, label in (("nn_itsmc_paper", "paper"), ("nn_itsmc", "default")):
            r = _run(out, sc, name)
            lines.append(f"| {sc} | {label} | {_j(r.rmse())} | {_j(_after(r))} | {_j(_sat(r), _pct)} | {_j(_tv(r))} | "
                         f"{_j(_max_abs(r, 'u'))} |")
    lines.append("")
    for sc in ("no_fault_joint_side", "fault_joint_side"):
        d, p = _run(out, sc, "nn_itsmc"), _run(out, sc, "nn_itsmc_paper")
        lines.append(f"- `{sc}` (the disturbance read on the joint side): RMSE {_j(d.rmse())} rad with the defaults, "
                     f"{_j(p.rmse())} with the paper's values.")
    p, d = _run(out, "fault_physical", "nn_itsmc_paper"), _run(out, "fault_physical", "nn_itsmc")
    lines.append(f"- `fault_physical`, joint 2: the largest eps_hat is {sci(_max_abs(p, 'eps_hat')[1])} rad/s², "
                 f"\\|Gamma_hat\\| {sci(_max_abs(p, 'gamma_hat')[1])} N m and \\|u\\| {sci(_max_abs(p, 'u')[1])} N m with "
                 f"the paper's values; {sci(_max_abs(d, 'eps_hat')[1])}, {sci(_max_abs(d, 'gamma_hat')[1])} and "
                 f"{sci(_max_abs(d, 'u')[1])} with the defaults. The largest \\|I\\| (the surface's integral) with the "
                 f"defaults: {sci(max(_max_abs(d, 'integral')))} rad/s.")
    return "\n".join(lines)


# ---- docs/reproduction.md: the paper's study (group reproduce) and the switching-gain sensitivity
# (the design study's pid_smc_k150 and nftsmc_k150, group controllers) ----

def _study_table(out, table, level):
    """A table reproduce wrote (OUT/TABLE.md) without its title and note, its sections at LEVEL."""
    with open(os.path.join(out, table + ".md")) as f:
        lines = f.read().splitlines()
    keep = [("#" * level + " " + line[3:]) if line.startswith("## ") else line
            for line in lines if not line.startswith("# ") and not line.startswith("Each cell:")]
    return "\n".join(keep).strip("\n") + "\n"


def reproduction_table1(out):
    return _study_table(out, "table1", 3)


def reproduction_joint_side(out):
    return _study_table(out, "sensitivity_disturbance_side", 4)


def reproduction_saturation(out):
    """The saturated fractions and total variations of the baselines' three readings, no fault."""
    def spans(names):
        runs = [_run(out, "no_fault", n) for n in names]
        sat = [x for r in runs for x in _sat(r)]
        tv = [x for r in runs for x in _tv(r)]
        s = _pct(min(sat)) if _pct(min(sat)) == _pct(max(sat)) else f"{_pct(min(sat))}–{_pct(max(sat))}"
        return f"{s} %", f"{sci(min(tv))}–{sci(max(tv))} N m"
    nm, dflt, lit = (spans([f"{c}{s}" for c in ("pid_smc", "nftsmc")]) for s in ("_paper_Nm", "", "_paper"))
    return (f"Without fault, the k = 20 N m rows are saturated {nm[0]} of the time (total variation of u "
            f"{nm[1]} over 20 s, per joint), the default baselines {dflt[0]} ({dflt[1]}), the literal "
            f"k = 20 rad/s² rows {lit[0]} ({lit[1]}).")


def reproduction_observer(out):
    """Claim 5: the observer's gap Omega_hat - Upsilon after 2 s, no fault."""
    lines = ["| Ω̂ − Υ after 2 s (rad/s²) | paper's values | defaults |", "|---|---|---|"]
    gaps = {}
    for name in ("nn_itsmc_paper", "nn_itsmc"):
        r = _run(out, "no_fault", name)
        t = r.column("t")
        gaps[name] = [[o - u for ti, o, u in zip(t, r.column(f"omega_hat{j}"), r.column(f"upsilon{j}")) if ti >= 2.0]
                      for j in range(1, r.dof + 1)]
    row1 = [f"{sci(_rms(g[0]))} / {sci(max(abs(x) for x in g[0]))}" for g in gaps.values()]
    row23 = [f"{sci(max(abs(x) for x in g[1]))} / {sci(max(abs(x) for x in g[2]))}" for g in gaps.values()]
    lines.append(f"| joint 1, RMS / at most | {row1[0]} | {row1[1]} |")
    lines.append(f"| joints 2 / 3, at most | {row23[0]} | {row23[1]} |")
    return "\n".join(lines)


def reproduction_k150(out):
    rows = [("pid_smc_k150", "PID-SMC, k_switch = 150"), ("nftsmc_k150", "NFTSMC, k = 150"),
            ("nn_itsmc_paper", "Proposed (`preset: paper`)"), ("nn_itsmc", "Proposed (defaults)")]
    lines = ["| controller | RMSE joints 1 / 2 / 3 (rad) | time saturated, joints 1 / 2 / 3 | total variation of u (N m) |",
             "|---|---|---|---|"]
    for name, label in rows:
        r = _design(out, name)
        lines.append(f"| {label} | {_j(r.rmse())} | {' / '.join(_pct(x) + ' %' for x in _sat(r))} | {_j(_tv(r))} |")
    return "\n".join(lines)


def reproduction_claims(out):
    """The numbers behind docs/reproduction.md's "Which of the paper's claims hold"."""
    import yaml
    with open(os.path.join(HERE, "scenarios", "paper_study.yaml")) as f:
        published = yaml.safe_load(f)["published"]

    def r(sc, name):
        return _run(out, sc, name)

    def rng(values):
        return f"{sci(min(values))}–{sci(max(values))}"

    names = [n for n in os.listdir(os.path.join(out, "no_fault")) if os.path.isdir(os.path.join(out, "no_fault", n))]
    lit = [x for c in ("pid_smc_paper", "nftsmc_paper") for x in r("no_fault", c).rmse()]
    side = [x for sc in ("no_fault_joint_side", "fault_joint_side") for n in names for x in r(sc, n).rmse()]
    paper, dflt = r("no_fault", "nn_itsmc_paper"), r("no_fault", "nn_itsmc")
    ratio = [a / b for a, b in zip(paper.rmse(), published["no_fault"]["nn_itsmc"])]
    def order(suffix):
        side_runs = {c: r("no_fault_joint_side", c + suffix) for c in ("pid_smc", "nftsmc", "nn_itsmc")}
        return " < ".join(f"{c} ({sci(max(side_runs[c].rmse()))})"
                          for c in sorted(side_runs, key=lambda c: max(side_runs[c].rmse())))
    change = max(abs(a / b - 1) for n in names for a, b in zip(r("fault", n).rmse(), r("no_fault", n).rmse()))
    phys = {n: r("fault_physical", n) for n in names}
    pp, pd = phys["nn_itsmc_paper"], phys["nn_itsmc"]
    p_hat = [_at(paper, "p_hat", j, 20.0) for j in range(1, paper.dof + 1)]
    lines = [
        f"- (1) no fault, RMSE over the joints: the literal k = 20 rad/s² baselines {rng(lit)} rad; the defaults "
        f"PID-SMC {rng(r('no_fault', 'pid_smc').rmse())} and NFTSMC {rng(r('no_fault', 'nftsmc').rmse())} rad; "
        f"every row of the joint-side reading {rng(side)} rad.",
        f"- (2) the proposed controller, no fault: paper values {_j(paper.rmse())} rad ({_j(ratio)} × the paper's "
        f"Table 1); defaults {_j(dflt.rmse())} rad, {_j(_after(dflt))} after the first second. Joint-side "
        f"reading, no fault, by the largest joint RMSE (rad): with the paper's gains {order('_paper')}; with the "
        f"defaults {order('')}.",
        f"- (3) paper values, no fault: p_hat at 20 s {_j(p_hat)} rad/s², the command up to {_j(_max_abs(paper, 'u'))} "
        f"N m, saturated {' / '.join(_pct(x) + ' %' for x in _sat(paper))}; defaults: saturated at most "
        f"{_pct(max(_sat(dflt)))} %, total variation of u {rng(_tv(dflt))} N m over 20 s.",
        f"- (4) the faults as Eq. 2 writes them change a run's RMSE by at most {100 * change:.2g} % (any controller, "
        f"joint). Physical reading: joint 2's RMSE {rng([x.rmse()[1] for x in phys.values()])} rad over the "
        f"controllers; the proposed controller's joint 1 {sci(pd.rmse()[0])} rad (defaults); joint 3 "
        f"{sci(pd.rmse()[2])} rad with the defaults, {sci(pp.rmse()[2])} with the paper's values. Paper values: "
        f"joint 2's eps_hat up to {sci(_max_abs(pp, 'eps_hat')[1])} rad/s², its command up to "
        f"{sci(_max_abs(pp, 'u')[1])} N m; defaults: eps_hat up to {sci(_max_abs(pd, 'eps_hat')[1])}, the command "
        f"up to {sci(_max_abs(pd, 'u')[1])} N m.",
    ]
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
    end = re.compile(r"<!-- end generated: " + re.escape(name) + r"(?: sha256=[0-9a-f]+)? -->").search(text, m.end())
    if end is None:
        return None
    return m.end(), end.start()


def replace_fragment(text, name, body):
    """TEXT with NAME's fragment replaced by BODY and its closing marker sealed with BODY's digest
    (scripts/doc_seal.py: ctest doc_seals fails when the text is then edited by hand)."""
    start, end = fragment_span(text, name)
    close = text.index("-->", end) + len("-->")
    return text[:start] + body + f"<!-- end generated: {name} sha256={doc_seal.digest(body)} -->" + text[close:]


def render(name, out):
    fn = globals().get(name)
    if fn is None or name.startswith("_"):
        raise SystemExit(f"doc_numbers: no fragment {name} in scripts/doc_numbers.py")
    return fn(out).rstrip("\n") + "\n"


# ---- docs/model.md: the MuJoCo plant against ours (tests/mujoco/test_mujoco_plant.cpp) ----

AGREEMENT = re.compile(r"\[ MuJoCo   \] (.*): max \|q_ours - q_mujoco\| = (\S+) rad, "
                       r"max \|tau_s diff\| = (\S+) N m over (\d+) instants")


def mujoco_agreement_run(mrm_ftc, out):
    test = os.path.join(os.path.dirname(os.path.abspath(mrm_ftc)), "tests", "test_mujoco_plant")
    if not os.path.exists(test):
        raise SystemExit(f"doc_numbers: {test} does not exist (the build has no MuJoCo: libmujoco-dev)")
    os.makedirs(out, exist_ok=True)
    env = dict(os.environ, MRM_SOURCE_DIR=HERE)
    r = subprocess.run([test, "--gtest_filter=MujocoPlant.*"], env=env, capture_output=True, text=True)
    if r.returncode != 0:
        raise SystemExit(f"doc_numbers: {test} failed ({r.returncode}):\n{r.stdout[-2000:]}")
    with open(os.path.join(out, "agreement.txt"), "w") as f:
        f.write(r.stdout)


def mujoco_agreement(out):
    """The table of the agreement test's own report lines (two significant digits)."""
    with open(os.path.join(out, "agreement.txt")) as f:
        found = AGREEMENT.findall(f.read())
    if not found:
        raise SystemExit("doc_numbers: the agreement test printed no report line")
    lines = ["| run (both plants, 1 s at 10 kHz) | max \\|q_ours − q_MuJoCo\\| (rad) | max \\|τ_s diff\\| (N m, joint side) |",
             "|---|---|---|"]
    for what, q, tau, _ in found:
        lines.append(f"| {what} | {float(q):.2g} | {float(tau):.2g} |")
    return "\n".join(lines)


def markers_in(text):
    """[(name, group)] of every BEGIN marker in the text."""
    return MARKER.findall(text)


def main(argv):
    if len(argv) == 4 and argv[1] == "arms":
        arms_run(argv[2], argv[3])
        return 0
    if len(argv) == 4 and argv[1] == "mujoco_agreement":
        mujoco_agreement_run(argv[2], argv[3])
        return 0
    print(__doc__, file=sys.stderr)
    return 64


if __name__ == "__main__":
    sys.exit(main(sys.argv))
