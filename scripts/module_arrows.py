#!/usr/bin/env python3
"""Every arrow between QMS's modules points one way: no import circles.

Reads the `use` declarations and the inline paths (`crate::a::b`, `super::c`) of every file
under src/ (the library, whose root is src/lib.rs, and the `qms` binary, src/main.rs and
src/cli/), resolves each to the module it names, and checks two graphs for cycles:

1. the top-level modules of each crate (`plant`, `disturbance`, `app`, `web`, ...): an edge
   a -> b when a file under `a` names something under `b`;
2. the files of each folder (`disturbance/config.rs`, `disturbance/spring.rs`, ...): an edge
   between two children of the same folder when one names the other.

A folder's `mod.rs` is the folder's face: it declares its children and re-exports their items,
and the children may use what it defines, so edges between a folder and its own children are
not counted. Unit tests (`#[cfg(test)] mod tests { ... }`) are left out: a test may use
anything. Prints each arrow that closes a circle and exits 1 if there is any; 0 otherwise.

Usage: python3 scripts/module_arrows.py [SRC_DIR]
       python3 scripts/module_arrows.py --self-test   (the check on small trees it must judge)
"""

import re
import sys
from pathlib import Path


def strip_comments_and_strings(text):
    """Remove comments and the insides of string literals (so paths in them do not count)."""
    out = []
    i, n = 0, len(text)
    while i < n:
        c = text[i]
        if text.startswith("//", i):
            j = text.find("\n", i)
            i = n if j < 0 else j
        elif text.startswith("/*", i):
            j = text.find("*/", i + 2)
            i = n if j < 0 else j + 2
        elif c == "r" and re.match(r'r#*"', text[i:]) and (i == 0 or not text[i - 1].isalnum()):
            hashes = re.match(r"r(#*)\"", text[i:]).group(1)
            end = '"' + hashes
            j = text.find(end, i + 2 + len(hashes))
            out.append('""')
            i = n if j < 0 else j + len(end)
        elif c == '"':
            j = i + 1
            while j < n and text[j] != '"':
                j += 2 if text[j] == "\\" else 1
            out.append('""')
            i = j + 1
        elif c == "'" and re.match(r"'(\\.|[^\\'])'", text[i:]):
            i += len(re.match(r"'(\\.|[^\\'])'", text[i:]).group(0))
        else:
            out.append(c)
            i += 1
    return "".join(out)


def strip_test_modules(text):
    """Cut `#[cfg(test)] mod NAME { ... }` blocks (brace matched)."""
    while True:
        m = re.search(r"#\[cfg\(test\)\]\s*(pub\s+)?mod\s+\w+\s*\{", text)
        if not m:
            return text
        depth, j = 1, m.end()
        while j < len(text) and depth:
            depth += {"{": 1, "}": -1}.get(text[j], 0)
            j += 1
        text = text[: m.start()] + text[j:]


def expand_use(tree):
    """`a::{b, c::{d, e}}` -> ['a::b', 'a::c::d', 'a::c::e']."""
    tree = re.sub(r"\s+", "", tree)
    brace = tree.find("{")
    if brace < 0:
        return [re.sub(r"::\*$", "", re.sub(r"as\w+$", "", tree))] if tree else []
    prefix, inner = tree[:brace], tree[brace + 1 : tree.rfind("}")]
    parts, depth, cur = [], 0, ""
    for ch in inner:
        if ch == "," and depth == 0:
            parts.append(cur)
            cur = ""
            continue
        depth += {"{": 1, "}": -1}.get(ch, 0)
        cur += ch
    parts.append(cur)
    paths = []
    for p in parts:
        if p in ("", "self"):
            if p == "self":
                paths.append(prefix.rstrip(":"))
            continue
        paths.extend(prefix + q for q in expand_use(p))
    return paths


def module_of(path, src):
    rel = path.relative_to(src).with_suffix("")
    parts = list(rel.parts)
    if parts in (["lib"], ["main"]):
        return ()
    if parts[-1] == "mod":
        parts = parts[:-1]
    return tuple(parts)


def crate_of(path, src):
    rel = path.relative_to(src)
    return "bin" if rel.parts[0] in ("main.rs", "cli") else "lib"


def resolve(segments, here, is_mod_file, modules):
    """The module a path names: its longest prefix that is a module."""
    head, rest = segments[0], segments[1:]
    if head == "crate":
        base = ()
    elif head == "self":
        base = here
    elif head == "super":
        base = here[:-1]
        while rest and rest[0] == "super":
            base, rest = base[:-1], rest[1:]
    else:
        return None
    target = base
    for seg in rest:
        if target + (seg,) in modules:
            target = target + (seg,)
        else:
            break
    return target


def find_cycles(edges):
    """Strongly connected components with more than one node (Tarjan)."""
    index, low, stack, on, sccs = {}, {}, [], set(), []
    counter = [0]
    nodes = set(edges) | {b for bs in edges.values() for b in bs}

    def visit(v):
        index[v] = low[v] = counter[0]
        counter[0] += 1
        stack.append(v)
        on.add(v)
        for w in sorted(edges.get(v, ())):
            if w not in index:
                visit(w)
                low[v] = min(low[v], low[w])
            elif w in on:
                low[v] = min(low[v], index[w])
        if low[v] == index[v]:
            comp = []
            while True:
                w = stack.pop()
                on.discard(w)
                comp.append(w)
                if w == v:
                    break
            if len(comp) > 1:
                sccs.append(sorted(comp))

    sys.setrecursionlimit(10000)
    for v in sorted(nodes):
        if v not in index:
            visit(v)
    return sccs


