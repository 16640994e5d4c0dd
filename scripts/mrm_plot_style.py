"""What every mrm-ftc figure shares: controller names, colours and line styles, axis labels of
campaign key paths, and how a figure is saved (reproducible PNG and SVG bytes).

Imported by plot_figures.py, plot_campaign.py and plot_tuning.py (the same directory), so that a
controller has one name and one colour in every figure. Needs matplotlib (Debian python3-matplotlib).

Controller names: a controller type (`pid_smc`), optionally with a variant suffix (`_tuned`,
`_paper`, `_paper_Nm`, as the tuning and the paper's study name them). The type gives the hue and
the name ("PID-SMC"), the variant the shade, the line style and the marker. A name of no known
type gets a colour of its own from FALLBACK_COLORS, by its order among the unknown names of the
figure, and is shown as it is.
"""
import re

import matplotlib

matplotlib.use("Agg")
import matplotlib.colors as mcolors  # noqa: E402
import matplotlib.pyplot as plt  # noqa: E402

# SVGs without random ids or dates: the same run gives the same bytes (svg.hashsalt seeds the
# ids matplotlib would otherwise draw at random; the Date metadata is left out in save()).
matplotlib.rcParams["svg.hashsalt"] = "mrm-ftc"
matplotlib.rcParams["svg.fonttype"] = "path"

# The controller types, in the order every legend lists them (the paper's: baselines first).
TYPES = {
    "pid_smc": ("PID-SMC", "tab:blue"),
    "nftsmc": ("NFTSMC", "tab:green"),
    "nn_itsmc": ("NN-ITSMC (proposed)", "tab:red"),
    "pd_jtf": ("PD + JTF", "tab:purple"),
    "computed_torque": ("computed torque", "tab:brown"),
    "open_loop": ("open loop", "0.35"),
}
# Variant suffixes, in legend order: (label, shade: 0 = the type's colour, < 0 darker, > 0
# lighter, line style, marker, box hatch).
VARIANTS = {
    "": ("", 0.0, "-", "o", None),
    "_paper": ("paper gains", 0.45, ":", "^", "//"),
    "_paper_Nm": ("paper gains, k in N m", 0.25, "-.", "v", "xx"),
    "_tuned": ("tuned", -0.35, "--", "s", ".."),
}
FALLBACK_COLORS = ["tab:orange", "tab:cyan", "tab:olive", "tab:pink", "tab:gray", "gold", "navy", "maroon"]


def split_name(name, ctype=None):
    """(type, variant suffix) of a controller name; type None when no known type matches.
    `ctype` (when the caller knows the type, e.g. from tuning.json) is used for the hue."""
    for suffix in sorted(VARIANTS, key=len, reverse=True):
        if suffix and name.endswith(suffix):
            base = name[: -len(suffix)]
            if base in TYPES or (ctype is not None and base == ctype):
                return (ctype or base), suffix
    if name in TYPES or (ctype is not None and name == ctype):
        return (ctype or name), ""
    return None, None  # a name of its own: a fallback colour, shown as it is


def _shade(color, amount):
    r, g, b = mcolors.to_rgb(color)
    if amount >= 0:
        return (r + (1 - r) * amount, g + (1 - g) * amount, b + (1 - b) * amount)
    return (r * (1 + amount), g * (1 + amount), b * (1 + amount))


class Palette:
    """Names, colours and styles of one figure's controllers (and of every other figure's: the
    mapping depends on the name only, except the fallback colours of unknown names)."""

    def __init__(self, names, types=None):
        self._types = types or {}
        self.names = sorted(names, key=lambda n: self._order(n, self._types.get(n)))
        unknown = [n for n in self.names if not self._known(n)]
        self._fallback = {n: FALLBACK_COLORS[k % len(FALLBACK_COLORS)] for k, n in enumerate(unknown)}

    def _known(self, name):
        t, v = split_name(name, self._types.get(name))
        return t in TYPES and v in VARIANTS

    @staticmethod
    def _order(name, ctype):
        t, v = split_name(name, ctype)
        ti = list(TYPES).index(t) if t in TYPES else len(TYPES)
        vi = list(VARIANTS).index(v) if v in VARIANTS else len(VARIANTS)
        return (ti, vi, name)

    def label(self, name):
        if not self._known(name):
            return name
        t, v = split_name(name, self._types.get(name))
        return TYPES[t][0] if not v else f"{TYPES[t][0]}, {VARIANTS[v][0]}"

    def color(self, name):
        if not self._known(name):
            return self._fallback.get(name, FALLBACK_COLORS[0])
        t, v = split_name(name, self._types.get(name))
        return _shade(TYPES[t][1], VARIANTS[v][1])

    def _variant(self, name):
        v = split_name(name, self._types.get(name))[1] if self._known(name) else ""
        return VARIANTS[v]

    def line(self, name):
        """Keyword arguments of a line of this controller."""
        return dict(color=self.color(name), ls=self._variant(name)[2], label=self.label(name))

    def marker(self, name):
        return self._variant(name)[3]

    def hatch(self, name):
        return self._variant(name)[4]


