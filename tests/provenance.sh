#!/usr/bin/env bash
# Every output says what made it (issue 19, item 1), through the built mrm-ftc:
#   summary.json's provenance block holds the version (as --version prints it), a revision and
#   build type, every file the run read with the SHA-256 that sha256sum prints (scenario, robot
#   file, and for a URDF robot the URDF), and the controller as it resolved: `--controller` of
#   another type runs that type's default gains (recorded, named by the command line), of the
#   scenario's own type the file's gains;
#   `simulate --from DIR/summary.json` repeats the run bitwise (trajectory.csv identical), and
#   refuses (exit 2, one line, nothing written) when a file it read has changed since;
#   a campaign's summary.json and a tuning's tuning.json carry the block too (the campaign file's
#   and base's digests, every controller resolved).
# Usage: provenance.sh PATH/TO/mrm-ftc SOURCE_DIR SCRATCH_DIR
set -u
[[ $# -eq 3 ]] || { echo "usage: $0 PATH/TO/mrm-ftc SOURCE_DIR SCRATCH_DIR" >&2; exit 64; }
cli=$(realpath "$1") src=$(realpath "$2") scratch=$3
py=/usr/bin/python3
rm -rf "$scratch" && mkdir -p "$scratch" || exit 64
scratch=$(realpath "$scratch")
cd "$scratch" || exit 64
passed=0 failed=0
ok() { echo "ok   $1"; passed=$((passed + 1)); }
bad() { echo "FAIL $1"; failed=$((failed + 1)); }
# check NAME PYTHON_EXPR_ON_j FILE: the expression is true of the JSON file's contents `j`
check() {
  if "$py" -c "import json,sys; j=json.load(open(sys.argv[1])); sys.exit(0 if ($2) else 1)" "$3" 2>/dev/null; then
    ok "$1"
  else
    bad "$1"
  fi
}
# digests_match NAME FILE BLOCK_PATH: every provenance source's sha256 is what sha256sum prints
digests_match() {
  local listing
  listing=$("$py" -c "
import json,sys,os
p=json.load(open(sys.argv[1]))['provenance']
for s in p['sources']:
    path=s['path'] if os.path.isabs(s['path']) else os.path.join(p['working_directory'], s['path'])
    print(s['sha256'], path)" "$2") || { bad "$1 (no sources)"; return; }
  if [[ -n $listing ]] && echo "$listing" | sha256sum --check --quiet >/dev/null 2>&1; then ok "$1"; else bad "$1"; fi
}

version=$("$cli" --version | awk '{print $2}')
cp "$src/scenarios/sensitivity_pid_smc_k150.yaml" k150.yaml
"$cli" simulate k150.yaml --controller nftsmc --out other > /dev/null || bad "simulate --controller nftsmc ran"
"$cli" simulate k150.yaml --controller pid_smc --out own > /dev/null || bad "simulate --controller pid_smc ran"
check "version recorded, as --version prints it" "j['provenance']['version'] == '$version'" other/summary.json
check "revision and build type recorded" "j['provenance']['revision'] != '' and j['provenance']['build_type'] != ''" \
  other/summary.json
check "--controller of another type: its defaults (nftsmc k = 117 on every joint), named by the command line" \
  "j['provenance']['controller']['gains']['k'] == [117.0]*3 and j['provenance']['controller']['named_by'] == 'command line'" \
  other/summary.json
check "--controller of the scenario's own type: the file's gains (pid_smc k_switch = 150), named by the file" \
  "j['provenance']['controller']['gains']['k_switch'] == [150.0]*3 and j['provenance']['controller']['named_by'].endswith('k150.yaml')" \
  own/summary.json
check "every option recorded with its value (given or default)" \
  "j['provenance']['controller']['options'] == {'switching': 'sign', 'switching_gain_unit': 'joint_acceleration'}" \
  own/summary.json
check "the scenario and its robot file are the sources" \
  "sorted(s['path'].split('/')[-1] for s in j['provenance']['sources']) == ['k150.yaml', 'mrm3.yaml']" own/summary.json
digests_match "sources' sha256 = sha256sum's" own/summary.json

"$cli" simulate "$src/scenarios/ur5_fault.yaml" --out ur5 > /dev/null; rc=$?
[[ $rc -eq 0 || $rc -eq 3 ]] || bad "ur5_fault ran (exit $rc)"
check "a URDF robot: the URDF is a source" "any(s['path'].endswith('.urdf') for s in j['provenance']['sources'])" \
  ur5/summary.json
digests_match "URDF robot's sources' sha256 = sha256sum's" ur5/summary.json
# The resolved modules are on record: one per URDF joint, each link mass the URDF's (the child
# link's <inertial><mass>), read here from the recorded URDF itself.
check "a URDF robot: the resolved modules, link masses as the URDF gives them" "
(lambda urdf: (lambda et: (lambda root: [m['mass'] for m in j['provenance']['robot']['modules']] == [
   float(root.find(\"link[@name='%s']/inertial/mass\" % root.find(\"joint[@name='%s']/child\" % m['name']).get('link')).get('value'))
   for m in j['provenance']['robot']['modules']] and len(j['provenance']['robot']['modules']) == 6)(et.parse(urdf).getroot()))(
   __import__('xml.etree.ElementTree', fromlist=['x'])))(
 next(s['path'] for s in j['provenance']['sources'] if s['path'].endswith('.urdf')))" ur5/summary.json

# Rerun from the summary alone, from another working directory.
mkdir -p elsewhere
(cd elsewhere && "$cli" simulate --from ../other/summary.json --out ../again > /dev/null) || bad "simulate --from ran"
if cmp -s other/trajectory.csv again/trajectory.csv; then ok "--from: trajectory.csv bitwise the same"; else
  bad "--from: trajectory.csv bitwise the same"; fi
if "$py" -c "
import json,sys
a,b=(json.load(open(f)) for f in sys.argv[1:])
for j in (a,b):
    for k in ('wall_time_s','provenance','scenario'): j.pop(k)
sys.exit(a!=b)" other/summary.json again/summary.json; then
  ok "--from: summary.json the same (but wall time, provenance and the scenario's path, now absolute)"; else
  bad "--from: summary.json the same"; fi
# The paper preset's infinite projection bounds (no projection): recorded as "inf", read back.
cat > paper_preset.yaml <<'EOF2'
robot: mrm3
simulation: {duration: 0.2, control_period: 1.0e-4}
reference: {q: ["0.1*sin(t)", "0.1*sin(t)", "0.1*sin(t)"]}
controller: {type: nn_itsmc, preset: paper}
EOF2
"$cli" simulate paper_preset.yaml --out paper > /dev/null || bad "simulate preset paper ran"
check "an infinite gain (the paper preset's w_f_max) is recorded as \"inf\", not null" \
  "j['provenance']['controller']['gains']['w_f_max'] == ['inf']*3" paper/summary.json
"$cli" simulate --from paper/summary.json --out paper_again > /dev/null 2> err.txt || bad "--from with inf gains ran: $(cat err.txt)"
if cmp -s paper/trajectory.csv paper_again/trajectory.csv; then ok "--from with inf gains: trajectory.csv bitwise the same"
else bad "--from with inf gains: trajectory.csv bitwise the same"; fi
echo "# edited" >> k150.yaml
"$cli" simulate --from own/summary.json --out changed > out.txt 2> err.txt; rc=$?
if [[ $rc -eq 2 && $(wc -l < err.txt) -eq 1 && ! -e changed ]] && grep -q "k150.yaml has changed since" err.txt; then
  ok "--from after the scenario changed: exit 2, one line naming it, nothing written"
else
  bad "--from after the scenario changed (exit $rc: $(cat err.txt))"
fi

# A campaign and a tuning.
"$cli" campaign "$src/tests/fixtures/campaigns/gain_grid.yaml" --out camp --workers 2 --no-figures > /dev/null ||
  bad "campaign ran"
check "campaign: version, the campaign file first among the sources" \
  "j['provenance']['version'] == '$version' and j['provenance']['sources'][0]['path'].endswith('gain_grid.yaml')" \
  camp/summary.json
check "campaign: every controller resolved" \
  "sorted(j['provenance']['controllers']) == sorted(j['controllers']) and all('gains' in c or 'torque' in c for c in j['provenance']['controllers'].values())" \
  camp/summary.json
digests_match "campaign sources' sha256 = sha256sum's" camp/summary.json
mkdir -p tuning && cp "$src"/tests/fixtures/tuning/*.yaml tuning/
sed -i "s|^robot: .*|robot: mrm3|" tuning/base.yaml
"$cli" tune tuning/tune.yaml --out tuned --workers 2 > /dev/null 2>&1 || bad "tune ran"
check "tuning.json: version, sources, each tuned controller resolved" \
  "j['provenance']['version'] == '$version' and len(j['provenance']['sources']) >= 4 and sorted(j['provenance']['controllers']) == ['nftsmc_fast_tuned', 'pid_smc_tuned'] and j['provenance']['controllers']['nftsmc_fast_tuned']['gains']['lambda'] == [1.4]*3" \
  tuned/tuning.json
digests_match "tuning sources' sha256 = sha256sum's" tuned/tuning.json

echo "provenance: $passed passed, $failed failed"
[[ $failed -eq 0 ]]
