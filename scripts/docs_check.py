#!/usr/bin/python3
"""Checks the built guide (make docs) as a reader's browser sees it: every page of SITE is
opened in headless Chromium, and the check fails when a page does not load, or when an image,
a stylesheet, a script or an internal link of the rendered page (its DOM after load) does not
resolve: a missing file, an image that is not an image, or a #fragment that names no element of
its target page. External links (http:, https:, mailto:) are not followed: the site must work
offline. Standard library only.

usage: docs_check.py SITE [--chromium PATH] [--screenshots DIR]
exit: 0 all pages good; 1 a page or a reference is broken (each is named); 2 bad usage, no
chromium, or no page in SITE."""
import argparse
import html
import json
import pathlib
import re
import shutil
import subprocess
import sys
import tempfile
import urllib.parse


def image_ok(path):
    head = path.read_bytes()[:512]
    return (head.startswith(b"\x89PNG\r\n\x1a\n") or head.startswith(b"\xff\xd8")
            or head.startswith(b"GIF8") or b"<svg" in head or head.startswith(b"RIFF"))


HARNESS = """<!doctype html><html><head><meta charset="utf-8"></head><body><pre id="out"></pre>
<script>
const pages = %s;
function inspect(url) {
  return new Promise(resolve => {
    const frame = document.createElement("iframe");
    frame.width = 1200; frame.height = 900;
    const timer = setTimeout(() => resolve({url, error: "did not finish loading in 30 s"}), 30000);
    frame.onload = async () => {
      let doc;
      try { doc = frame.contentDocument; } catch (e) { doc = null; }
      if (!doc || !doc.body) { clearTimeout(timer); resolve({url, error: "no document"}); return; }
      const images = Array.from(doc.images);
      await Promise.all(images.map(i => i.complete ? null : new Promise(r => { i.onload = i.onerror = r; })));
      const refs = [];
      for (const e of doc.querySelectorAll("a[href], link[href]")) refs.push([e.tagName.toLowerCase(), e.getAttribute("href"), e.href]);
      for (const e of doc.querySelectorAll("script[src], img[src], source[src], iframe[src]")) refs.push([e.tagName.toLowerCase(), e.getAttribute("src"), e.src]);
      const broken = images.filter(i => !(i.complete && i.naturalWidth > 0)).map(i => i.getAttribute("src"));
      const ids = Array.from(doc.querySelectorAll("[id], a[name]")).map(e => e.id || e.getAttribute("name"));
      clearTimeout(timer);
      resolve({url, title: doc.title, refs, broken, ids});
    };
    frame.src = url;
    document.body.appendChild(frame);
  });
}
(async () => {
  const results = [];
  for (const url of pages) results.push(await inspect(url));
  document.getElementById("out").textContent = "RESULTS" + JSON.stringify(results) + "END";
})();
</script></body></html>"""


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("site", type=pathlib.Path)
    parser.add_argument("--chromium", default=shutil.which("chromium") or "chromium")
    parser.add_argument("--screenshots", type=pathlib.Path,
                        help="also write a PNG of each page into this folder (one chromium each)")
    args = parser.parse_args()
    site = args.site.resolve()
    pages = sorted(p for p in site.rglob("*.html"))
    if not pages:
        print(f"docs-check: no page in {site}: run make docs first", file=sys.stderr)
        return 2
    if not shutil.which(args.chromium):
        print(f"docs-check: {args.chromium} not found (Debian's chromium; scripts/setup.sh)",
              file=sys.stderr)
        return 2

    problems = []
    with tempfile.TemporaryDirectory() as scratch:
        scratch = pathlib.Path(scratch)
        # One browser opens every page in turn, in a frame of a page of its own; reading the
        # frames' documents from file: URLs needs the same-origin rule off, in this browser only.
        harness = scratch / "harness.html"
        harness.write_text(HARNESS % json.dumps([p.as_uri() for p in pages]))
        base = [args.chromium, "--headless", "--no-sandbox", "--disable-gpu", "--no-first-run",
                "--disable-extensions", "--disable-background-networking",
                "--disable-web-security", "--allow-file-access-from-files",
                f"--user-data-dir={scratch / 'profile'}"]
        run = subprocess.run(base + ["--virtual-time-budget=600000", "--dump-dom",
                                     harness.as_uri()],
                             capture_output=True, text=True, timeout=900)
        out = re.search(r'<pre id="out">(.*?)</pre>', run.stdout, re.S)
        if not out or not out.group(1).startswith("RESULTS"):
            print(f"docs-check: chromium did not report (exit {run.returncode}): "
                  f"{run.stderr.strip()[-500:]}", file=sys.stderr)
            return 1
        results = json.loads(html.unescape(out.group(1))[len("RESULTS"):-len("END")])
        if args.screenshots:
            args.screenshots.mkdir(parents=True, exist_ok=True)
            for path in pages:
                shot = args.screenshots / (str(path.relative_to(site)).replace("/", "_") + ".png")
                subprocess.run(base + ["--window-size=1280,1600", f"--screenshot={shot}",
                                       path.as_uri()], capture_output=True, timeout=120)

    ids_of = {pathlib.Path(urllib.parse.unquote(urllib.parse.urlsplit(r["url"]).path)):
              set(r.get("ids", [])) for r in results}
    for result in results:
        path = pathlib.Path(urllib.parse.unquote(urllib.parse.urlsplit(result["url"]).path))
        name = path.relative_to(site)
        if "error" in result:
            problems.append(f"{name}: {result['error']}")
            continue
        for src in result["broken"]:
            problems.append(f"{name}: <img src={src!r}>: the image does not load")
        for tag, written, resolved in result["refs"]:
            target = urllib.parse.urlsplit(resolved)
            if target.scheme in ("http", "https", "mailto", "data", "javascript"):
                continue
            if target.scheme != "file":
                problems.append(f"{name}: <{tag}> {written!r}: unknown scheme")
                continue
            file = pathlib.Path(urllib.parse.unquote(target.path))
            if site not in file.parents and file != site:
                # Root-relative links (the 404 page's, for a web server) resolve at the site's root.
                file = site / file.relative_to(file.anchor)
            if file.is_dir():
                file = file / "index.html"
            if not file.is_file():
                problems.append(f"{name}: <{tag}> {written!r}: no such file {file}")
                continue
            if tag == "img" and not image_ok(file):
                problems.append(f"{name}: <img src={written!r}>: {file} is not an image")
            if target.fragment and file.suffix == ".html":
                fragment = urllib.parse.unquote(target.fragment)
                if fragment not in ids_of.get(file, set()):
                    problems.append(f"{name}: <{tag}> {written!r}: no element with id "
                                    f"{fragment!r} in {file.relative_to(site)}")
    problems = list(dict.fromkeys(problems))  # a link in the menu and the text: said once
    for problem in problems:
        print(f"docs-check: {problem}")
    print(f"docs-check: {len(results)} pages, {len(problems)} problems")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
