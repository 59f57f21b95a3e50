#!/usr/bin/env bash
# `trajbench report DIR --figures`: the figures (valid PNG and SVG, one per expected plot), the
# tasks' exports, figures.html, the static page (it references only files that exist, nothing on the network),
# deterministic output, and a clear message rather than a traceback without matplotlib.
# usage: figures_test.sh path/to/trajbench path/to/scripts/find_python.sh [sanitized]
# Exits 77 (ctest's SKIP_RETURN_CODE) when no interpreter on this machine has matplotlib.
# `sanitized` (the ASan and TSan trees) leaves out the checks that run no compiled code (the
# script rerun for determinism, the script alone without matplotlib): the release tree runs
# them, and a sanitizer would repeat them to the byte.
set -u
bin=$1
find_python=$2
sanitized=$([[ ${3:-} == sanitized ]] && echo 1 || echo 0)
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }

python=$(env -u TRAJBENCH_PYTHON bash "$find_python" matplotlib numpy)
[[ $? -eq 0 && -n "$python" ]] || {
  echo "SKIP: no Python interpreter with matplotlib (bash scripts/setup.sh installs it)"
  exit 77
}
echo "plotting with $python"
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT

# Three coarse tasks (2 deg, 20 mm cells) and two algorithms: a few seconds end to end.
cat >"$scratch/spec.json" <<'JSON'
{"name": "figures", "trials": 3, "budget": 1500, "seed": 3,
 "problems": [{"name": "delta2d", "options": {"resolution": 2, "cell_mm": 20}},
              {"name": "delta3d", "options": {"resolution": 3, "cell_mm": 20}},
              "maze2d"],
 "algorithms": [{"name": "random", "label": "RS", "options": {"batch": 50}},
                {"name": "pso", "label": "PSO", "options": {"population": 30, "iterations": 40}}]}
JSON
dir=$scratch/run
"$bin" run -q "$scratch/spec.json" -o "$dir" >/dev/null || fail "trajbench run"
cp -r "$dir" "$scratch/run-copy"

out=$(TRAJBENCH_PYTHON=$python "$bin" report "$dir" --figures 2>&1)
status=$?
[[ $status -eq 0 ]] || { fail "report --figures exit $status"; echo "$out" | tail -20; }
grep -q "Traceback" <<<"$out" && fail "a traceback: $out"

# Exactly these images, each in both formats.
expected=(convergence-delta2d convergence-delta3d convergence-maze2d final-delta2d final-delta3d
          final-maze2d trajectories-delta2d trajectories-delta3d trajectories-maze2d
          workspace-delta2d workspace-delta3d critical-difference
          ecdf-delta2d ecdf-delta3d ecdf-maze2d ert-delta2d ert-delta3d ert-maze2d ecdf-all)
want=$(for f in "${expected[@]}"; do echo "$f.png"; echo "$f.svg"; done | sort)
got=$(cd "$dir/figures" 2>/dev/null && ls *.png *.svg 2>/dev/null | sort)
[[ "$want" == "$got" ]] || fail "figures: want
$want
got
$got"
# Valid files: the PNG signature and an IHDR of a sensible size; an SVG whose root is <svg>.
"$python" - "$dir/figures" "${expected[@]}" <<'PY' || fail "figure validity"
import pathlib, struct, sys
import xml.etree.ElementTree as ET
folder, names = pathlib.Path(sys.argv[1]), sys.argv[2:]
bad = 0
for name in names:
    png = (folder / f"{name}.png").read_bytes()
    width, height = struct.unpack(">II", png[16:24]) if len(png) > 24 else (0, 0)
    if png[:8] != b"\x89PNG\r\n\x1a\n" or png[12:16] != b"IHDR" or not (300 < width < 2500
                                                                          and 150 < height < 2500):
        print(f"{name}.png: not a PNG of a figure (size {width} x {height})"); bad += 1
    if len(png) > 400_000:
        print(f"{name}.png: {len(png)} bytes"); bad += 1
    root = ET.parse(folder / f"{name}.svg").getroot()
    if root.tag != "{http://www.w3.org/2000/svg}svg":
        print(f"{name}.svg: root is {root.tag}"); bad += 1
sys.exit(1 if bad else 0)
PY

# The exports: every task's cell sets as JSON (no STL without --stl), the obstacle's image, and
# each algorithm's best trial, whose values are the lowest of trials.jsonl.
for f in tasks.json delta2d/C_theta.json delta3d/A_theta.json delta3d/C_theta.json \
         maze2d/free.json maze2d/best.json; do
  [[ -s "$dir/export/$f" ]] || fail "no export/$f"
done
stl_files=$(find "$dir/export" -name '*.stl')
[[ -z "$stl_files" ]] || fail "STL files without --stl: $stl_files"
"$python" - "$dir" <<'PY' || fail "best trajectories"
import json, pathlib, sys
d = pathlib.Path(sys.argv[1])
trials = [json.loads(l) for l in open(d / "trials.jsonl")]
bad = 0
for task in ("delta2d", "delta3d", "maze2d"):
    best = json.load(open(d / "export" / task / "best.json"))
    start = json.load(open(d / "export" / task / "task.json"))["start"]
    if [b["algorithm"] for b in best] != ["RS", "PSO"]:
        print(task, "best.json lists", [b["algorithm"] for b in best]); bad += 1
    for b in best:
        lowest = min(t["best_value"] for t in trials
                     if t["problem"] == task and t["algorithm"] == b["algorithm"])
        trajectory = json.load(open(d / "export" / task / b["file"]))
        if b["best_value"] != lowest or abs(trajectory["penalised_cost"] - lowest) > 1e-9:
            print(task, b["algorithm"], b["best_value"], "is not the lowest", lowest); bad += 1
        if trajectory["vertices"][0] != start:
            print(task, "trajectory starts at", trajectory["vertices"][0]); bad += 1
