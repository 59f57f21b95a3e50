"""A synthetic result folder of a full reproduction's size, to time the anytime analysis.

Usage: make_anytime_folder.py BASE_FOLDER OUT_FOLDER [SCALE] [POINTS]

Copies BASE_FOLDER's manifest (experiments/baselines/paper-quick: 180 trials, 2.5e6 evaluations)
and rewrites each trial with its evaluation count and trace times SCALE (default 64: 1.6e8
evaluations, the full reproduction's), and its trace densified to about POINTS improvements
(default 1000: more than the full runs record) by geometric steps between the recorded ones.
Not a real experiment: its values only keep every trace valid (increasing evaluations,
non-increasing best values).
"""

import json
import pathlib
import shutil
import sys


def main():
    base, out = pathlib.Path(sys.argv[1]), pathlib.Path(sys.argv[2])
    scale = int(sys.argv[3]) if len(sys.argv) > 3 else 64
    points = int(sys.argv[4]) if len(sys.argv) > 4 else 1000
    out.mkdir(parents=True, exist_ok=True)
    shutil.copy(base / "manifest.json", out / "manifest.json")
    lines = []
    for line in open(base / "trials.jsonl"):
        r = json.loads(line)
        r["evaluations"] *= scale
        trace = [[e * scale, v] for e, v in r["trace"]]
        extra = max(1, points // max(1, len(trace)))
        dense = []
        for (e0, v0), (e1, v1) in zip(trace, trace[1:] + [[r["evaluations"] + 1, trace[-1][1]]]):
            dense.append([e0, v0])
            for k in range(1, extra):
                e = e0 + (e1 - e0) * k // extra
                if dense[-1][0] < e < e1 and v1 < v0:
                    dense.append([e, v0 - (v0 - v1) * k / extra / 2])
        r["trace"] = dense
        lines.append(json.dumps(r, separators=(",", ":")))
    (out / "trials.jsonl").write_text("\n".join(lines) + "\n")
    total = sum(json.loads(l)["evaluations"] for l in lines)
    points = sum(len(json.loads(l)["trace"]) for l in lines)
    print(f"{out}: {len(lines)} trials, {total:.3g} evaluations, {points} trace points")


if __name__ == "__main__":
    main()
