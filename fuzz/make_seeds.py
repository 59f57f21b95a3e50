"""Writes the fuzz targets' seed inputs, made of the real files: the committed baseline result
folder (its manifest, its spec, its trial records and their options) and the guide's spec
examples; for merge and the shard manifests, that folder cut into two shards as `run --shard
K/2` writes them.

usage: make_seeds.py SOURCE_DIR CORPUS_DIR   (CORPUS_DIR/NAME/ for each target; existing
inputs are kept, so a corpus grows from run to run)
"""
import json
import pathlib
import re
import sys

source, corpus = pathlib.Path(sys.argv[1]), pathlib.Path(sys.argv[2])
baseline = source / "experiments" / "baselines" / "paper-quick"
manifest_text = (baseline / "manifest.json").read_text()
manifest = json.loads(manifest_text)
lines = (baseline / "trials.jsonl").read_text().splitlines()
# One record per (problem, algorithm): every option set and trace shape, without 30 copies.
records, seen = [], set()
for line in lines:
    record = json.loads(line)
    key = (record["problem"], record["algorithm"])
    if key not in seen:
        seen.add(key)
        records.append(line)
# The spec examples of the guide (docs/experiments.md and the others) and of README.md.
pages = [source / "README.md", *sorted((source / "docs").glob("*.md"))]
guide = "\n".join(page.read_text() for page in pages)
specs = [json.dumps(manifest["spec"])]
specs += [block for block in re.findall(r"```json\n(.*?)```", guide, re.S) if '"problems"' in block]


def write(target, name, text):
    folder = corpus / target
    folder.mkdir(parents=True, exist_ok=True)
    (folder / f"seed-{name}").write_bytes(text.encode())


for i, spec in enumerate(specs):
    write("spec", f"{i}", spec)
for i, line in enumerate(records):
    write("trial_record", f"{i}", line)
    options = json.loads(line)["options"]
    options.pop("staged", None)
    # options: byte 0 picks the entry (any value works), byte 1's low bit: 1 JSON, 0 k=v text.
    write("options", f"json-{i}", chr(i % 64 + 32) + "1" + json.dumps(options))
    write("options", f"text-{i}",
          chr(i % 64 + 32) + "0" + ",".join(f"{k}={v}" for k, v in options.items()))
write("result_folder", "baseline", manifest_text + "\n---\n" + "\n".join(records[:3]) + "\n")
write("result_folder", "cut", manifest_text + "\n---\n" + records[0] + "\n" + records[1][:40])
# The record rules' other side (LoadResultFolder's RecordRules): a failed trial that evaluated no
# point, as an isolated trial's crash is written, and a manifest without problem_info, whose
# points have no dimension or box to be checked against.
failed = dict(json.loads(records[0]), termination="failed", message="isolated trial: signal 11",
              best_value=None, best_point=[], evaluations=0, trace=[], feasible=False)
write("result_folder", "failed", manifest_text + "\n---\n" + json.dumps(failed) + "\n")
bare = {key: value for key, value in manifest.items() if key != "problem_info"}
write("result_folder", "no-problem-info", json.dumps(bare) + "\n---\n" + records[0] + "\n")

def shard_manifest(index, count):
    return json.dumps(dict(manifest, shard={"index": index, "count": count}), indent=2)


def merged_manifest():
    inputs = [{"folder": f"shard-{k}", "shard": {"index": k, "count": 2}, "host": "node", "started_at":
               manifest.get("started_at", "")} for k in range(2)]
    return json.dumps(dict(manifest, merged_from=inputs), indent=2)


write("result_folder", "shard", shard_manifest(1, 2) + "\n---\n" + records[1] + "\n")
write("result_folder", "merged", merged_manifest() + "\n---\n" + "\n".join(records[:2]) + "\n")
# merge: byte 0's low bit is --allow-incomplete; the two folders are split at a line "===".
halves = [shard_manifest(k, 2) + "\n---\n" + "\n".join(records[k::2][:3]) + "\n" for k in range(2)]
write("merge", "shards", "1" + halves[0] + "\n===\n" + halves[1])
write("merge", "shards-strict", "0" + halves[0] + "\n===\n" + halves[1])
write("merge", "overlap", "1" + halves[0] + "\n===\n" + halves[0])
write("merge", "cut", "1" + halves[0] + "\n===\n" + halves[1][:-30])
# shard: the --shard text; its lines are also SLURM_ARRAY_TASK_ID, _MIN and _COUNT.
for name, text in [("k-of-n", "3/8"), ("auto", "auto"), ("slurm", "5\n1\n10"),
                   ("slurm-no-min", "0\n\n4"), ("last", "999999/1000000")]:
    write("shard", name, text)
print(f"seeds: {len(specs)} specs, {len(records)} records in {corpus}")
