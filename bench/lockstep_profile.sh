#!/usr/bin/env bash
# Where one closed-loop period's time goes, on the scalar path (--lanes 1) and the lockstep path
# (--lanes W, the dispatched width), per stage: docs/performance.md, "Roofline of a closed-loop
# period". The machine has no hardware counters, so the profile is perf's software clock
# (`perf record -e cpu-clock`, DWARF call graphs) on the native binary (AVX-512 kernels as
# dispatched; callgrind's CPU would hide AVX-512); each stage is the inclusive time ("children")
# of the functions that implement it, as a share of the loop (Lockstep::run or Simulator::run),
# times the loop's CPU time per period (samples / frequency / periods).
# Then: what the period would be if the per-lane stages became lanes wide one after another (in
# the order of their cost), each at the articulated-body algorithm's measured lane gain (its
# scalar time per period over its lockstep time per period, layout and sin/cos included), against
# the period that issue 23's 3x episodes per second per core needs (the scalar period / 3).
# Each of the four runs is made ROUNDS times, alternating; the fastest loop of each is reported (the
# least disturbed by the machine's other jobs).
# Usage: bench/lockstep_profile.sh BUILD [FREQ_HZ [ROUNDS [RECORD.md]]]
# With RECORD.md the report replaces the block "<!-- begin lockstep_profile.sh -->" ... there.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
cd "$here/.."
build=$1 freq=${2:-1000} rounds=${3:-3} record=${4:-}
exe=$build/mrm-ftc
[[ -x $exe ]] || { echo "lockstep_profile.sh: no $exe" >&2; exit 1; }
command -v perf > /dev/null || { echo "lockstep_profile.sh: perf not found (Debian: linux-perf)" >&2; exit 1; }
work=$(mktemp -d)
[[ -n ${KEEP_WORK:-} ]] && echo "work: $work" >&2 || trap 'rm -rf "$work"' EXIT
campaigns=(tests/fixtures/campaigns/fault_robustness.yaml bench/ur5_fault_campaign.yaml)
width=$("$exe" campaign "${campaigns[1]}" --out "$work/probe" --workers 1 --no-figures --lanes 2 2> /dev/null |
  sed -n 's/.*(\([a-z0-9]*\): \([0-9]*\) doubles per instruction).*/\2 \1/p')
read -r w isa <<< "$width"
[[ -n ${w:-} ]] || { echo "lockstep_profile.sh: mrm-ftc did not name its lane width" >&2; exit 1; }
load_before=$(cut -d' ' -f1-3 /proc/loadavg)
i=0
for ((r = 1; r <= rounds; r++)); do
for c in "${campaigns[@]}"; do
  f=$freq
  [[ $c == bench/ur5_fault_campaign.yaml ]] && f=$((4 * freq))  # 0.7-1 s of CPU: more samples
  for L in 1 "$w"; do
    i=$((i + 1))
    perf record -q -e cpu-clock -F "$f" --call-graph dwarf,16384 -o "$work/perf$i.data" -- \
      "$exe" campaign "$c" --out "$work/out$i" --workers 1 --no-figures --lanes "$L" > "$work/log$i" 2>&1
    grep -q ' 0 diverged)' "$work/log$i" || { echo "lockstep_profile.sh: $c --lanes $L: a run diverged" >&2; exit 1; }
    perf report -i "$work/perf$i.data" --children --sort symbol --stdio -g none 2> /dev/null > "$work/report$i"
    rm -f "$work/perf$i.data"
    echo "$c $L $work/report$i" >> "$work/runs"
  done
done
done
load_after=$(cut -d' ' -f1-3 /proc/loadavg)

/usr/bin/python3 - "$work/runs" "$w" "$isa" "$freq" "$rounds" "$load_before" "$load_after" "$(git rev-parse --short HEAD)" \
  > "$work/out" << 'EOF'
import re, sys, yaml
runs_file, w, isa, freq, rounds, load_before, load_after, commit = sys.argv[1:]
w, freq = int(w), float(freq)
line_re = re.compile(r"^\s*([\d.]+)%\s+([\d.]+)%\s+\[\.\]\s+(.*?)\s+-\s+-\s*$")

