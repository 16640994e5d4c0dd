#!/usr/bin/python3
"""A simulated scale-out of `mpirun -n R mrm-ftc campaign` (docs/performance.md, "MPI at scale"):
the efficiency T1(N) / (R T_R(N)) for R ranks x n episodes per rank (N = R n), from costs measured
on this machine (medians of ROUNDS, the load beside them):

  t_e, F1   one episode's time on 1 worker and the command's fixed cost: the campaign run with its
            N0 episodes and with N0/4 (`episodes:` rewritten), T1(N) = F1 + N t_e fitted to the
            runs' CPU time (user + system), which is what their wall time is on a core of their
            own (on a shared machine the wall time counts the others' work too);
  launch(R) `mpirun -n R /bin/true` for R = 1, 2, 4 (start and end of R processes), a + b R fitted;
  init, fin MPI_Init_thread and MPI_Finalize (bench/mpi_costs, OpenMPI's ob1, as mrm-ftc asks);
  c         the pre-check of one episode (mpi_costs: all episodes' pre-check / N0), part of t_e
            on 1 worker; t_r = t_e - c is the episode's run;
  L, s      one episode's message round trip seen by a worker rank, and rank 0's CPU to serve one
            (mpi_costs: M messages through the campaign's polling loop).

The model (one worker thread per rank, one rank per core; rank 0 also serves the others):
  X     = (R-1) / (t_r + L) + (1 - u0) / t_r        episodes per second of the whole job, where
  u0    = min(1, s (R-1) / (t_r + L))               the share of rank 0's core its serving takes
          (when u0 reaches 1 the server is the bottleneck: X = 1 / s)
  T_R   = launch(R) + init + fin + F1 + c (N/R + 1)    (each rank checks its share and episode 0)
          + N / X + t_r / 2                        (the last episodes end half an episode apart)
It ignores: a cluster's launch (mpirun's tree spawn over nodes, loading the binary from a shared
file system), MPI_Init's and MPI_Finalize's growth with R (the PMIx fences), the network (L is
measured over shared memory), episodes of unequal cost (a diverged episode ends early), memory
bandwidth shared by many ranks of a node, and the journal on a shared file system.
Usage: bench/mpi_scaleout.py BUILD_DIR CAMPAIGN.yaml [ROUNDS [RECORD.md]]"""
import os
import re
import resource
import statistics
import subprocess
import sys
import tempfile
import time

build, campaign = sys.argv[1], sys.argv[2]
rounds = int(sys.argv[3]) if len(sys.argv) > 3 else 3
record = sys.argv[4] if len(sys.argv) > 4 else None
cli = os.path.join(build, "mrm-ftc")
probe = os.path.join(build, "bench", "mpi_costs")
mpi = ["mpirun", "--oversubscribe"] + (["--allow-run-as-root"] if os.getuid() == 0 else [])
here = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
lines = []


def say(text):
    print(text, flush=True)
    lines.append(text)


def load():
    return open("/proc/loadavg").read().split()[0]


def wall(cmd, env=None):
    t0 = time.monotonic()
    subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, env=env)
    return time.monotonic() - t0


def cpu(cmd):  # user + system seconds of a command (its children included)
    r0 = resource.getrusage(resource.RUSAGE_CHILDREN)
    subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    r1 = resource.getrusage(resource.RUSAGE_CHILDREN)
    return (r1.ru_utime - r0.ru_utime) + (r1.ru_stime - r0.ru_stime)