sys.exit(1 if bad else 0)
PY

# The page: every local reference exists, nothing is fetched from the network, and every PNG
# figure and each problem's table are on it.
"$python" - "$dir" <<'PY' || fail "figures.html"
import html.parser, pathlib, sys
d = pathlib.Path(sys.argv[1])
class Refs(html.parser.HTMLParser):
    def __init__(self):
        super().__init__(); self.refs = []; self.tables = 0
    def handle_starttag(self, tag, attrs):
        self.tables += tag == "table"
        self.refs += [v for k, v in attrs if k in ("src", "href") and not v.startswith("#")]
page = (d / "figures.html").read_text()
parser = Refs(); parser.feed(page)
bad = 0
for ref in parser.refs:
    if "://" in ref or ref.startswith("//") or not (d / ref).is_file():
        print("figures.html references", ref); bad += 1
for png in sorted((d / "figures").glob("*.png")):
    if f'src="figures/{png.name}"' not in page:
        print("figures.html does not show", png.name); bad += 1
if "<link" in page or "@import" in page or "<script" in page:
    print("figures.html loads something"); bad += 1
if parser.tables < 4 or "Friedman" not in page:
    print("figures.html: tables missing"); bad += 1
sys.exit(1 if bad else 0)
PY

# The script the binary carries and wrote into the folder is the repository's.
source_script=$(dirname "$0")/../../cli/src/make_figures.py
cmp -s "$dir/figures/make_figures.py" "$source_script" ||
  fail "figures/make_figures.py differs from $source_script (rebuild trajbench)"

# Deterministic: the script, rerun on the same files, writes the same bytes (SVG only, to keep
# the test short; the PNGs are drawn by the same Agg pipeline without a date).
if [[ $sanitized -eq 0 ]]; then
cp -r "$dir/figures" "$scratch/first"
cp "$dir/figures.html" "$scratch/first/"
"$python" "$dir/figures/make_figures.py" "$dir" --formats svg >/dev/null ||
  fail "rerunning make_figures.py"
for f in "$scratch/first"/*.svg; do
  cmp -s "$f" "$dir/figures/$(basename "$f")" || fail "$(basename "$f") differs on a rerun"
done
# The page of an SVG-only run shows the SVGs; with the first run's PNGs it was the same text.
sed 's/\.svg"/.png"/g' "$dir/figures.html" | cmp -s - "$scratch/first/figures.html" ||
  fail "figures.html differs on a rerun"
else
  echo "sanitized tree: the rerun of make_figures.py is the release tree's check"
fi

# No matplotlib: the tables are written, a message says how to get the figures, exit 0.
stub=$scratch/python-without-matplotlib
printf '#!/bin/sh\necho "ModuleNotFoundError: No module named matplotlib" >&2\nexit 1\n' >"$stub"
chmod +x "$stub"
copy=$scratch/run-copy
out=$(TRAJBENCH_PYTHON=$stub "$bin" report "$copy" --figures --stl 2>&1)
status=$?
[[ $status -eq 0 ]] || fail "without matplotlib: exit $status (want 0)"
# --stl: the 3D sets' boundaries too (the exports come before the script).
for f in delta3d/A_theta.stl delta3d/C_theta.stl delta2d/A_P.stl; do
  [[ -s "$copy/export/$f" ]] || fail "--stl: no export/$f"
done
for pattern in "figures: not made: no Python interpreter with matplotlib" \
               "apt-get install python3-matplotlib" "TRAJBENCH_PYTHON"; do
  grep -q -- "$pattern" <<<"$out" || fail "without matplotlib: no '$pattern' in: $out"
done
grep -q -e "Traceback" -e "ModuleNotFoundError" <<<"$out" && fail "without matplotlib: $out"
[[ -s "$copy/report.md" && -s "$copy/report.json" ]] || fail "without matplotlib: no tables"
[[ -e "$copy/figures.html" ]] && fail "without matplotlib: a figures.html"
# The script itself, run by an interpreter without matplotlib, says so in one message.
bare=$(command -v python3)
if [[ $sanitized -eq 1 ]]; then
  echo "sanitized tree: make_figures.py without matplotlib is the release tree's check"
elif [[ -n "$bare" ]] && ! "$bare" -c "import matplotlib" 2>/dev/null; then
  out=$("$bare" "$copy/figures/make_figures.py" "$copy" 2>&1)
  status=$?
  [[ $status -ne 0 ]] || fail "make_figures.py without matplotlib: exit 0"
  grep -q "apt-get install python3-matplotlib" <<<"$out" || fail "make_figures.py: $out"
  grep -q "Traceback" <<<"$out" && fail "make_figures.py without matplotlib: $out"
else
  echo "note: no python3 without matplotlib on PATH; the script's own message is not checked"
fi

# A folder where no trial reached any target: the figures are drawn all the same (the ERT
# axis has no value to put on a log scale).
"$bin" run -q -p rastrigin:dimension=10 -a random --trials 3 --budget 20 -o "$scratch/unreached" \
  >/dev/null || fail "trajbench run (unreached)"
out=$(TRAJBENCH_PYTHON=$python "$bin" report "$scratch/unreached" --figures 2>&1) ||
  fail "report --figures with no target reached: $out"
[[ -s $scratch/unreached/figures.html ]] || fail "no figures.html with no target reached"

if [[ $failures -ne 0 ]]; then
  echo "$failures figure check(s) failed"
  exit 1
fi
echo "all figure checks passed"
