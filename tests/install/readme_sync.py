"""The guide's "Adding an algorithm" shows the files of examples/my-algorithm verbatim: fail, naming
the file, when one of them was edited and the page was not (or the other way round).
usage: readme_sync.py docs/adding-an-algorithm.md examples/my-algorithm"""
import pathlib
import sys

readme = pathlib.Path(sys.argv[1]).read_text()
example = pathlib.Path(sys.argv[2])
stale = [f.name for f in sorted(example.iterdir())
         if f.is_file() and f.read_text().rstrip("\n") + "\n```" not in readme]
for name in stale:
    print(f"{sys.argv[1]} does not show {example / name} as it is: copy the file into its block")
print(f"readme_sync: {len(stale)} stale of {len(list(example.iterdir()))}")
sys.exit(1 if stale else 0)
