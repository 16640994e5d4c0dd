#!/usr/bin/env bash
# The roofline line of issue 23 (docs/performance.md, "Roofline of a closed-loop period"):
# floating-point operations per closed-loop period (counted in software: bench/roofline_count,
# flops::Counted of bench/flop_count.hpp, because this machine has no hardware counters), the
# achieved GFLOP/s per core on the scalar path (--lanes 1) and the lockstep path (--lanes W, the
# dispatched width), and the share of the core's peak for the instruction set in use.
#
# Per campaign (tests/fixtures/campaigns/fault_robustness.yaml, bench/ur5_fault_campaign.yaml):
#   - FLOPs: roofline_count on the campaign's base scenario (its duration grid applied) with each of
#     the campaign's controllers; the per-period mean over the controllers (each runs the same
#     episodes). The base draw's values only: the draws change a few branches (solver
#     iterations, sin/cos memo misses), not the structure;
#   - time: `mrm-ftc campaign FILE --workers 1 --no-figures --lanes L`, L = 1 and W, ROUNDS rounds
#     alternating, CPU time (user + sys; the whole command: loading, validation and set-up
#     included, so the figure is a lower bound of the loop's rate), median; episodes.csv of
#     --lanes W bitwise that of --lanes 1, and no diverged run (the periods are then all run);
#   - peak: from lscpu / /proc/cpuinfo (model, MHz, flags) and the stated assumptions below.
# Usage: bench/roofline.sh BUILD [ROUNDS [RECORD.md]]
# With RECORD.md the report replaces the block "<!-- begin roofline.sh -->" ... "<!-- end
# roofline.sh -->" there (bench/record_block.py).
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
cd "$here/.."
build=$1 rounds=${2:-3} record=${3:-}
exe=$build/mrm-ftc count=$build/bench/roofline_count
for f in "$exe" "$count"; do [[ -x $f ]] || { echo "roofline.sh: no $f (build mrm-ftc and roofline_count)" >&2; exit 1; }; done
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
campaigns=(tests/fixtures/campaigns/fault_robustness.yaml bench/ur5_fault_campaign.yaml)

# The campaign's base scenario, its controllers, its episode count and its duration grid (one value).
for c in "${campaigns[@]}"; do
  /usr/bin/python3 - "$c" > "$work/$(basename "$c").args" << 'EOF'
import os, sys, yaml
path = sys.argv[1]
doc = yaml.safe_load(open(path))
base = os.path.normpath(os.path.join(os.path.dirname(path), doc["base"]))
grid = (doc.get("grid") or {}).get("simulation.duration", [])
if len(grid) > 1:
    sys.exit(f"roofline.sh: {path}: one simulation.duration expected in its grid")
print(base, ",".join(doc["controllers"]), doc["episodes"], grid[0] if grid else "")
EOF
  read -r base ctls episodes duration < "$work/$(basename "$c").args"
  "$count" "$base" --controllers "$ctls" ${duration:+--duration "$duration"} > "$work/$(basename "$c").json"
done

width=$("$exe" campaign "${campaigns[1]}" --out "$work/probe" --workers 1 --no-figures --lanes 2 2> /dev/null |
  sed -n 's/.*(\([a-z0-9]*\): \([0-9]*\) doubles per instruction).*/\2 \1/p')
read -r w isa <<< "$width"
[[ -n ${w:-} ]] || { echo "roofline.sh: mrm-ftc did not name its lane width" >&2; exit 1; }
load_before=$(cut -d' ' -f1-3 /proc/loadavg)
for ((r = 1; r <= rounds; r++)); do
  for c in "${campaigns[@]}"; do
    for L in 1 "$w"; do
      /usr/bin/time -o "$work/t" -f "%U %S" "$exe" campaign "$c" --out "$work/out$L" --workers 1 --no-figures \
        --lanes "$L" > "$work/log" 2>&1
      grep -q ' 0 diverged)' "$work/log" || { echo "roofline.sh: $c --lanes $L: a run diverged" >&2; exit 1; }
      if [[ $L != 1 ]] && ! cmp -s "$work/out1/episodes.csv" "$work/out$L/episodes.csv"; then
        echo "roofline.sh: $c: episodes.csv with --lanes $L differs from --lanes 1" >&2
        exit 1
      fi
      echo "$c $L $(awk '{print $1 + $2}' "$work/t")" >> "$work/times"
    done
  done