def parse(path):
    text = open(path).read()
    m = re.search(r"^# Samples: (\d+)(K?) ", text, re.M)
    samples = int(m.group(1)) * (1000 if m.group(2) else 1)  # perf rounds to thousands ("2K")
    m = re.search(r"Event count \(approx\.\): (\d+)", text)  # cpu-clock: ns of CPU time sampled
    syms = {}
    for line in text.splitlines():
        mm = line_re.match(line)
        if mm:
            syms.setdefault(mm.group(3), (float(mm.group(1)), float(mm.group(2))))
    if not m:
        sys.exit(f"lockstep_profile.sh: {path}: no event count in perf's report")
    return samples, int(m.group(1)), syms

def incl(syms, *names, prefix=False):
    t = 0.0
    for s, (c, _) in syms.items():
        if any((s.startswith(n) if prefix else s == n) for n in names):
            t += c
    return t

def self_(syms, name):
    return syms.get(name, (0.0, 0.0))[1]

def periods_of(campaign):
    doc = yaml.safe_load(open(campaign))
    import os
    base = yaml.safe_load(open(os.path.join(os.path.dirname(campaign), doc["base"])))
    dur = (doc.get("grid") or {}).get("simulation.duration", [base["simulation"]["duration"]])[0]
    dt = base["simulation"]["control_period"]
    return doc["episodes"] * len(doc["controllers"]) * round(dur / dt)

TANH = ("tanh", "__tanh")
def stages_lockstep(s):
    kern = incl(s, "mrm::lanes::(anonymous namespace)::factor_blocks", "mrm::lanes::(anonymous namespace)::solve_blocks", prefix=True)
    fac = incl(s, "mrm::BatchedAba::factor")
    sol = incl(s, "mrm::BatchedAba::solve")
    fb = incl(s, "mrm::lanes::(anonymous namespace)::factor_blocks", prefix=True)
    sb = incl(s, "mrm::lanes::(anonymous namespace)::solve_blocks", prefix=True)
    out = [
        ("ABA kernels, lanes wide", kern),
        # set_angles since the lane rows (set_state before; both named so that an older build profiles too)
        ("sin/cos per lane into the lane rows (BatchedAba::set_angles)", incl(s, "mrm::BatchedAba::set_angles", "mrm::BatchedAba::set_state")),
        # the lanes' state into the rows (bind_lanes) and, before the rows, one slot_at call per field and lane
        ("lane layout: state in, forces in, accelerations out, pivot checks", fac - fb + sol - sb + incl(s, "mrm::BatchedPlant::bind_lanes", "mrm::BatchedPlant::mark_blocks", "mrm::BatchedAba::set_joint_force", "mrm::BatchedAba::ddq", "mrm::BatchedAba::tau_link")),
        # plant_actuate's two halves per lane around the lanes' expressions (plant_actuate itself in older builds)
        ("actuation per lane (plant_actuate: saturation, faults, disturbance expressions)", incl(s, "mrm::plant_actuate", "mrm::detail::plant_actuate_begin", "mrm::detail::plant_actuate_end", "mrm::BatchedPlant::evaluate_expressions")),
        # the rows' gathers and scatters around plant_actuate and the solve are inlined into evaluate and step
        ("friction, joint forces, reuse checks, RK4 sums (friction per lane, the rest lanes wide)", self_(s, "mrm::BatchedPlant::evaluate") + self_(s, "mrm::BatchedPlant::step") + incl(s, *TANH, prefix=True) + incl(s, "mrm::plant_lanes::", prefix=True)),
        ("controllers (DecentralizedController::update)", incl(s, "mrm::DecentralizedController::update")),
        ("sensors (Sensors::measure)", incl(s, "mrm::Sensors::measure")),
        ("reference (Reference::evaluate_at_step)", incl(s, "mrm::Reference::evaluate_at_step")),
        ("record (Simulator::record)", incl(s, "mrm::Simulator::record")),
    ]
    return incl(s, "mrm::Lockstep::run"), out

def stages_scalar(s):
    out = [
        ("ABA, sin/cos included (aba_factor*, aba_solve*)", incl(s, "mrm::aba_factor", "mrm::aba_factor_coupled", "mrm::aba_solve", "mrm::aba_solve_coupled")),
        ("actuation (plant_actuate: saturation, faults, disturbance expressions)", incl(s, "mrm::plant_actuate")),
        ("friction, joint forces, reuse checks, RK4 sums", sum(self_(s, n) for n in ("mrm::detail::dynamics_state", "mrm::detail::dynamics_solve", "mrm::plant_step", "mrm::plant_forward", "mrm::(anonymous namespace)::later_stage")) + incl(s, *TANH, prefix=True)),
        ("controllers (DecentralizedController::update)", incl(s, "mrm::DecentralizedController::update")),
        ("sensors (Sensors::measure)", incl(s, "mrm::Sensors::measure")),
        ("reference (Reference::evaluate_at_step)", incl(s, "mrm::Reference::evaluate_at_step")),
        ("record (Simulator::record)", incl(s, "mrm::Simulator::record")),
    ]
    return incl(s, "mrm::Simulator::run"), out

