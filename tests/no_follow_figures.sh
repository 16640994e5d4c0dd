#!/usr/bin/env bash
# The figure scripts write no figure through a planted symbolic link (issue 18, class 2):
# scripts/mrm_plot_style.py save() with a link at a figure's name, and with the figures directory
# a link, fails and leaves the linked file unchanged; without links it writes both files.
#   no_follow_figures.sh SOURCE_DIR SCRATCH      (exit 77: no matplotlib, skipped)
set -euo pipefail
root=$1 scratch=$2
python=/usr/bin/python3
[[ -x $python ]] || python=$(command -v python3)
"$python" -c 'import matplotlib' 2> /dev/null || { echo "no matplotlib: skipped"; exit 77; }
rm -rf "$scratch"; mkdir -p "$scratch/figs" "$scratch/elsewhere"
cd "$scratch"
echo "the user's own file" > victim.txt
ln -s "$scratch/victim.txt" figs/plot.png
ln -s "$scratch/elsewhere" linked_figs
MPLBACKEND=Agg "$python" - "$root/scripts" <<'PY'
import os, sys
sys.path.insert(0, sys.argv[1])
from mrm_plot_style import plt, save

def attempt(out_dir, name):
    fig, ax = plt.subplots()
    ax.plot([0, 1], [0, 1])
    try:
        save(fig, out_dir, name)
    except OSError as e:
        return e
    return None

e = attempt("figs", "plot")
assert e is not None, "save() wrote through a link at figs/plot.png"
e = attempt("linked_figs", "plot")
assert e is not None, "save() wrote into a linked figures directory"
assert os.listdir("elsewhere") == [], os.listdir("elsewhere")
assert attempt("figs", "fine") is None
assert os.path.getsize("figs/fine.png") > 0 and os.path.getsize("figs/fine.svg") > 0
PY
[[ $(cat victim.txt) == "the user's own file" ]] || { echo "FAIL: the linked file changed" >&2; exit 1; }
echo "no_follow_figures: no figure written through a link"
