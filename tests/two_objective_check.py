"""Hand-computed cases of scripts/two_objective.py (ctest two_objective_check). Run with the
scripts directory as argv[1]; exits 1 on a wrong value."""
import math
import sys

sys.path.insert(0, sys.argv[1])
import two_objective as t  # noqa: E402

failures = []


def check(name, got, want, tol=1e-12):
    if got is None or want is None:
        ok = got is want
    else:
        ok = abs(got - want) <= tol * max(1.0, abs(want))
    if not ok:
        failures.append(f"{name}: got {got}, want {want}")


# Non-dominated: (3, 3) is dominated by (2, 2); (1, 5) and (4, 1) are not; a repeat stays once.
check("nondominated", len(t.nondominated([(1, 5), (2, 2), (3, 3), (4, 1), (2, 2)])), 3)
# One point 1e-3 rad, 1e2 N m/s against R = (1e-1, 1e4): a 2 x 2 decade square = 4.
check("hv one point", t.hypervolume_log([(1e-3, 1e2)], (1e-1, 1e4)), 4.0)
# Two points (1e-3, 1e3) and (1e-2, 1e1): staircase 2*1 + 1*2 = 4 (x from the left, y down).
check("hv staircase", t.hypervolume_log([(1e-3, 1e3), (1e-2, 1e1)], (1e-1, 1e4)), 2 * 1 + 1 * 2)
# A dominated point adds nothing; a point beyond R adds nothing.
check("hv dominated", t.hypervolume_log([(1e-3, 1e2), (1e-2, 1e3), (1.0, 1.0)], (1e-1, 1e4)), 4.0)
# Means: a point that diverged in one episode is out.
check("means", t.point_means([(1.0, 10.0), (3.0, 30.0)], [0, 1])[1], 20.0)
check("means diverged", t.point_means([(1.0, 10.0), None], [0, 1]), None)
# Matched smoothness: least training RMSE with training TV <= V.
rows = [(1, 1e-5, 5e3), (2, 1e-4, 8e2), (3, 1e-3, 9e1)]
check("matched 1e3", t.matched_point(rows, 1e3), 2)
check("matched 1e2", t.matched_point(rows, 1e2), 3)
check("matched none", t.matched_point(rows, 10.0), None)
# Percentile: linear interpolation.
check("p50", t.percentile([1.0, 2.0, 3.0, 4.0], 0.5), 2.5)
# Bootstrap of a controller whose points do not depend on the episode: the interval is the value.
pp = {"a": [(1e-3, 1e2)] * 5}
res, _ = t.bootstrap_hypervolumes({"c": pp}, 5, (1e-1, 1e4), 50, 1)
check("bootstrap constant lo", res["c"][1], 4.0)
check("bootstrap constant hi", res["c"][2], 4.0)

if failures:
    print("\n".join(failures))
    sys.exit(1)
print("two_objective: all cases hold")