print(f"lockstep_profile.sh: perf record -e cpu-clock -F {freq:.0f} (x 4 on the shorter UR5 campaign) --call-graph dwarf on")
print("`mrm-ftc campaign FILE --workers 1")
print("--no-figures --lanes L` (native binary); a stage = the inclusive samples of its functions, as a share of the loop")
print("(Lockstep::run or Simulator::run) and in ns per episode period (the loop's share of perf's event count, CPU ns,")
print("/ periods). Samples: about (frequency x CPU s); a stage of p % of n samples is uncertain by about sqrt(p (100 - p) / n) %.")
print(f"The fastest loop of {rounds} runs of each, alternating. Commit {commit}. Lane width dispatched: {w} doubles ({isa}).")
print(f"Load average before: {load_before}, after: {load_after}.")
runs = [l.split() for l in open(runs_file)]
by = {}
for c, L, path in runs:
    samples, cpu_ns, syms = parse(path)
    L = int(L)
    loop, st = (stages_scalar if L == 1 else stages_lockstep)(syms)
    periods = periods_of(c)
    loop_ns = cpu_ns * loop / 100 / periods
    if (c, L) in by and by[(c, L)][0] <= loop_ns:
        continue  # the fastest of the rounds
    by[(c, L)] = (loop_ns, [(n, v / loop * loop_ns if loop else 0, v / loop if loop else 0) for n, v in st],
                  cpu_ns / 1e9 * freq * (4 if c == "bench/ur5_fault_campaign.yaml" else 1))
for c in dict.fromkeys(r[0] for r in runs):
    print()
    for L in (1, w):
        loop_ns, st, samples = by[(c, L)]
        print(f"{c}, --lanes {L}: the loop {loop_ns:.0f} ns per period (about {samples:.0f} samples in all)")
        rest = loop_ns - sum(ns for _, ns, _ in st)
        for n, ns, share in st + [("rest of the loop (bookkeeping, checks, inlined code)", rest, rest / loop_ns)]:
            print(f"  {n:82} {ns:6.0f} ns {100 * share:5.1f} %")
    s_ns, s_st, _ = by[(c, 1)]
    l_ns, l_st, _ = by[(c, w)]
    aba_s = s_st[0][1]
    aba_l = sum(ns for n, ns, _ in l_st[:3])
    gain = aba_s / aba_l if aba_l > 0 else float("nan")
    target = s_ns / 3
    plumbing = l_st[1][1] + l_st[2][1] + l_st[4][1]
    print(f"  the plant's plumbing around the kernels (sin/cos, layout, friction and the rest): {plumbing:.0f} ns")
    print(f"  the ABA's lane gain: {aba_s:.0f} ns scalar (sin/cos included) / {aba_l:.0f} ns lockstep (kernels, sin/cos, layout) = {gain:.2f}x")
    print(f"  3x episodes/s/core needs a period of {target:.0f} ns (the scalar loop's {s_ns:.0f} / 3); lockstep today {l_ns:.0f} ns ({s_ns / l_ns:.2f}x)")
    per_lane = sorted(l_st[3:], key=lambda x: -x[1])
    ns = l_ns
    for n, v, _ in per_lane:
        ns = ns - v + v / gain
        print(f"  + {n.split(' (')[0]} lanes wide at {gain:.2f}x: {ns:6.0f} ns ({s_ns / ns:.2f}x)")
    kern = l_st[0][1]
    ns = ns - aba_l + kern
    print(f"  + sin/cos and the lane layout inside the kernels (the ABA at its kernels' gain, {aba_s / kern:.2f}x): {ns:6.0f} ns ({s_ns / ns:.2f}x)")
    gk = aba_s / kern
    ns_all = l_ns - aba_l - sum(v for _, v, _ in per_lane) + kern + sum(v for _, v, _ in per_lane) / gk
    print(f"  every stage at the kernels' gain: {ns_all:6.0f} ns ({s_ns / ns_all:.2f}x)")
EOF
cat "$work/out"
[[ -n $record ]] && /usr/bin/python3 bench/record_block.py "$record" lockstep_profile.sh "$work/out" bench/lockstep_profile.sh
exit 0
