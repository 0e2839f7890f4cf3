#!/usr/bin/env python3
"""Offline link check over a built site or book: every relative link (href, src) in every HTML
file must point to a file that exists, and a link with a #fragment to an element with that id
in the page it names. External links (with a scheme, or //host) are not followed.

Usage: python3 scripts/check_links.py DIR [DIR...]   (exit status 1 on a broken link)
       python3 scripts/check_links.py --self-test
"""
import html.parser
import os
import sys
import tempfile
import urllib.parse

# mdBook's 404 page resolves its links against the site's root (`<base href="/">`), which a
# site served from a sub-path does not have; it is reached only for a page that does not exist.
SKIP = {"404.html"}


class Page(html.parser.HTMLParser):
    def __init__(self):
        super().__init__(convert_charrefs=True)
        self.links = []  # (line, url)
        self.ids = set()
        self.base = None

    def handle_starttag(self, tag, attrs):
        a = dict(attrs)
        for key in ("id", "name"):
            if a.get(key):
                self.ids.add(a[key])
        if tag == "base" and a.get("href"):
            self.base = a["href"]
        for key in ("href", "src"):
            url = a.get(key)
            if url is not None and tag in ("a", "link", "img", "script", "iframe", "source"):
                self.links.append((self.getpos()[0], url))


def parse(path, cache):
    if path not in cache:
        page = Page()
        with open(path, encoding="utf-8", errors="replace") as f:
            page.feed(f.read())
        cache[path] = page
    return cache[path]


def external(url):
    parts = urllib.parse.urlsplit(url)
    return bool(parts.scheme) or url.startswith("//")


def check(root):
    """The broken links under root, as 'file:line: url: why' strings."""
    broken, cache = [], {}
    for folder, _, files in os.walk(root):
        for name in sorted(files):
            if not name.endswith(".html") or name in SKIP:
                continue
            path = os.path.join(folder, name)
            page = parse(path, cache)
            for line, url in page.links:
                if not url or external(url):
                    continue
                parts = urllib.parse.urlsplit(url)
                target = path
                if parts.path:
                    rel = urllib.parse.unquote(parts.path)
                    if rel.startswith("/"):
                        broken.append(f"{path}:{line}: {url}: an absolute path (the site may be served from a sub-path)")
                        continue
                    target = os.path.normpath(os.path.join(folder, rel))
                    if os.path.isdir(target):
                        target = os.path.join(target, "index.html")
                    if not os.path.isfile(target):
                        broken.append(f"{path}:{line}: {url}: no such file")
                        continue
                if parts.fragment and target.endswith(".html"):
                    fragment = urllib.parse.unquote(parts.fragment)
                    if fragment not in parse(target, cache).ids:
                        broken.append(f"{path}:{line}: {url}: no element with id `{fragment}` in {target}")
    return broken


def self_test():
    with tempfile.TemporaryDirectory() as d:
        os.makedirs(os.path.join(d, "guide"))
        with open(os.path.join(d, "index.html"), "w") as f:
            f.write('<a href="guide/">ok</a><a href="guide/a.html#here">ok</a>'
                    '<a href="https://example.com/x">external</a><a href="#top">self</a><p id="top">'
                    '<a href="guide/a.html#nowhere">bad fragment</a>\n<img src="missing.png">')
        with open(os.path.join(d, "guide", "index.html"), "w") as f:
            f.write('<a href="../index.html">up</a><a href="/abs.html">absolute</a>')
        with open(os.path.join(d, "guide", "a.html"), "w") as f:
            f.write('<h2 id="here">here</h2>')
        broken = check(d)
        assert len(broken) == 3, broken
        assert any("nowhere" in b for b in broken), broken
        assert any("missing.png" in b and ":2:" in b for b in broken), broken
        assert any("/abs.html" in b for b in broken), broken
    print("check_links: self-test passed (3 broken links of 8 found)")


def main(argv):
    if argv == ["--self-test"]:
        self_test()
        return 0
    if not argv:
        print(__doc__, file=sys.stderr)
        return 2
    broken = []
    for root in argv:
        if not os.path.isdir(root):
            print(f"check_links: {root} is not a folder (build it first)", file=sys.stderr)
            return 2
        broken += check(root)
    for b in broken:
        print(b, file=sys.stderr)
    if broken:
        print(f"check_links: {len(broken)} broken link(s)", file=sys.stderr)
        return 1
    print(f"check_links: no broken link in {', '.join(argv)}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
