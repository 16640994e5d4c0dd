#!/usr/bin/python3
"""Writes docs/embedded.md from the runs of scripts/embedded_figures.sh:
    embedded_report.py OUT DOC.md
Every number in the document is read from OUT here (replay.json, pil.json, the size reports,
env.txt); the prose around them is this file's."""
import hashlib
import json
import os
import pathlib
import re
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import doc_seal  # noqa: E402

CONTROLLERS = ["nn_itsmc", "pid_smc", "nftsmc", "pd_jtf"]
SCENARIOS = {"paper_fault": "paper fault", "paper_no_fault": "paper no fault"}
TARGETS = {"m4f": ("Cortex-M4F", "float", 168e6), "m7": ("Cortex-M7", "double", 400e6)}
# Cycles per instruction assumed for the period share: a range, not a measurement (QEMU counts
# instructions, not cycles). Sources in the document's text.
CPI = {"m4f": (1.0, 2.0), "m7": (0.5, 1.0)}
PERIOD_S = 1e-4  # 10 kHz


def load(path):
    with open(path) as f:
        return json.load(f)


def env(out):
    e = {}
    for line in (out / "env.txt").read_text().splitlines():
        k, _, v = line.partition(": ")
        e[k] = v
    return e


def sizes(out, target):
    s = {}
    for line in (out / "sizes" / f"mrm_joint_{target}.elf.size").read_text().splitlines():
        parts = line.split()
        if len(parts) == 3 and parts[0].startswith(".") and parts[1].isdigit():
            s[parts[0]] = int(parts[1])
    return s


# The images a page measured, as it names them: "`mrm_joint_m4f` 0123456789abcdef"
IMAGE_DIGEST = re.compile(r"`mrm_joint_(m4f|m7)` ([0-9a-f]{16})")


def image_digest(binary):
    """The first 16 hex digits of the SHA-256 of an image's loadable bytes (objcopy -O binary)."""
    return hashlib.sha256(pathlib.Path(binary).read_bytes()).hexdigest()[:16]


def g(x, digits=3):
    return f"{x:.{digits}g}"


def replay_rows(out):
    """(scenario, controller, joint, target) -> replay.json"""
    rows = {}
    for s in SCENARIOS:
        for c in CONTROLLERS:
            for j in (1, 2, 3):
                for t in TARGETS:
                    p = out / "replay" / s / c / f"joint{j}_{t}" / "replay.json"
                    if p.exists():
                        rows[(s, c, j, t)] = load(p)
    return rows