# Campaign key paths (docs/file_formats.md "Key paths and overrides") -> axis label and unit.
# The first pattern that matches the whole path wins; {i} is the 1-based number of the first index.
# A path that matches none is shown as it is.
KEY_PATH_LABELS = [
    (r"faults\[(\d+)\]\.at", "fault{i} onset", "s"),
    (r"faults\[(\d+)\]\.joint", "fault{i} joint", None),
    (r"faults\[(\d+)\]\.fraction", "fault{i}: lost fraction of the torque", "0-1"),
    (r"faults\[(\d+)\]\.torque", "fault{i}: bias torque", "N m, motor side"),
    (r"faults\[(\d+)\]\.expr", "fault{i}: expression", None),
    (r"faults\[(\d+)\]\.type", "fault{i}: type", None),
    (r"robot\.modules\[(\d+)\]\.link\.mass", "link {i} mass", "kg"),
    (r"robot\.modules\[(\d+)\]\.motor\.rotor_inertia", "motor {i} rotor inertia", "kg m²"),
    (r"robot\.modules\[(\d+)\]\.motor\.gear_ratio", "joint {i} gear ratio", None),
    (r"robot\.modules\[(\d+)\]\.friction\.viscous", "joint {i} viscous friction", "N m s/rad, motor side"),
    (r"robot\.modules\[(\d+)\]\.friction\.coulomb", "joint {i} Coulomb friction", "N m, motor side"),
    (r"robot\.modules\[(\d+)\]\.friction\.stribeck", "joint {i} Stribeck friction", "N m, motor side"),
    (r"sensors\.noise\.q", "encoder noise std", "rad"),
    (r"sensors\.noise\.dq", "velocity noise std", "rad/s"),
    (r"sensors\.noise\.tau_s", "torque-sensor noise std", "N m, joint side"),
    (r"sensors\.encoder_counts_per_rev", "encoder counts per joint revolution", None),
    (r"simulation\.control_period", "control period", "s"),
    (r"simulation\.duration", "duration", "s"),
    (r"controller\.gains\.k_switch", "switching gain k_switch", "rad/s² by default"),
    (r"controller\.type", "controller", None),
    (r"controller\.preset", "controller preset", None),
]


def key_path_label(path):
    """An axis label for a campaign's varied key path: its meaning and unit, then the path."""
    for pattern, text, unit in KEY_PATH_LABELS:
        m = re.fullmatch(pattern, path)
        if not m:
            continue
        i = int(m.group(1)) + 1 if m.groups() else None
        if "{i}" in text:
            # the first fault is "fault", the others "fault 2", ...; modules and joints are numbered
            text = text.replace("fault{i}", "fault" if i == 1 else f"fault {i}").replace("{i}", str(i))
        return f"{text} ({unit})  [{path}]" if unit else f"{text}  [{path}]"
    return path


def save(fig, out_dir, name, dpi=130):
    """NAME.png and NAME.svg in out_dir; the same figure gives the same bytes.

    Written without following symbolic links (docs/security.md): out_dir is opened with
    O_DIRECTORY | O_NOFOLLOW and each file relative to it with O_NOFOLLOW, so that a link planted
    at out_dir or at a figure's name makes the script fail instead of writing where it points."""
    import os

    dir_fd = os.open(out_dir, os.O_RDONLY | os.O_DIRECTORY | os.O_NOFOLLOW | os.O_CLOEXEC)
    try:
        for ext in ("png", "svg"):
            fd = os.open(f"{name}.{ext}", os.O_WRONLY | os.O_CREAT | os.O_TRUNC | os.O_NOFOLLOW | os.O_CLOEXEC,
                         0o666, dir_fd=dir_fd)
            with os.fdopen(fd, "wb") as f:
                fig.savefig(f, format=ext, dpi=dpi, bbox_inches="tight",
                            metadata={"Date": None} if ext == "svg" else None)
    finally:
        os.close(dir_fd)
    plt.close(fig)
