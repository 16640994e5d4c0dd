#!/usr/bin/env bash
# Issue 18 through the command line (classes 2, 5 and 9), runnable against any mrm-ftc build (an
# older one fails it: that is how the checks were shown to catch the bugs):
#   hardening_cli.sh MRM_FTC SCRATCH
#  journal_link   PARENT/.out.mrm-campaign/journal planted as a link: the linked file is unchanged
#  two_writers    a second campaign (and a simulate) on the --out of a running campaign: exit 2,
#                 naming the first one's pid; the first one's journal is still there
#  urdf_resume    the URDF a robot file names edited between a kill -9 and --resume: refused
#                 (exit 2) naming it; restored, the resume gives the uninterrupted run's bytes
set -uo pipefail
cli=$(realpath "${1:?usage: hardening_cli.sh MRM_FTC SCRATCH}")
scratch=${2:?SCRATCH}
here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
rm -rf "$scratch"; mkdir -p "$scratch"; scratch=$(cd "$scratch" && pwd); cd "$scratch" || exit 1
fail=0
bad() { echo "hardening_cli: FAIL: $*" >&2; fail=1; }
rows() { local n; n=$(grep -c '^[0-9]' "$1" 2> /dev/null); echo "${n:-0}"; }  # journal lines of finished rows

# The acceptance base, shortened; a campaign of N episodes on it.
sed -e "s/duration: 2.0/duration: ${BASE_DURATION:-0.3}/" -e "s|robot: robots/|robot: $here/tests/fixtures/robots/|" \
  "$here/tests/fixtures/campaign_base.yaml" > base.yaml
campaign() {  # FILE EPISODES
  printf 'base: base.yaml\ncontrollers: [pid_smc]\nepisodes: %s\nseed: 1\nvary:\n  parameters.A: { uniform: [0.1, 0.4] }\n' \
    "$2" > "$1"
}

# ---- journal_link ----
campaign small.yaml 2
mkdir -p p1/.out.mrm-campaign
echo "the user's own file" > victim.txt
ln -s "$scratch/victim.txt" p1/.out.mrm-campaign/journal
"$cli" campaign small.yaml --out p1/out --no-figures > /dev/null 2> journal_link.err
[[ $(cat victim.txt) == "the user's own file" ]] || bad "journal_link: the campaign wrote through p1/.out.mrm-campaign/journal"
grep -q "symbolic link" journal_link.err || bad "journal_link: no message naming the link: $(cat journal_link.err)"

# ---- two_writers ----
campaign long.yaml 400
"$cli" campaign long.yaml --out p2/out --workers 1 --no-figures > /dev/null 2> first.err &
first=$!
for _ in $(seq 3000); do [[ -f p2/.out.mrm-campaign/journal ]] && break; sleep 0.1; done
[[ -f p2/.out.mrm-campaign/journal ]] || bad "two_writers: the first campaign wrote no journal: $(cat first.err)"
timeout 120 "$cli" campaign long.yaml --out p2/out --workers 1 --no-figures > /dev/null 2> second.err
rc=$?
[[ $rc == 2 ]] || bad "two_writers: the second campaign on the same --out exited $rc, not 2"
grep -q "p2/out is being written by pid $first (mrm-ftc campaign long.yaml --out p2/out" second.err ||
  bad "two_writers: the refusal does not name the first run: $(tail -2 second.err)"
timeout 120 "$cli" simulate base.yaml --out p2/out > /dev/null 2> sim.err
rc=$?
[[ $rc == 2 ]] || bad "two_writers: a simulate on the campaign's --out exited $rc, not 2"
kill -0 "$first" 2> /dev/null || bad "two_writers: the first campaign ended before the checks (nothing was tested)"
[[ -f p2/.out.mrm-campaign/journal ]] || bad "two_writers: the first campaign's journal is gone"
kill -9 "$first" 2> /dev/null; wait "$first" 2> /dev/null

# ---- urdf_resume ----
mkdir -p u
cp "$here/models/urdf/ur5_robot.urdf" u/ur5.urdf
sed 's|urdf: urdf/ur5_robot.urdf|urdf: ur5.urdf|' "$here/models/ur5.yaml" > u/ur5.yaml
printf '%s\n' 'robot: ur5.yaml' 'simulation: { duration: 0.3, control_period: 1.0e-4 }' \
  "reference: { q: ['0.1*sin(t)', '0', '0', '0', '0', '0'] }" 'controller: { type: pid_smc }' > u/base.yaml
printf 'base: base.yaml\ncontrollers: [pid_smc]\nepisodes: 60\nseed: 1\nvary:\n  robot.motor.rotor_inertia: { uniform: [1.0e-5, 4.0e-5] }\n' \
  > u/c.yaml
"$cli" campaign u/c.yaml --out u/full --workers 1 --no-figures > /dev/null 2> full.err || bad "urdf_resume: $(cat full.err)"
"$cli" campaign u/c.yaml --out u/cut --workers 1 --no-figures > /dev/null 2> cut.err &
cut=$!
for _ in $(seq 3000); do (( $(rows u/.cut.mrm-campaign/journal) >= 3 )) && break; sleep 0.02; done
kill -9 "$cut" 2> /dev/null
wait "$cut" 2> /dev/null
rc=$?
[[ $rc == 137 ]] || bad "urdf_resume: the run ended (exit $rc) before it was killed; nothing was tested"
cp u/ur5.urdf ur5.urdf.orig
echo '<!-- edited -->' >> u/ur5.urdf
"$cli" campaign u/c.yaml --out u/cut --resume --workers 1 --no-figures > /dev/null 2> resume.err
rc=$?
[[ $rc == 2 ]] || bad "urdf_resume: --resume after the URDF changed exited $rc, not 2"
grep -q "ur5.urdf changed since" resume.err || bad "urdf_resume: the refusal does not name the URDF: $(tail -2 resume.err)"
if [[ $rc == 2 ]]; then
  cp ur5.urdf.orig u/ur5.urdf
  "$cli" campaign u/c.yaml --out u/cut --resume --workers 1 --no-figures > /dev/null 2> resume2.err ||
    bad "urdf_resume: the resume with the URDF restored failed: $(tail -2 resume2.err)"
  cmp -s u/cut/episodes.csv u/full/episodes.csv || bad "urdf_resume: the resumed table differs from the uninterrupted one"
fi

[[ $fail == 0 ]] || exit 1
echo "hardening_cli: journal_link, two_writers, urdf_resume pass"
