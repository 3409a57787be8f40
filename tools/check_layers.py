#!/usr/bin/env python3
"""Checks every #include of the tree against the module table (cmake/modules.txt).

A row "name folder links..." owns the files under its folder (the longest folder
that contains a file decides). Code of a row may include:
  - "arches/x.h": the public header of a library module (src/<m>/include/arches/x.h)
    that the row reaches through "links" (itself included, transitively);
  - a private header of a library module (a header beside src/<m>'s sources): from
    src/<m> itself and from its tests (tests/<m>) only;
  - a file of its own folder, or a helper of a test or program folder it reaches
    (tests/<m>/ for every module m it reaches; bench/ for the tools).
Anything else is a violation: an upward include (a module above, or beside), a
private header of another module, a path that climbs with "..". Includes that
resolve to no file of the tree (system and third-party headers) are not checked.

An include marked "// layering probe" must be a violation (tests/layering/probe.cpp
includes one on purpose, to prove this check and the build both refuse it).

Usage: tools/check_layers.py [--root DIR] [--verbose]. Exit status 1 on any
violation, each printed as "file:line: #include "x": rule". Python 3 standard
library only.
"""
import argparse
import os
import re
import sys

SOURCE_SUFFIXES = (".cpp", ".h", ".hpp", ".cc")
SCANNED = ("src", "apps", "bench", "tools", "tests", "examples")
INCLUDE = re.compile(r'^\s*#\s*include\s*([<"])([^>"]+)[>"](.*)$')
PROBE_MARK = "layering probe"


def read_table(path):
    """Rows in file order: name -> (folder, [links])."""
    rows = {}
    with open(path, encoding="utf-8") as f:
        for number, line in enumerate(f, 1):
            line = line.split("#", 1)[0].strip()
            if not line:
                continue
            fields = line.split()
            if len(fields) < 2:
                sys.exit("%s:%d: a row needs a name and a folder" % (path, number))
            name, folder, links = fields[0], fields[1].rstrip("/"), fields[2:]
            if name in rows:
                sys.exit("%s:%d: row %s given twice" % (path, number, name))
            rows[name] = (folder, links)
    for name, (_, links) in rows.items():
        for link in links:
            if link not in rows:
                sys.exit("%s: %s links %s, which has no row" % (path, name, link))
    return rows


def reach_of(rows):
    """name -> every row it reaches (itself first), or exit on a cycle."""
    reach = {}

    def visit(name, path):
        if name in path:
            sys.exit("cmake/modules.txt: the links form a cycle: %s" % " -> ".join(path + [name]))
        if name in reach:
            return reach[name]
        out = [name]
        for link in rows[name][1]:
            for r in visit(link, path + [name]):
                if r not in out:
                    out.append(r)
        reach[name] = out
        return out

    for name in rows:
        visit(name, [])
    return reach


class Tree:
    def __init__(self, root, rows):
        self.root = root
        self.rows = rows
        self.libraries = [n for n, (folder, _) in rows.items() if folder == "src/" + n]
        self.public = {}   # "arches/x.h" -> module
        self.private = {}  # path relative to src/<m> -> module
        for m in self.libraries:
            base = os.path.join(root, "src", m)
            include_root = os.path.join(base, "include")
            for dirpath, _, files in os.walk(base):
                for f in files:
                    if not f.endswith(SOURCE_SUFFIXES) or f.endswith((".cpp", ".cc")):
                        continue
                    full = os.path.join(dirpath, f)
                    if full.startswith(include_root + os.sep):
                        self.public[os.path.relpath(full, include_root).replace(os.sep, "/")] = m
                    else:
                        self.private[os.path.relpath(full, base).replace(os.sep, "/")] = m

    def row_of(self, rel):
        """The row whose folder is the longest prefix of `rel`, or None."""
        best = None
        for name, (folder, _) in self.rows.items():
            if rel == folder or rel.startswith(folder + "/"):
                if best is None or len(folder) > len(self.rows[best][0]):
                    best = name
        return best

    def files(self):
        for top in SCANNED:
            for dirpath, dirnames, files in os.walk(os.path.join(self.root, top)):
                dirnames[:] = sorted(d for d in dirnames if not d.startswith(".") and d != "__pycache__")
                for f in sorted(files):
                    if f.endswith(SOURCE_SUFFIXES):
                        yield os.path.relpath(os.path.join(dirpath, f), self.root).replace(os.sep, "/")