def self_test():
    """The check on small made-up trees: each circle found, and nothing where there is none."""
    import contextlib
    import io
    import tempfile

    cases = [
        ("top-level modules", {"lib.rs": "mod a; mod b;", "a.rs": "use crate::b::B;",
                               "b.rs": "fn f() { crate::a::g(); }"}, 1),
        ("grouped use", {"lib.rs": "", "a.rs": "use crate::{b::{B, C}, c};",
                         "b.rs": "use crate::a::A;", "c.rs": ""}, 1),
        ("files of a folder", {"lib.rs": "", "d/mod.rs": "mod x; mod y; pub use x::X;",
                               "d/x.rs": "use super::y::Y;", "d/y.rs": "use super::x::X;"}, 1),
        ("a folder and its face", {"lib.rs": "", "d/mod.rs": "mod x; pub use x::X; pub struct H;",
                                   "d/x.rs": "use super::H;"}, 0),
        ("comments, strings and tests", {"lib.rs": "", "a.rs": "// crate::b\nconst S: &str = \"crate::b\";\n#[cfg(test)]\nmod tests { use crate::b::B; }",
                                         "b.rs": "use crate::a::A;"}, 0),
        ("one way", {"lib.rs": "", "a.rs": "use crate::b::B;", "b.rs": "use crate::c::C;",
                     "c.rs": ""}, 0),
    ]
    failed = 0
    for name, tree, want in cases:
        with tempfile.TemporaryDirectory() as tmp:
            for rel, text in tree.items():
                path = Path(tmp) / rel
                path.parent.mkdir(parents=True, exist_ok=True)
                path.write_text(text)
            with contextlib.redirect_stdout(io.StringIO()):
                got = check(Path(tmp))
        if got != want:
            failed += 1
            print(f"self-test `{name}`: exit {got}, expected {want}")
    print(f"{len(cases) - failed} passed, {failed} failed")
    return 1 if failed else 0


def main():
    if sys.argv[1:] == ["--self-test"]:
        return self_test()
    return check(Path(sys.argv[1] if len(sys.argv) > 1 else "src"))


def check(src):
    files = sorted(src.rglob("*.rs"))
    modules = {"lib": set(), "bin": set()}
    for f in files:
        modules[crate_of(f, src)].add(module_of(f, src))
    # every arrow: (crate, from module, to module, file, path as written)
    arrows = []
    path_re = re.compile(r"\b(crate|super|self)((?:\s*::\s*\w+)+)")
    use_re = re.compile(r"\buse\s+((?:crate|super|self)\b[^;]*);")
    for f in files:
        crate = crate_of(f, src)
        here = module_of(f, src)
        text = strip_test_modules(strip_comments_and_strings(f.read_text()))
        found = []
        for m in use_re.finditer(text):
            found.extend(expand_use(m.group(1)))
        text_without_uses = use_re.sub("", text)
        for m in path_re.finditer(text_without_uses):
            found.append(m.group(1) + re.sub(r"\s+", "", m.group(2)))
        for p in found:
            segs = [s for s in p.split("::") if s]
            target = resolve(segs, here, f.name == "mod.rs", modules[crate])
            if target is not None and target != here:
                arrows.append((crate, here, target, f, p))
    problems = 0
    for crate in ("lib", "bin"):
        # 1. top-level modules
        top = {}
        for c, a, b, f, p in arrows:
            if c == crate and a and b and a[0] != b[0]:
                top.setdefault(a[0], set()).add(b[0])
        for comp in find_cycles(top):
            problems += 1
            print(f"{crate}: the modules {', '.join(comp)} import each other:")
            for c, a, b, f, p in arrows:
                if c == crate and a and b and a[0] in comp and b[0] in comp and a[0] != b[0]:
                    print(f"  {f}: {p}  ({a[0]} -> {b[0]})")
        # 2. siblings within each folder
        folders = {m[:-1] for m in modules[crate] if len(m) > 1}
        for folder in sorted(folders):
            k = len(folder)
            sib = {}
            for c, a, b, f, p in arrows:
                if (c == crate and len(a) > k and len(b) > k and a[:k] == folder
                        and b[:k] == folder and a[k] != b[k]):
                    sib.setdefault(a[k], set()).add(b[k])
            for comp in find_cycles(sib):
                problems += 1
                name = "::".join(folder)
                print(f"{crate}: in {name}, the files {', '.join(comp)} import each other:")
                for c, a, b, f, p in arrows:
                    if (c == crate and len(a) > k and len(b) > k and a[:k] == folder
                            and b[:k] == folder and a[k] in comp and b[k] in comp
                            and a[k] != b[k]):
                        print(f"  {f}: {p}  ({a[k]} -> {b[k]})")
    n_lib = len({(a[0], b[0]) for c, a, b, f, p in arrows if c == "lib" and a and b and a[0] != b[0]})
    if problems:
        print(f"{problems} import circle(s)")
        return 1
    print(f"no import circles: {len(files)} files, {n_lib} arrows between the library's "
          f"top-level modules, every folder's files in one direction")
    return 0


if __name__ == "__main__":
    sys.exit(main())