done
load_after=$(cut -d' ' -f1-3 /proc/loadavg)

/usr/bin/python3 - "$work" "$w" "$isa" "$rounds" "$load_before" "$load_after" "$(git rev-parse --short HEAD)" \
  "${campaigns[@]}" > "$work/report" << 'EOF'
import json, os, re, statistics, subprocess, sys
work, w, isa, rounds, load_before, load_after, commit, *campaigns = sys.argv[1:]
w = int(w)
lscpu = subprocess.run(["lscpu"], capture_output=True, text=True).stdout
field = lambda k: (re.search(rf"^{k}:\s*(.*)$", lscpu, re.M) or [None, "?"])[1].strip()
flags = field("Flags").split()
mhz = field("CPU max MHz")
if mhz == "?":  # not exposed under this hypervisor: /proc/cpuinfo's (the TSC's rate here)
    m = re.search(r"^cpu MHz\s*:\s*([0-9.]+)", open("/proc/cpuinfo").read(), re.M)
    mhz = m.group(1) if m else "?"
ghz = float(mhz) / 1000
units = 2  # FMA pipes per core (Zen 5: 2 FMA/FMUL pipes and 2 FADD pipes, 512 bits wide on the server part)
has = {f: f in flags for f in ("avx512f", "avx2", "fma")}
peak = {
    "sse2": ghz * 2 * units,             # 2 doubles, no FMA instruction in SSE2
    "avx512_nofma": ghz * 8 * units,     # one mul or add per FMA pipe per cycle
    "avx512_fma": ghz * 8 * 2 * units,   # one FMA (2 FLOPs) per pipe per cycle
}
times = {}
for line in open(os.path.join(work, "times")):
    c, L, s = line.split()
    times.setdefault((c, int(L)), []).append(float(s))
EQ = 20  # FLOP-equivalents per transcendental call, for the second GFLOP/s column only (an assumption)
out = []
out.append("roofline.sh: FLOPs per closed-loop period counted in software (bench/roofline_count, flops::Counted of")
out.append("bench/flop_count.hpp: + - * / sqrt are FLOPs; comparisons apart; sin cos exp tanh pow cbrt log counted as calls,")
out.append("not FLOPs), time per period = median CPU s of `mrm-ftc campaign FILE --workers 1 --no-figures --lanes L` / periods")
out.append(f"({rounds} rounds alternating; loading and set-up included). Commit {commit}.")
out.append(f"Machine: lscpu model name {field('Model name')!r}, family {field('CPU family')} model {field('Model')} (Zen 5),")
out.append(f"  {mhz} MHz (/proc/cpuinfo; no frequency in lscpu under this hypervisor: the TSC's rate, boost unknown);")
out.append("  flags " + ", ".join(f"{f} {'yes' if v else 'no'}" for f, v in has.items()) + f"; lane width dispatched: {w} doubles ({isa}).")
out.append(f"Load average before: {load_before}, after: {load_after}.")
out.append("")
out.append("Counted per period (the campaign's base draw; per controller, then the mean over its controllers):")
out.append(f"{'campaign':42} {'controller':10} {'plant':>7} {'of it ABA':>9} {'control':>8} {'period':>7}   calls (sin+cos, exp, tanh, pow, cbrt)")
rows = []
for c in campaigns:
    d = json.load(open(os.path.join(work, os.path.basename(c) + ".json")))
    runs = d["runs"]
    for r in runs:
        st = r["stages"]
        aba = st["aba_factor"]["flops"] + st["aba_solve"]["flops"] + st["sample_solve"]["flops"]
        p = r["period"]
        calls = f"{p['sin'] + p['cos']:.2f}, {p['exp']:.1f}, {p['tanh']:.1f}, {p['pow']:.2f}, {p['cbrt']:.2f}"
        out.append(f"{c:42} {r['controller']:10} {r['plant']['flops']:7.0f} {aba:9.0f} {st['controller']['flops']:8.0f} {p['flops']:7.0f}   {calls}")
    mean = statistics.mean(r["period"]["flops"] for r in runs)
    calls = statistics.mean(r["period"]["calls"] for r in runs)
    periods = int(d["runs"][0]["periods"]) * int(
        re.search(r"^episodes:\s*(\d+)", open(c).read(), re.M).group(1)) * len(runs)
    rows.append((c, mean, calls, periods))
    out.append(f"{c:42} {'mean':10} {'':7} {'':9} {'':8} {mean:7.0f}   {calls:.1f} calls in all")
