"""Runs the examples of README.md and the guide (docs/*.md): every fenced block marked sh, bash,
console or python either runs here or is preceded by a line `<!-- not run: REASON -->`; a block
with neither fails, so no example goes stale unseen.

- sh, bash: the block runs in bash (-e) from the source tree; it must exit 0.
- console: each line `$ COMMAND` runs in bash in the page's working folder, and the lines after it, up
  to the next `$ `, are its expected output (a line `...` stands for any number of lines); a
  command must exit 0.
- python: the block runs in the interpreter given, with the built package on PYTHONPATH.
- A sh, bash or python block followed directly by a ```text block must print exactly that text.
- A yaml or json block (the CI jobs, the specs) must parse (yaml: where PyYAML is installed).

Blocks run in a working folder fresh for each page, which links the source tree's top-level
entries (so `experiments/...` and `build/...` resolve) but holds what the examples write (`-o r`
never lands in the source tree). The built trajbench is first on PATH, and TMPDIR is a scratch
folder, fresh for each page.
usage: run_examples.py SOURCE_DIR [PAGE...] --bin DIR [--python PYTHON --python-path DIR]
Prints one line per block and 'N passed, N failed, N skipped'; exit 1 when a block failed."""
import argparse
import json
import os
import pathlib
import re
import subprocess
import sys
import tempfile

try:
    import yaml
except ImportError:
    yaml = None

RUN = ("sh", "bash", "console", "python")
PARSE = ("yaml", "json")
MARK = re.compile(r"^<!-- not run: \S.* -->$")
TIMEOUT = 120


def blocks(text):
    """(line, language, body, marked, expected text or None) for each fenced block to judge."""
    lines = text.split("\n")
    found = []
    i = 0
    while i < len(lines):
        fence = re.match(r"^```(\w*)\s*$", lines[i])
        if not fence:
            i += 1
            continue
        start, language = i, fence.group(1)
        j = i + 1
        while j < len(lines) and lines[j].rstrip() != "```":
            j += 1
        body = "\n".join(lines[i + 1:j])
        i = j + 1
        if language not in RUN + PARSE:
            continue
        before = next((l for l in reversed(lines[:start]) if l.strip()), "")
        expected = None
        if i < len(lines) and lines[i].rstrip() == "```text":
            k = i + 1
            while k < len(lines) and lines[k].rstrip() != "```":
                k += 1
            expected = "\n".join(lines[i + 1:k])
            i = k + 1
        found.append((start + 1, language, body, bool(MARK.match(before.strip())), expected))
    return found


def matches(expected, actual):
    """Whether the lines of actual fit expected, where a line '...' matches any run of lines."""
    want = [l.rstrip() for l in expected.strip("\n").split("\n")] if expected.strip() else []
    got = [l.rstrip() for l in actual.rstrip("\n").split("\n")] if actual.strip() else []

    def fit(w, g):
        if w == len(want):
            return g == len(got)
        if want[w] == "...":
            return any(fit(w + 1, h) for h in range(g, len(got) + 1))
        return g < len(got) and got[g] == want[w] and fit(w + 1, g + 1)

    return fit(0, 0)


def console_steps(body):
    """(command, expected output) pairs of a console block."""
    steps = []
    for line in body.split("\n"):
        if line.startswith("$ "):
            steps.append([line[2:], []])
        elif steps and steps[-1][0].endswith("\\") and not steps[-1][1]:
            steps[-1][0] = steps[-1][0][:-1] + "\n" + line
        elif steps:
            steps[-1][1].append(line)
    return [(command, "\n".join(out)) for command, out in steps]


def parse_error(language, body):
    """Why the block does not parse, or None."""
    try:
        if language == "json":
            json.loads(body)
        elif yaml is not None:
            yaml.safe_load(body)
    except Exception as error:  # the parsers' own errors name the line
        return f"does not parse as {language}: {error}"
    return None


def run(command, env, cwd, stdin=None):
    done = subprocess.run(command, input=stdin, capture_output=True, text=True, env=env,
                          cwd=cwd, timeout=TIMEOUT)
    return done.returncode, done.stdout, done.stderr


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("source", type=pathlib.Path)
    parser.add_argument("--bin", required=True, help="the folder of the built trajbench")
    parser.add_argument("--python", help="the interpreter the package was built for")
    parser.add_argument("--python-path", help="the built package's folder (PYTHONPATH)")
    parser.add_argument("pages", nargs="*")
    args = parser.parse_args()
    source = args.source.resolve()
    pages = [source / p for p in args.pages] or [source / "README.md",
                                                 *sorted((source / "docs").glob("*.md"))]
    passed = failed = skipped = 0
    for page in pages:
        name = page.relative_to(source)
        with tempfile.TemporaryDirectory() as scratch:
            work = pathlib.Path(scratch) / "work"
            work.mkdir()
            for entry in source.iterdir():
                if entry.name not in ("out", ".git"):
                    (work / entry.name).symlink_to(entry)
            tmp = pathlib.Path(scratch) / "tmp"
            tmp.mkdir()
            env = dict(os.environ, TMPDIR=str(tmp),
                       PATH=f"{pathlib.Path(args.bin).resolve()}{os.pathsep}{os.environ['PATH']}")
            if args.python_path:
                env["PYTHONPATH"] = args.python_path
            for line, language, body, marked, expected in blocks(page.read_text()):
                where = f"{name}:{line} ({language})"
                if marked:
                    skipped += 1
                    continue
                problems = []
                try:
                    if language in PARSE:
                        error = parse_error(language, body)
                        if error is None and language == "yaml" and yaml is None:
                            skipped += 1
                            continue
                        if error:
                            problems.append(error)
                    elif language in ("sh", "bash"):
                        code, out, err = run(["bash", "-e", "-c", body], env, work)
                        if code != 0:
                            problems.append(f"exit {code}: {err.strip()[-500:]}")
                        elif expected is not None and not matches(expected, out):
                            problems.append(f"printed:\n{out}\nexpected:\n{expected}")
                    elif language == "python":
                        if not args.python:
                            print(f"{where}: skipped: no Python package built")
                            skipped += 1
                            continue
                        code, out, err = run([args.python, "-"], env, work, stdin=body)
                        if code != 0:
                            problems.append(f"exit {code}: {err.strip()[-500:]}")
                        elif expected is not None and not matches(expected, out):
                            problems.append(f"printed:\n{out}\nexpected:\n{expected}")
                    else:
                        steps = console_steps(body)
                        if not steps:
                            problems.append("a console block without a '$ ' command line")
                        for command, want in steps:
                            code, out, err = run(["bash", "-c", command], env, work)
                            if code != 0:
                                problems.append(f"$ {command}: exit {code}: {err.strip()[-500:]}")
                                break
                            if not matches(want, out):
                                problems.append(f"$ {command}: printed:\n{out}\nexpected:\n{want}")
                                break
                except subprocess.TimeoutExpired:
                    problems.append(f"took longer than {TIMEOUT} s: keep examples small, or mark "
                                    "the block <!-- not run: REASON -->")
                if problems:
                    failed += 1
                    print(f"{where}: FAILED: " + "\n  ".join(problems))
                else:
                    passed += 1
                    print(f"{where}: {'parsed' if language in PARSE else 'ran'}")
    print(f"{passed} passed, {failed} failed, {skipped} skipped")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
