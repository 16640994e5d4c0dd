#!/usr/bin/env bash
# Byte-identity of a change's outputs: runs the same commands with two mrm-ftc binaries and
# compares what they write.
#   scripts/compare_outputs.sh OLD_MRM_FTC NEW_MRM_FTC [WORK_DIR]
# Runs, with each binary: `reproduce` (the paper study: trajectories, tables, figures (PNG and
# SVG), summaries), both campaign fixtures (tests/fixtures/campaigns: episodes.csv, summaries), and the
# fair comparison's tuning with a small budget (tuning.yaml with budget 40: history, tuned gains,
# held-out tables). Files are compared byte for byte, except summary.json, manifest.json and
# tuning.json, compared with their machine- and run-dependent fields removed (wall time, the
# paths of the checkout, the provenance block): scripts/compare_json.py. SVGs are compared too:
# the figure scripts write them without dates or random ids (scripts/mrm_plot_style.py), so a
# baseline from before that change differs in every SVG. Exit 0: identical.
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
[[ $# -ge 2 ]] || { echo "usage: $0 OLD_MRM_FTC NEW_MRM_FTC [WORK_DIR]" >&2; exit 64; }
old=$(realpath "$1"); new=$(realpath "$2")
work=${3:-$(mktemp -d /tmp/mrm_compare.XXXXXX)}
mkdir -p "$work"
python=/usr/bin/python3
[[ -x $python ]] || python=$(command -v python3)
run_all() {  # BIN DIR
  local bin=$1 dir=$2
  rm -rf "$dir"; mkdir -p "$dir"
  "$bin" reproduce --out "$dir/reproduce" > "$dir/reproduce.log"
  for c in fault_robustness gain_grid; do
    "$bin" campaign "$here/tests/fixtures/campaigns/$c.yaml" --out "$dir/campaign_$c" --workers 2 > "$dir/campaign_$c.log"
  done
  sed 's/^budget: .*/budget: 40/' "$here/scenarios/fair_comparison/tuning.yaml" > "$here/scenarios/fair_comparison/.compare_tuning.yaml"
  "$bin" tune "$here/scenarios/fair_comparison/.compare_tuning.yaml" --out "$dir/tune" --workers 2 > "$dir/tune.log" || {
    rm -f "$here/scenarios/fair_comparison/.compare_tuning.yaml"; return 1; }
  rm -f "$here/scenarios/fair_comparison/.compare_tuning.yaml"
}
# The old outputs are reused when WORK_DIR/old was written by this same binary (its checksum).
old_sum=$(sha256sum "$old" | cut -d' ' -f1)
if [[ -f $work/old/.binary && $(cat "$work/old/.binary") == "$old_sum" ]]; then
  echo "compare_outputs: old outputs reused from $work/old"
else
  echo "compare_outputs: old $old"; run_all "$old" "$work/old"; echo "$old_sum" > "$work/old/.binary"
fi
echo "compare_outputs: new $new"; run_all "$new" "$work/new"
status=0
while IFS= read -r -d '' f; do
  rel=${f#"$work/old/"}
  case $rel in *.log|.binary) continue ;; esac
  g="$work/new/$rel"
  if [[ ! -e $g ]]; then echo "only in old: $rel"; status=1; continue; fi
  case $rel in
    *summary.json|*manifest.json|*tuning.json) "$python" "$here/scripts/compare_json.py" "$f" "$g" || { echo "differs: $rel"; status=1; } ;;
    *) cmp -s "$f" "$g" || { echo "differs: $rel"; status=1; } ;;
  esac
done < <(find "$work/old" -type f -print0)
while IFS= read -r -d '' g; do
  rel=${g#"$work/new/"}
  [[ -e "$work/old/$rel" ]] || { case $rel in *.log|.binary) ;; *) echo "only in new: $rel"; status=1 ;; esac; }
done < <(find "$work/new" -type f -print0)
n=$(find "$work/old" -type f ! -name '*.log' ! -name .binary | wc -l)
if [[ $status -eq 0 ]]; then echo "compare_outputs: identical ($n files) in $work"; else echo "compare_outputs: DIFFERENT (see above) in $work"; fi
exit $status