text = open(campaign).read()
n0 = int(re.search(r"^episodes:\s*(\d+)", text, re.M).group(1))
n_small = max(1, n0 // 4)
work = tempfile.mkdtemp()
# The shorter copy sits beside the original so that its base path resolves the same.
small = os.path.join(os.path.dirname(os.path.abspath(campaign)), f".scaleout_{os.getpid()}.yaml")
open(small, "w").write(re.sub(r"^episodes:\s*\d+", f"episodes: {n_small}", text, flags=re.M))
commit = subprocess.run(["git", "-C", here, "rev-parse", "--short", "HEAD"], capture_output=True, text=True).stdout.strip()
cpu_model = next((l.split(":", 1)[1].strip() for l in open("/proc/cpuinfo") if l.startswith("model name")), "?")
say(f"mpi_scaleout.py: {campaign} ({n0} and {n_small} episodes), {rounds} rounds; commit {commit}; "
    f"{cpu_model}, {os.cpu_count()} cores; load before {load()}")
try:
    m = {k: [] for k in ("t1", "ts", "l1", "l2", "l4", "init", "fin", "check", "trip", "serve")}
    loads = []
    for r in range(rounds):
        out = os.path.join(work, "o")
        m["t1"].append(cpu([cli, "campaign", campaign, "--out", out + "1", "--workers", "1", "--no-figures"]))
        m["ts"].append(cpu([cli, "campaign", small, "--out", out + "2", "--workers", "1", "--no-figures"]))
        for k in (1, 2, 4):
            m[f"l{k}"].append(wall(mpi + ["-n", str(k), "/bin/true"]))
        env = dict(os.environ, OMPI_MCA_pml=os.environ.get("OMPI_MCA_pml", "ob1"))
        p = subprocess.run(mpi + ["-n", "2", probe, campaign, "--messages", "300"], check=True, capture_output=True,
                           text=True, env=env).stdout
        r0 = re.search(r"rank 0: MPI_Init ([\d.]+) s, load [\d.]+ ms, pre-check of all ([\d.]+) ms.*serving ([\d.]+) us", p)
        r1 = re.search(r"rank 1: MPI_Init ([\d.]+) s.*round trip median ([\d.]+) us", p)
        fin = re.search(r"rank 0: MPI_Finalize ([\d.]+) s", p)
        m["init"].append(max(float(r0.group(1)), float(r1.group(1))))
        m["check"].append(float(r0.group(2)) / 1e3 / n0)
        m["serve"].append(float(r0.group(3)) / 1e6)
        m["trip"].append(float(r1.group(2)) / 1e6)
        m["fin"].append(float(fin.group(1)))
        loads.append(load())
        say(f"round {r + 1}: T1({n0}) {m['t1'][-1]:.2f} s CPU, T1({n_small}) {m['ts'][-1]:.2f} s CPU, mpirun /bin/true "
            f"x1 {m['l1'][-1]:.3f} x2 {m['l2'][-1]:.3f} x4 {m['l4'][-1]:.3f} s, MPI_Init {m['init'][-1]:.3f} s, "
            f"MPI_Finalize {m['fin'][-1]:.3f} s, pre-check {1e3 * m['check'][-1]:.2f} ms an episode, round trip "
            f"{1e6 * m['trip'][-1]:.0f} us, serving {1e6 * m['serve'][-1]:.0f} us CPU; load {loads[-1]}")
    med = {k: statistics.median(v) for k, v in m.items()}
    t_e = (med["t1"] - med["ts"]) / (n0 - n_small)
    f1 = med["t1"] - n0 * t_e
    # launch(R) = a + b R, least squares over R = 1, 2, 4
    xs, ys = [1, 2, 4], [med["l1"], med["l2"], med["l4"]]
    xb, yb = sum(xs) / 3, sum(ys) / 3
    b = sum((x - xb) * (y - yb) for x, y in zip(xs, ys)) / sum((x - xb) ** 2 for x in xs)
    a = yb - b * xb
    t_r = t_e - med["check"]
    say(f"inputs (medians): t_e {t_e:.4f} s an episode, F1 {f1:.3f} s, launch(R) {a:.3f} + {b:.4f} R s, "
        f"MPI_Init {med['init']:.3f} s, MPI_Finalize {med['fin']:.3f} s, pre-check c {1e3 * med['check']:.2f} ms, "
        f"L {1e6 * med['trip']:.0f} us, s {1e6 * med['serve']:.0f} us; loads {min(loads)}-{max(loads)}")

    def efficiency(ranks, n):
        big_n = ranks * n
        t1 = f1 + big_n * t_e
        if ranks == 1:
            return 1.0
        remote = (ranks - 1) / (t_r + med["trip"])
        u0 = min(1.0, med["serve"] * remote)
        x = 1.0 / med["serve"] if u0 >= 1.0 else remote + (1.0 - u0) / t_r
        t_ranks = (a + b * ranks + med["init"] + med["fin"] + f1 + med["check"] * (big_n / ranks + 1) + big_n / x +
                   t_r / 2)
        return t1 / (ranks * t_ranks)

    per_rank = [5, 10, 20, 50, 100, 500]
    say("")
    say("modelled efficiency T1(N) / (R T_R(N)), N = R x n:")
    say("ranks R \\ episodes per rank n " + "".join(f"{n:>8}" for n in per_rank))
    for ranks in (2, 4, 8, 16, 32, 64):
        say(f"{ranks:>30} " + "".join(f"{100 * efficiency(ranks, n):7.1f}%" for n in per_rank))
    say(f"at R = 2, N = {n0} (n = {n0 // 2}): {100 * efficiency(2, n0 // 2):.1f} % (to compare with "
        "campaign_scaling.sh's measurement)")
    say(f"load after: {load()}")
finally:
    os.remove(small)
    subprocess.run(["rm", "-rf", work])
if record:
    rep = os.path.join(work + ".txt")
    open(rep, "w").write("\n".join(lines) + "\n")
    subprocess.run([sys.executable, os.path.join(here, "bench", "record_block.py"), record,
                    os.environ.get("MRM_RECORD_LABEL", "mpi_scaleout.py"), rep, "bench/mpi_scaleout.py"], check=True)
    os.remove(rep)
