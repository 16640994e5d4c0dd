"""The fair comparison's two-objective verdict (docs/fair_comparison.md, "Tracking and smoothness
together"), computed from a two-objective `mrm-ftc tune` run (objective.form: pareto, with
held_out_front): each controller's front points run on the held-out episodes, judged on
(total RMSE, total variation of u per second) together. Standard library only.

Definitions (stated in the report, tested by tests/two_objective_check.py):
- a point's held-out objectives on class k: the means over the class's held-out episodes of the
  total RMSE (rad) and of the total variation of u summed over the joints per second (N m/s,
  motor side); a point that diverges in any episode of the class is left out of that class;
- its front on class k: the points no other point of the same controller dominates (both
  objectives <=, one <);
- hypervolume: the area the front dominates up to the reference point R = (r_ref, v_ref),
  measured in log10 of both objectives (each decade counts the same: the objectives span
  several); points beyond R in either objective add nothing;
- bootstrap: resample the class's episodes with replacement (the same resample for every
  controller, so the comparison stays paired), recompute every mean, the fronts and the
  hypervolumes; the 2.5 and 97.5 percentiles give the interval;
- at matched smoothness: for a threshold V, each controller's front point with the least
  training RMSE among those whose *training* total variation per second is <= V (chosen on
  training, judged on held-out episodes, so the choice does not peek at the verdict's data).
"""
import math
import random


def nondominated(points):
    """The indices of the points (x, y) no other point dominates (minimisation), by x then y."""
    order = sorted(range(len(points)), key=lambda i: (points[i][0], points[i][1], i))
    out, best_y = [], math.inf
    for i in order:
        x, y = points[i]
        if y < best_y:
            out.append(i)
            best_y = y
    return out


def hypervolume_log(points, ref):
    """Area dominated by `points` (x, y > 0) up to ref = (X, Y), in (log10 x, log10 y)."""
    lx, ly = math.log10(ref[0]), math.log10(ref[1])
    pts = [(math.log10(x), math.log10(y)) for x, y in points if x > 0 and y > 0 and x < ref[0] and y < ref[1]]
    front = [pts[i] for i in nondominated(pts)]  # x ascending, y descending
    area, prev_y = 0.0, ly
    for x, y in front:
        area += (lx - x) * (prev_y - y)
        prev_y = y
    return area


def point_means(episodes, indices):
    """(mean RMSE, mean TV rate) over the episodes at `indices`; None when any diverged."""
    r = v = 0.0
    for i in indices:
        e = episodes[i]
        if e is None:
            return None
        r += e[0]
        v += e[1]
    n = len(indices)
    return (r / n, v / n)


def front_hypervolume(per_point, indices, ref):
    """per_point: {point name: [episode (rmse, tv rate) or None if diverged]}."""
    pts = [m for m in (point_means(eps, indices) for eps in per_point.values()) if m is not None]
    return hypervolume_log(pts, ref)


def percentile(sorted_values, q):
    """Linear interpolation between order statistics (as the campaign summaries' p95)."""
    if not sorted_values:
        return None
    h = (len(sorted_values) - 1) * q
    lo = int(math.floor(h))
    hi = min(lo + 1, len(sorted_values) - 1)
    return sorted_values[lo] + (h - lo) * (sorted_values[hi] - sorted_values[lo])


def bootstrap_hypervolumes(controllers, n_episodes, ref, resamples, seed):
    """controllers: {name: per_point}; returns {name: (hv, lo, hi)} and the paired resamples
    {name: [hv per resample]} (the same episode resample for every controller)."""
    rng = random.Random(seed)
    all_idx = list(range(n_episodes))
    draws = {c: [] for c in controllers}
    for _ in range(resamples):
        idx = [rng.randrange(n_episodes) for _ in all_idx]
        for c, pp in controllers.items():
            draws[c].append(front_hypervolume(pp, idx, ref))
    out = {}
    for c, pp in controllers.items():
        d = sorted(draws[c])
        out[c] = (front_hypervolume(pp, all_idx, ref), percentile(d, 0.025), percentile(d, 0.975))
    return out, draws


def matched_point(front_rows, threshold):
    """front_rows: [(row, training rmse, training tv rate)]; the row with the least training RMSE
    among those with training tv rate <= threshold, or None."""
    ok = [r for r in front_rows if r[2] <= threshold]
    return min(ok, key=lambda r: (r[1], r[0]))[0] if ok else None