out.append("")
out.append("Not counted (not templated on the scalar): the actuation (saturation, faults, the disturbance's and faults'")
out.append("muParser expressions), the sensors, the reference's muParser samples and the record stage (bench/lockstep_profile.sh")
out.append("gives their time). The lockstep path runs the same operations per lane: the count is the same; a masked")
out.append("lane's block still computes, which is not counted.")
out.append("")
out.append(f"Peak per core, assumed: {ghz:.3f} GHz x lanes x units, units = 2 FMA pipes per core (Zen 5; it also has 2 FADD")
out.append("pipes, which the no-FMA figure leaves out). The code is compiled without FMA (baseline x86-64 for all but the")
out.append("articulated-body kernels, and those with -ffp-contract=off): every FLOP is its own instruction.")
out.append(f"  SSE2 (the scalar path's instruction set; 2 doubles, no FMA): {peak['sse2']:.1f} GFLOP/s (its scalar instructions,")
out.append(f"  one double each, as the scalar path issues them: {peak['sse2'] / 2:.1f} GFLOP/s)")
out.append(f"  AVX-512 without FMA (8 doubles, 1 op per pipe): {peak['avx512_nofma']:.1f} GFLOP/s; with FMA (2 FLOPs per pipe): {peak['avx512_fma']:.1f} GFLOP/s")
out.append("")
out.append(f"{'campaign':42} {'lanes':>5} {'CPU s':>6} {'ns/period':>9} {'GFLOP/s':>8} {'+calls':>7} {'ISA peak':>9} {'share':>6} {'FMA share':>9}")
for c, flops, calls, periods in rows:
    for L in (1, w):
        s = statistics.median(times[(c, L)])
        ns = s / periods * 1e9
        g = flops / ns
        g_eq = (flops + EQ * calls) / ns
        isa_peak = peak["sse2"] if L == 1 else peak["avx512_nofma"]
        name = "sse2" if L == 1 else "avx512"
        out.append(f"{c:42} {L:5d} {s:6.2f} {ns:9.0f} {g:8.2f} {g_eq:7.2f} {name + ' ' + format(isa_peak, '.1f'):>9} "
                   f"{100 * g / isa_peak:5.1f}% {100 * g / peak['avx512_fma']:8.2f}%")
out.append("")
out.append(f"+calls: GFLOP/s with each transcendental call as {EQ} FLOP-equivalents (an assumption, not a measurement).")
out.append("share: of the peak of the instruction set in use without FMA (SSE2 for --lanes 1; AVX-512 for the lockstep")
out.append("path, whose articulated-body kernels are AVX-512 and whose other stages are scalar); FMA share: of the core's")
out.append("AVX-512 FMA peak.")
print("\n".join(out))
EOF
cat "$work/report"
[[ -n $record ]] && /usr/bin/python3 bench/record_block.py "$record" roofline.sh "$work/report" bench/roofline.sh
exit 0
