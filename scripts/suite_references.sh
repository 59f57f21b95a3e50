#!/usr/bin/env bash
# Recomputes the committed references of a suite's instances (docs/suite.md): every instance of the
# suite file without "awaiting_reference" and with options of its own (the default instances'
# references are problems/references/TASK.json) gets
#   trajbench reference NAME --set OPTIONS [--improve-from FOLDER...] -o problems/references/SUITE/LABEL.json
# (time limits in CPU seconds: 60 in 2D, 580 in 3D, one thread)
# and a line with its bracket and time. Rebuild afterwards: the references are built into the
# problems library.
# usage: scripts/suite_references.sh [BUILD_DIR] [SUITE_FILE] [FOLDER...]
# FOLDERs: result folders whose trials' best points start each UB too (make references passes the
# archive's and the quick baseline's).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$root/build/release}
suite_file=${2:-$root/experiments/suites/trajbench-v1.json}
improve=()
(($# > 2)) && improve=(--improve-from "${@:3}")
bin=$build/apps/trajbench
[[ -x $bin ]] || { echo "error: $bin not built" >&2; exit 2; }
python=/usr/bin/python3
[[ -x $python ]] || python=python3
# label name k=v,k=v (lists as comma-separated values, as --set takes them)
"$python" - "$suite_file" >"${TMPDIR:-/tmp}/suite_references.$$" <<'PY'
import json, sys
suite = json.load(open(sys.argv[1]))
print(suite["suite"])
for p in suite["problems"]:
    if p.get("awaiting_reference") or not p.get("options"):
        continue
    sets = [f"{k}=" + (",".join(str(x) for x in v) if isinstance(v, list) else str(v))
            for k, v in p["options"].items()]
    # the 3D solver's time limit is 580 s of CPU (with the step in progress when it passes and
    # reading the folders, the command stays within 10 minutes), the 2D one's 60 s
    # (docs/references.md)
    limit = 580 if p["name"] in ("delta3d", "maze3d") else 60
    print(p["label"], p["name"], limit, ",".join(sets))
PY
exec 3<"${TMPDIR:-/tmp}/suite_references.$$"
rm -f "${TMPDIR:-/tmp}/suite_references.$$"
read -r suite <&3
mkdir -p "$root/problems/references/$suite"
while read -r label name limit set <&3; do
  out=$("$bin" reference "$name" --set "$set" --threads 1 --time-limit "$limit" --quiet "${improve[@]}" \
        -o "$root/problems/references/$suite/$label.json")
  echo "$label: $(grep -E '^[a-z0-9]+: LB' <<<"$out") ($(grep '^time' <<<"$out"))"
done
