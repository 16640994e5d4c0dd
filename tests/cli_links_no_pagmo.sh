#!/usr/bin/env bash
# mrm-ftc must not load pagmo2 (nor TBB and Boost.Serialization, which come with it): their
# static initialisers cost every start ~65 ms CPU; `tune` runs mrm-ftc-tune (CMakeLists.txt,
# app/commands/tune_forward.cpp). Usage: cli_links_no_pagmo.sh PROGRAM. Exit 1 when PROGRAM
# loads one of them; tests/CMakeLists.txt also runs it on mrm-ftc-tune, where it must fail.
set -euo pipefail
program=${1:?usage: cli_links_no_pagmo.sh PROGRAM}
libs=$(ldd "$program")
if grep -E 'libpagmo|libtbb|libboost_serialization' <<< "$libs"; then
  echo "cli_links_no_pagmo.sh: $program loads the libraries above (pagmo2 belongs to mrm-ftc-tune)" >&2
  exit 1
fi
echo "cli_links_no_pagmo.sh: $program loads $(wc -l <<< "$libs") libraries, none of pagmo2's"
