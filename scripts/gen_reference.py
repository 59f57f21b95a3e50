#!/usr/bin/python3
"""Writes the generated reference pages of docs/reference/ from a built trajbench.

  cli.md         every command's own --help, as the program prints it
  problems.md    `trajbench list problems --json`: every problem and its options
  algorithms.md  `trajbench list algorithms --json`: every algorithm and its options
  spec.md        `trajbench list spec-fields --json`: the spec file's and the suite file's fields

The program owns the content (its help texts, its registries, the spec parser's table); this
script only lays it out as Markdown, so a page cannot say what the program does not.

usage: gen_reference.py --trajbench BIN --out DIR      write the four pages into DIR
       gen_reference.py --trajbench BIN --check DIR    exit 1, naming each page of DIR that
                                                       differs from what BIN gives now

Standard library only (runs with Debian's /usr/bin/python3 and nothing installed).
"""

import argparse
import difflib
import json
import os
import re
import subprocess
import sys

PAGES = ("cli.md", "problems.md", "algorithms.md", "spec.md")
REFRESH = "make reference-docs"


class Trajbench:
    """Runs the program as a user would, with argv[0] "trajbench" (the name its usage lines
    print) and without the plugins of TRAJBENCH_PLUGINS, so that the pages show the built-ins."""

    def __init__(self, path):
        self.path = os.path.abspath(path)
        self.env = {k: v for k, v in os.environ.items() if k != "TRAJBENCH_PLUGINS"}
        self.env["LC_ALL"] = "C"

    def run(self, *args):
        result = subprocess.run(["trajbench", *args], executable=self.path, env=self.env,
                                stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
        if result.returncode != 0:
            sys.exit(f"gen_reference: trajbench {' '.join(args)} exited {result.returncode}:\n"
                     f"{result.stderr}")
        return result.stdout

    def json(self, *args):
        return json.loads(self.run(*args))


def generated_note(source):
    return (f"> Generated from the built program ({source}) by `{REFRESH}`"
            " (scripts/gen_reference.py); do not edit this page by hand.")


def prose(text):
    """The program's words as Markdown text: `<label>` is no HTML tag, `*` no emphasis."""
    return str(text).replace("&", "&amp;").replace("<", "&lt;").replace("*", "\\*")


def cell(text):
    """A Markdown table cell: one line, `|` escaped."""
    return prose(text).replace("\n", " ").replace("|", "\\|")


def code(text):
    """JSON text in backticks, for a table cell."""
    return "`" + text.replace("|", "\\|") + "`"


def value(text):
    """A spec field's default: JSON in backticks, prose ("required", "the name") as it is."""
    try:
        json.loads(text)
    except ValueError:
        return cell(text)
    return code(text)


def slug(heading):
    """The anchor Python-Markdown's toc extension (mkdocs) gives a heading."""
    text = re.sub(r"[^\w\s-]", "", heading).strip().lower()
    return re.sub(r"[-\s]+", "-", text)


def subcommands(help_text):
    """The names listed under "Subcommands:" in a CLI11 help text."""
    names, inside = [], False
    for line in help_text.splitlines():
        if line.startswith("Subcommands:"):
            inside = True
        elif inside and line.startswith("  ") and line.strip():
            names.append(line.split()[0])
        elif inside and line.strip() and not line.startswith(" "):
            inside = False
    return names


def cli_page(trajbench):
    sections = []

    def visit(path):
        text = trajbench.run(*path, "--help")
        sections.append((path, text))
        for name in subcommands(text):
            visit(path + [name])

    visit([])
    out = ["# Command line", "",
           generated_note("`trajbench --help`, `trajbench COMMAND --help`"), "",
           "Every command and its options, as `--help` prints them.", ""]
    out.append("| command | what it does |")
    out.append("| --- | --- |")
    for path, text in sections:
        title = " ".join(["trajbench", *path])
        first = text.splitlines()[0] if path else "the main options, and the list of commands"
        out.append(f"| [{title}](#{slug(title)}) | {cell(first)} |")
    out.append("")
    for path, text in sections:
        title = " ".join(["trajbench", *path])
        out += [f"## {title}", "", "```text", text.rstrip("\n"), "```", ""]
    return "\n".join(out)


def catalogue_page(trajbench, kind):
    entries = trajbench.json("list", kind, "--json")
    singular = kind[:-1]
    out = [f"# {kind.capitalize()}", "",
           generated_note(f"`trajbench list {kind} --json`"), "",
           f"Every registered {singular} with its options. A spec sets them under "
           f"`\"options\"` ([spec file](spec.md)), the command line as `name:key=value,...`; "
           "an option not given keeps its default, and a value that breaks the rule is refused "
           "before anything runs.", ""]
    out.append(f"| {singular} | what it is | options |")
    out.append("| --- | --- | --- |")
    for entry in entries:
        out.append(f"| [{entry['name']}](#{slug(entry['name'])}) | {cell(entry['description'])} | "
                   f"{len(entry['options'])} |")
    out.append("")
    for entry in entries:
        out += [f"## {entry['name']}", "", prose(entry["description"]), ""]
        if not entry["options"]:
            out += ["No options.", ""]
            continue
        out.append("| option | type | default | rule | meaning |")
        out.append("| --- | --- | --- | --- | --- |")
        for option in entry["options"]:
            out.append(f"| `{option['name']}` | {option['type']} | {code(json.dumps(option['default']))} | "
                       f"{cell(option['rule'])} | {cell(option['description'])} |")
        out.append("")
    return "\n".join(out)


def spec_page(trajbench):
    fields = trajbench.json("list", "spec-fields", "--json")
    out = ["# Spec file", "",
           generated_note("`trajbench list spec-fields --json`"), "",
           "The fields of an experiment spec (the JSON file `trajbench run SPEC` reads) and of a "
           "suite file (`trajbench run --suite FILE`), object by object, as the parser accepts "
           "them: any other field is refused with the list of valid ones. A field not given "
           "takes its default; \"required\" means it must be given.", ""]

    def objects(title, items):
        out.extend([f"## {title}", ""])
        for item in items:
            meaning = item["meaning"][0].upper() + item["meaning"][1:] + "."
            out.extend([f"### {prose(item['path'])}", "", prose(meaning), ""])
            out.append("| field | type | default | rule | meaning |")
            out.append("| --- | --- | --- | --- | --- |")
            for field in item["fields"]:
                out.append(f"| `{field['name']}` | {field['type']} | {value(field['default'])} | "
                           f"{cell(field['rule'])} | {cell(field['meaning'])} |")
            out.append("")

    objects("Spec file", fields["spec"])
    objects("Suite file", fields["suite"])
    return "\n".join(out)


def generate(trajbench):
    pages = {
        "cli.md": cli_page(trajbench),
        "problems.md": catalogue_page(trajbench, "problems"),
        "algorithms.md": catalogue_page(trajbench, "algorithms"),
        "spec.md": spec_page(trajbench),
    }
    return {name: text.rstrip("\n") + "\n" for name, text in pages.items()}


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--trajbench", required=True, help="the built trajbench program")
    where = parser.add_mutually_exclusive_group(required=True)
    where.add_argument("--out", help="folder to write the pages into")
    where.add_argument("--check", help="folder of committed pages to compare with")
    args = parser.parse_args()
    if not os.access(args.trajbench, os.X_OK):
        sys.exit(f"gen_reference: --trajbench {args.trajbench}: not an executable program "
                 "(build it first: make build)")
    pages = generate(Trajbench(args.trajbench))
    if args.out:
        os.makedirs(args.out, exist_ok=True)
        for name, text in pages.items():
            with open(os.path.join(args.out, name), "w", encoding="utf-8") as f:
                f.write(text)
        print(f"wrote {', '.join(os.path.join(args.out, name) for name in PAGES)}")
        return 0
    stale = []
    for name, text in pages.items():
        path = os.path.join(args.check, name)
        try:
            with open(path, encoding="utf-8") as f:
                committed = f.read()
        except FileNotFoundError:
            committed = None
        if committed == text:
            continue
        stale.append(path)
        if committed is None:
            print(f"{path}: missing")
            continue
        diff = list(difflib.unified_diff(committed.splitlines(), text.splitlines(),
                                         f"{path} (committed)", f"{path} (from the program)",
                                         lineterm="", n=1))
        print(f"{path}: stale; the first differences:")
        print("\n".join(diff[:40]))
        if len(diff) > 40:
            print(f"... ({len(diff) - 40} more diff lines)")
    if stale:
        print(f"\n{len(stale)} stale reference page(s): {', '.join(stale)}\n"
              f"refresh them with: {REFRESH}  (then commit docs/reference/)")
        return 1
    print(f"{len(pages)} reference pages in {args.check} are current")
    return 0


if __name__ == "__main__":
    sys.exit(main())