def module_name(row):
    """The module a row stands for: tests/engine -> engine."""
    return row.split("/", 1)[1] if row.startswith("tests/") else row


def check_include(tree, reach, rel, row, path):
    """None if allowed, else (why, owner) for the violation; 'external' if not in the tree."""
    allowed = reach[row]
    allowed_modules = {module_name(r) for r in allowed}
    if ".." in path.split("/"):
        return "a relative path that climbs out of its folder", None
    local = os.path.normpath(os.path.join(os.path.dirname(rel), path)).replace(os.sep, "/")
    if os.path.isfile(os.path.join(tree.root, local)):
        owner = tree.row_of(local)
        if owner == row:
            return None
        if owner and tree.rows[owner][0].startswith(("tests/", "bench")) and owner in allowed:
            return None
        return "%s's file, not %s's" % (owner, row), owner
    if path.startswith("arches/") and path in tree.public:
        owner = tree.public[path]
        if owner in allowed:
            return None
        return "%s may not include %s (a header of %s; %s reaches %s)" % (
            row, owner, owner, row, ", ".join(allowed[1:]) or "nothing"), owner
    hits = []
    for m, (folder, _) in tree.rows.items():
        if os.path.isfile(os.path.join(tree.root, folder, path)):
            hits.append(m)
    if path in tree.private:
        m = tree.private[path]
        if row in (m, "tests/" + m):
            return None
        return "a private header of %s (only src/%s and tests/%s may include it)" % (m, m, m), m
    for m in hits:
        folder = tree.rows[m][0]
        if folder.startswith("tests/") and (m in allowed or module_name(m) in allowed_modules):
            return None
        if not folder.startswith(("src/", "tests/")) and m in allowed:
            return None
    if hits:
        return "a helper of %s, which %s does not reach" % (hits[0], row), hits[0]
    return "external"


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--root", default=os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
    parser.add_argument("--verbose", action="store_true")
    args = parser.parse_args()
    root = os.path.abspath(args.root)
    rows = read_table(os.path.join(root, "cmake", "modules.txt"))
    reach = reach_of(rows)
    tree = Tree(root, rows)
    problems, checked, probes, files = [], 0, 0, 0
    for rel in tree.files():
        row = tree.row_of(rel)
        files += 1
        if row is None:
            problems.append("%s: not in any folder of cmake/modules.txt" % rel)
            continue
        with open(os.path.join(root, rel), encoding="utf-8", errors="replace") as f:
            for number, line in enumerate(f, 1):
                m = INCLUDE.match(line)
                if not m:
                    continue
                _, path, rest = m.groups()
                verdict = check_include(tree, reach, rel, row, path)
                if verdict == "external":
                    continue
                checked += 1
                probe = PROBE_MARK in rest
                where = '%s:%d: #include "%s"' % (rel, number, path)
                if probe:
                    probes += 1
                    if verdict is None:
                        problems.append("%s: marked as a layering probe, but the table allows it" % where)
                    elif args.verbose:
                        print("%s: refused as it should be (%s)" % (where, verdict[0]))
                elif verdict is not None:
                    problems.append("%s: %s (cmake/modules.txt)" % (where, verdict[0]))
    for p in problems:
        print(p)
    print("check_layers: %d files, %d includes of the tree checked against %d rows, %d probe(s) refused, %d "
          "violation(s)" % (files, checked, len(rows), probes, len(problems)))
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