def main():
    out = pathlib.Path(sys.argv[1])
    doc = pathlib.Path(sys.argv[2])
    e = env(out)
    rep = replay_rows(out)
    names = [SCENARIOS[s] for s in SCENARIOS if any(k[0] == s for k in rep)]
    replayed = " and ".join(f"the {n} scenario" for n in names) if names else "no scenario"
    pil = {p.parent.name: load(p) for p in sorted((out / "pil").glob("*/pil.json"))}
    L = []
    w = L.append

    w("# The joint controllers on a module's own processor (firmware, processor-in-the-loop)")
    w("")
    w("The paper's controller is decentralized: each joint module's electronics run that module's law on")
    w("that module's signals. This page is about running the four per-joint laws (nn_itsmc with its observer,")
    w("saturation compensator and super-twisting term; pid_smc; nftsmc; pd_jtf) as firmware for a Cortex-M,")
    w("and testing that firmware against the plant before it goes near hardware. The emulator is QEMU's")
    w("`mps2-an386` (Cortex-M4F, single-precision FPU: the laws in `float`) and `mps2-an500` (Cortex-M7,")
    w("double-precision FPU: the laws in `double`).")
    w("")
    w(f"Every number below was written by `scripts/embedded_figures.sh` (this page by")
    w(f"`scripts/embedded_report.py`) from one run: {e.get('date', '?')}, commit {e.get('commit', '?')},")
    w(f"{e.get('qemu', '?')}, {e.get('arm_gcc', '?')}, host {e.get('host_cpu', '?')}")
    w(f"({e.get('nproc', '?')} cores, shared with other jobs; load at the start: `{e.get('uptime_start', '?').strip()}`).")
    if e.get("short") == "1":
        w("")
        w("**This is a --short run (0.2 s per scenario): a check of the script, not the figures.**")
    if e.get("reduced") == "1":
        w("")
        w("**A reduced run** (`--reduced`, for a loaded machine): the replays of the fault scenario only (not")
        w("of the no-fault scenario), the PIL runs of the fault scenario only (both targets, the computation")
        w("delay, 10 % lost frames), and the Panda cut to its first 2 s. `scripts/embedded_figures.sh` without")
        w("`--reduced` runs the rest.")
    w("")
    w("## What is built")
    w("")
    w("* `firmware/` (CMake, `cmake/arm-none-eabi.cmake`): `mrm_joint_m4f.elf` and `mrm_joint_m7.elf`, built by the")
    w("  main build as an ExternalProject into `BUILD/share/mrm/firmware/` whenever `arm-none-eabi-gcc` is")
    w("  installed (`scripts/install_deps.sh` installs `gcc-arm-none-eabi`, `libnewlib-arm-none-eabi`,")
    w("  `libstdc++-arm-none-eabi-newlib` and `qemu-system-arm`). The laws are the host's own sources")
    w("  (`include/mrm/controllers/*.hpp`, templated on the scalar; `src/controllers/*_gains.cpp`,")
    w("  `nn_itsmc_law.cpp`, `joint_controller_c.cpp`), compiled with `-O2 -ffp-contract=off -fno-exceptions")
    w("  -fno-rtti -fno-threadsafe-statics`, linked with `--gc-sections --specs=nosys.specs` and the project's own")
    w("  startup (`firmware/startup.c`: vector table, FPU enable in CPACR before any compiled code, .data/.bss).")
    w("* The C interface `include/mrm/controllers/joint_controller.h`: a gains struct per law, `mrm_jc_init`,")
    w("  `mrm_jc_reset`, `mrm_jc_update(controller, signals, dt, &u)` returning a status; caller-owned state")
    w("  (`mrm_jc_controller`, 1 KiB, 16-byte aligned). Nothing is parsed on the microcontroller:")
    w("  `mrm-ftc export-firmware SCENARIO [--joint I] --out FILE.h` writes the validated gains and options of")
    w("  the scenario's controller block as a C initialiser (C99 and C++20), from the same reader the host's")
    w("  factory uses, and refuses a gain the target's precision cannot hold (exit 2, at the gain's line).")
    w("* **No heap, no exceptions, no RTTI, no `std::string`, no printf on the target**: the build of each image")
    w("  fails (`firmware/check_image.cmake`, on `arm-none-eabi-nm`) when any of `malloc`, `operator new`,")
    w("  `__cxa_throw`, the unwinder, `typeinfo`, `std::string` or printf is linked in.")
    w("* `firmware/joint_main.c`: the module's main loop on the byte stream of `include/mrm/pil/link.h` (config,")
    w("  reset, update, exit frames; one reply per frame). It times each `mrm_jc_update` with the CMSDK timer0;")
    w("  under `-icount shift=7` one instruction is 3.2 timer ticks, so the count is exact to a fraction of")
    w("  an instruction (QEMU does not model the DWT cycle counter).")
    w("")
    w("## Memory footprint")
    w("")
    w("`arm-none-eabi-size -A` of the shipped images (each holds all four laws behind the C interface, the")
    w("link's main loop, the startup and the libm functions the laws call). RAM is .data + .bss; the stack is")
    w("a 64 KiB reservation of the linker script (`firmware/mps2.ld`), not a measured depth.")
    w("")
    w("| image | flash (.text + .data) B | RAM (.data + .bss) B | of which the controller's state B |")
    w("|---|---:|---:|---:|")
    for t, (cpu, prec, _) in TARGETS.items():
        s = sizes(out, t)
        w(f"| `mrm_joint_{t}.elf` ({cpu}, {prec}) | {s.get('.text', 0) + s.get('.data', 0):,} | "
          f"{s.get('.data', 0) + s.get('.bss', 0):,} | 1,024 (`mrm_jc_controller`) |")
    w("")
    w("The images measured (first 16 hex digits of the SHA-256 of `arm-none-eabi-objcopy -O binary`, the")
    w("loadable bytes without the ELF's debug paths): " + ", ".join(
        f"`mrm_joint_{t}` {image_digest(out / 'sizes' / f'mrm_joint_{t}.bin')}" for t in TARGETS) + ". ctest")
    w("`doc_figures` fails when the build's images are others (a change to the laws or the firmware makes")
    w("this page stale: rerun `scripts/embedded_figures.sh`).")
    w("")
    w("## Instructions per update, and the share of a 10 kHz period")
    w("")
    w("QEMU's instruction count of `mrm_jc_update` alone (the link's calls excluded), over every period of")
    w(f"every joint's trace of {replayed} (mean and maximum over all of them). The share of a")
    w("100 µs period is instructions × CPI / clock. QEMU counts instructions, not cycles, so the CPI is an")
    w("assumption, given as a range: Cortex-M4F 1.0–2.0 at 168 MHz (most data-processing and single-precision")
    w("VFP instructions issue in one cycle, loads take two, a taken branch refills a three-stage pipeline,")
    w("VDIV.F32/VSQRT.F32 take 14; flash wait states at 168 MHz are hidden by a prefetch/cache accelerator only")
    w("in part: Arm's Cortex-M4 Technical Reference Manual, 'Instruction timing' and the FPU's 'Instruction")
    w("set' cycle counts); Cortex-M7 0.5–1.0 at 400 MHz (dual issue, six-stage pipeline, caches; Arm's")
    w("Cortex-M7 Technical Reference Manual). The goal was every controller below 25 % on the M4F in float.")
    w("")
    w("| controller | target | instructions / update, mean | max | share of 100 µs, mean (CPI range) | max (CPI range) |")
    w("|---|---|---:|---:|---:|---:|")
    shares = {}
    for c in CONTROLLERS:
        for t, (cpu, prec, f) in TARGETS.items():
            runs = [rep[k] for k in rep if k[1] == c and k[3] == t]
            if not runs:
                continue
            total = sum(r["instructions_per_update"]["mean"] * r["updates"] for r in runs)
            n = sum(r["updates"] for r in runs)
            mean = total / n
            mx = max(r["instructions_per_update"]["max"] for r in runs)
            lo, hi = CPI[t]
            share = lambda i, cpi: 100.0 * i * cpi / f / PERIOD_S
            shares[(c, t)] = (share(mean, hi), share(mx, hi))
            w(f"| {c} | {cpu} ({prec}) | {mean:,.0f} | {mx:,.0f} | {share(mean, lo):.1f}–{share(mean, hi):.1f} % | "
              f"{share(mx, lo):.1f}–{share(mx, hi):.1f} % |")
    over = [c for c in CONTROLLERS if (c, "m4f") in shares and shares[(c, "m4f")][1] >= 25.0]
    w("")
    if over:
        w(f"At the pessimistic CPI of 2, the worst update of {', '.join(over)} is at or above 25 % of the period on the M4F.")
    else:
        w("Every controller's worst update stays below 25 % of the period on the M4F in float, also at the")
        w("pessimistic CPI of 2.")
    w("")
    w("## Replay: the firmware on the host's recorded signals")
    w("")
    w("`mrm-ftc simulate SCENARIO --record-signals` writes every control period's `JointSignals` and command of")
    w("each joint (`DIR/signals/joint_I.bin`); `mrm-ftc replay TRACE --target m4f|m7 --out DIR` feeds them")
    w("to the firmware in the emulator and compares its commands with the host's. This is open loop (the")
    w("firmware's commands do not move the plant), so the difference is the processor's arithmetic alone; the")
    w("laws' own states (integrators, adaptive weights, observer) carry a difference from one period to the next.")
    w("Per controller and scenario, over the three joints' full traces:")
    w("")
    w("| scenario | controller | periods | M7 (double): commands equal to the host's bit for bit | M7 max abs diff N m | "
      "M4F (float): max abs diff from the host's double N m | relative to max abs command | M4F vs the float law on the host: max abs diff N m |")
    w("|---|---|---:|---:|---:|---:|---:|---:|")
    m7_all_equal = True
    for s, sname in SCENARIOS.items():
        for c in CONTROLLERS:
            m7 = [rep[k] for k in rep if k[0] == s and k[1] == c and k[3] == "m7"]
            m4 = [rep[k] for k in rep if k[0] == s and k[1] == c and k[3] == "m4f"]
            if not m7 or not m4:
                continue
            n = sum(r["updates"] for r in m7)
            eq = sum(r["agreement"]["bitwise_equal_commands"] for r in m7)
            m7_all_equal &= eq == n
            m7d = max(r["agreement"]["max_abs_difference_Nm"] for r in m7)
            m4d = max(r["agreement"]["max_abs_difference_Nm"] for r in m4)
            rel = max(r["agreement"]["max_difference_relative_to_max_command"] for r in m4)
            here = max(r["agreement_with_the_law_in_target_precision_here"]["max_abs_difference_Nm"] for r in m4)
            w(f"| {sname} | {c} | {n:,} | {eq:,} | {g(m7d)} | {g(m4d)} | {g(rel)} | {g(here)} |")
    w("")
    if m7_all_equal:
        w("**Cortex-M7, double: every command of every trace equals the host's bit for bit**, over the whole")
        w(f"of {replayed}, so there is no drift to report. Why it can: both sides compute in IEEE double")
        w("with the same operation order (`-ffp-contract=off` on the firmware, and the x86-64 host has no FMA")
        w("in its baseline ISA, so neither side fuses a*b+c; the RBF network's sum is written out in one fixed")
        w("order, `rbf_output`, rather than left to Eigen's vectorised dot product), and the M7 multilib of")
        w("Debian's newlib (hardware double) uses Arm's optimized-routines `exp`/`pow`, the code glibc uses;")
        w("`sqrt` is correctly rounded on both. That newlib's `tanh` and the rest gave glibc's results on every")
        w("argument these traces contain is what the table measures, not a guarantee for every argument: a")
        w("1-ulp difference in one call would show up here as a nonzero count. The tolerance the CI test")
        w("states is zero (`tests/firmware/replay_check.sh`, 1 s).")
    else:
        w("**Cortex-M7, double: not every command equals the host's** (table); the per-second growth of the")
        w("difference is in each `replay.json` (`max_abs_difference_per_second_Nm`).")
    w("")
    w("**Cortex-M4F, float**: against the same law computed in float on the host (last column) what is left")
    w("is the two libms and compilers (newlib's M4F multilib uses the older fdlibm `expf`, about 1 ulp from")
    w("glibc's). The difference from the host's double is float itself, and how it grows over a trace")
    w("depends on the law. The worst joint's largest difference within the given second of the trace, N m:")
    w("")
    secs = [0, 4, 9, 14, 19]
    w("| scenario | controller | " + " | ".join(f"second {k + 1}" for k in secs) + " |")
    w("|---|---|" + "---:|" * len(secs))
    for s_, sname in SCENARIOS.items():
        for c in CONTROLLERS:
            m4 = [rep[k] for k in rep if k[0] == s_ and k[1] == c and k[3] == "m4f"]
            if not m4:
                continue
            per = [r["agreement"]["max_abs_difference_per_second_Nm"] for r in m4]
            cells = [g(max(p[k] for p in per if k < len(p))) if any(k < len(p) for p in per) else "" for k in secs]
            w(f"| {sname} | {c} | " + " | ".join(cells) + " |")
    w("")
    w("How to read it. pid_smc and nftsmc switch with sign(s): where the host's s is within float's rounding")
    w("of zero the float law may take the other sign, and the command differs by the whole switching step for")
    w("that period, in isolated periods (`replay.csv` of each joint shows them); the largest difference per")
    w("second does not grow. pd_jtf has no such switch and stays at float's rounding. nn_itsmc's difference")
    w("grows over the trace. It has states that integrate every period (the integral of eq. (9), the")
    w("super-twisting term, the adaptive weights, the observer), and in this open-loop replay nothing pulls")
    w("the float law's states back: the recorded signals are the double law's closed loop, not the float")
    w("law's. Which of these states carries the growth has not been traced. It is float without feedback, not")
    w("the firmware: the float law on the host drifts the same way (last column of the first table). In the")
    plain = [j["q_difference_max_abs_rad"] for n, p in pil.items() if n in ("fault_m4f", "no_fault_m4f") for j in p["joints"]]
    w("closed loop the plant answers the float commands and the feedback removes the drift: see the PIL")
    w(f"table below, where the M4F's joint angles stay within {g(max(plain)) if plain else '?'} rad of the host's double run. A module")
    w("whose command must follow an external trajectory open loop would want compensated (Kahan) sums in")
    w("these integrators; that is not done here.")
    w("")
    w("## Processor-in-the-loop")
    w("")
    w("`mrm-ftc pil SCENARIO --out DIR [--target m4f|m7] [--delay-periods 0|1] [--lost-frames P]` runs the host")
    w("plant in lockstep with one QEMU per joint module, each running its module's firmware and receiving only")
    w("its own module's signals over its own byte stream: nothing is shared but the wire. It writes")
    w("`trajectory.csv` and `summary.json` as `simulate` does, and `pil.json`: the closed-loop difference from")
    w("the host run of the same scenario, the modules' instruction counts, the link options, the wall time.")
    w("")
    w("**The wire**: ARM semihosting on the emulator's stdin and stdout, held by the host as pipes (QEMU")
    w("`-semihosting-config enable=on,target=native -serial none -display none -monitor none`; `-nographic` must")
    w("not be used, its stdio multiplexer also reads fd 0). One read and one write system call per frame, no")
    w("ports or paths, and the emulated processor's clock stands still while it waits in the read, so the")
    w("instruction counts are deterministic. The emulated CMSDK UART was the other candidate: QEMU's model takes")
    w("one byte per main-loop round trip, orders of magnitude slower per frame. On a board the same frames would")
    w("come from the drive's bus (below).")
    w("")
    w("Each emulator is started from an argument vector (fork + execve, never a shell) with")
    w("`PR_SET_PDEATHSIG`, so none outlives the run, also when `mrm-ftc` is interrupted or killed")
    w("(`tests/firmware/no_orphans_check.sh`: SIGINT, SIGTERM, SIGKILL); a module that does not answer within")
    w("`--timeout` (default 10 s of wall time) or whose emulator ends is an error naming the joint and the time,")
    w("exit 1, no output (`tests/firmware/timeout_check.sh`).")
    w("")
    w("### Closed loop: PIL against the host run of the same scenario")
    w("")
    w("| run | target | joint | RMSE host rad | RMSE PIL rad | max abs error host | PIL | max abs (q_PIL − q_host) rad | "
      "lost frames | instructions / update mean (max) |")
    w("|---|---|---:|---:|---:|---:|---:|---:|---:|---:|")
    for name, p in pil.items():
        for j in p["joints"]:
            w(f"| {name} | {p['target']['cpu']} | {j['joint']} | {g(j['rmse_rad']['host'], 4)} | {g(j['rmse_rad']['pil'], 4)} | "
              f"{g(j['max_abs_error_rad']['host'], 4)} | {g(j['max_abs_error_rad']['pil'], 4)} | "
              f"{g(j['q_difference_max_abs_rad'])} | {j['lost_frames']:,} | "
              f"{j['instructions_per_update']['mean']:,.0f} ({j['instructions_per_update']['max']:,.0f}) |")
    w("")
    w("The runs: `fault`/`no_fault` are `scenarios/paper_fault.yaml` and `paper_no_fault.yaml` (mrm3, nn_itsmc,")
    w("20 s at 10 kHz); `delay`: the command computed from the signals at t_k is applied at t_{k+1}")
    w("(`--delay-periods 1`, the computation takes the period); `lostP`: each module's frame of a period is lost")
    w("with probability P/100 (`--lost-frames`, seed 1), and then the module does not run and its drive holds the")
    w("last command; its next update gets the time since its last one as dt. `panda_fault_m4f` is")
    w("`scenarios/panda_fault.yaml`: seven emulated Cortex-M4F, one per joint of the Panda.")
    w("")
    base = pil.get("fault_m4f")
    variants = [n for n in pil if n.startswith("fault_m4f_")]
    if base and variants:
        w("What the computation delay and lost frames do to tracking on the paper's fault scenario (M4F): each")
        w("joint's RMSE relative to the M4F PIL run without them, and the largest tracking error:")
        w("")
        n = len(base["joints"])
        w("| run | " + " | ".join(f"joint {i + 1}: RMSE vs fault_m4f" for i in range(n)) + " | " +
          " | ".join(f"joint {i + 1}: max abs error rad" for i in range(n)) + " |")
        w("|---|" + "---:|" * (2 * n))
        for name in ["fault_m4f"] + variants:
            p = pil[name]
            rel = [100.0 * (p["joints"][i]["rmse_rad"]["pil"] / base["joints"][i]["rmse_rad"]["pil"] - 1.0) for i in range(n)]
            w(f"| {name} | " + " | ".join(f"{r:+.2f} %" for r in rel) + " | " +
              " | ".join(g(p["joints"][i]["max_abs_error_rad"]["pil"], 4) for i in range(n)) + " |")
        w("")
    w("### Wall time")
    w("")
    w("| run | joints (emulators) | simulated s | emulators' start s | PIL loop s | s per simulated second | host run, s per simulated second |")
    w("|---|---:|---:|---:|---:|---:|---:|")
    for name, p in pil.items():
        wt = p["wall_time"]
        steps = p["pil"]["steps"]
        w(f"| {name} | {len(p['joints'])} | {g(wt['pil_loop_s'] / wt['pil_per_simulated_second'], 3)} | "
          f"{wt['emulators_start_s']:.2f} | {wt['pil_loop_s']:.1f} | {wt['pil_per_simulated_second']:.2f} | "
          f"{wt['host_per_simulated_second']:.4f} |")
    w("")
    w("These ran on a shared 2-core machine (loads after each run: "
      + "; ".join(f"{k[len('uptime_after_'):]}: `{v.split('load average:')[-1].strip()}`" for k, v in e.items()
                  if k.startswith("uptime_after_")) + ").")
    w("The 3-joint arm is the CI case (`tests/firmware/pil_check.sh`: a 1 s episode of the fault scenario on")
    w("both targets, and one with delay and lost frames); seven emulators on two cores are the slow case.")
    w("")
    w("## Commands")
    w("")
    w("```")
    w("scripts/embedded_figures.sh                  # everything on this page, then this page")
    w("mrm-ftc simulate scenarios/paper_fault.yaml --out out/f --record-signals")
    w("mrm-ftc replay out/f/signals/joint_2.bin --out out/r --target m4f")
    w("mrm-ftc pil scenarios/paper_fault.yaml --out out/pil --target m4f [--delay-periods 1] [--lost-frames 0.01]")
    w("mrm-ftc export-firmware scenarios/paper_fault.yaml --joint 2 --out joint2.h")
    w("BUILD/share/mrm/firmware/build_joint_image_m4f.sh joint2.h joint2.elf   # an image with that config compiled in")
    w("```")
    w("")
    w("CI (`scripts/test.sh`, through ctest when the cross toolchain and QEMU are installed) builds both images")
    w("and runs `tests/firmware/*.sh`: the replay of a 1 s trace on both targets (M7 bit for bit, M4F within")
    w("1e-5 N m of the float law on the host), a 1 s PIL episode of the paper's fault scenario on both targets")
    w("(M7 equal to the host run, M4F within 1e-5 rad) and with delay and lost frames, bad input, no emulator")
    w("outliving its run, a hung and a crashing firmware; and `figures_check.sh` runs this page's script with")
    w("`--short`.")
    w("")
    w("## Taking it to a real board")
    w("")
    w("What changes is the I/O, not the law. On a module's drive:")
    w("")
    w("* Keep `mrm_jc_init`/`mrm_jc_update` and the exported header (`export-firmware`) as they are; link")
    w("  `src/controllers/joint_controller_c.cpp`, `nn_itsmc_law.cpp` and the `*_gains.cpp` with the board's")
    w("  vendor startup instead of `firmware/startup.c` (it must enable the FPU, as ours does), define")
    w("  `MRM_JC_SINGLE_PRECISION` on a single-precision FPU, and keep `-ffp-contract=off` if the results")
    w("  must match the host's bit for bit.")
    w("* Replace `joint_main.c`'s link with the drive's own signals, in the control-period interrupt: `q` and")
    w("  `dq` from the joint encoder (link side, after the gear), `tau_s` from the joint torque sensor (JOINT")
    w("  side), the references from the arm's trajectory master over the bus, `u_prev` the last command. The")
    w("  result `u` is a MOTOR-side torque (N m): divide by the motor's torque constant for the current loop's")
    w("  set point, and saturate as the drive does. `dt` is the period of the timer that raises the interrupt.")
    w("* Time the update on the silicon with DWT->CYCCNT (which QEMU does not model) to replace this page's CPI")
    w("  assumption with a measurement.")
    w("")
    doc.write_text(doc_seal.seal_whole("\n".join(L) + "\n", "scripts/embedded_figures.sh (scripts/embedded_report.py)"))


if __name__ == "__main__":
    main()
