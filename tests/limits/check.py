#!/usr/bin/env python3
"""check.py - every limit in one header, and the documents say what the header says.

Reads core/sync_limits.h: each #define there that a comment with "Docs: FILE | KEY [#k] [(NAME)]"
lines precedes is a limit stated in FILE, in the table row whose first cell begins with KEY (back
quotes left out); its value is the k-th number (default the first) of the row after KEY, read as
a person writes it ("100 000", "10⁶ s", "1 MiB", "20 000, 20 000, 4000, 400"). "FILE ~ TEXT"
takes the first line that holds TEXT instead of a table row (the OpenAPI document). (NAME) says
that the line documents NAME rather than the #define it stands above. Fails when
- a row is missing, or its number is not the header's;
- a name that looks like a limit (SYNC_/API_/SVC_ with MAX, LIMIT, CEILING or DEFAULT in it) is
  defined anywhere else in core/, api/ or service/ (one header holds them all), but for the few
  that are no limit of a request (ALLOWED);
- a limit of the header is defined twice, or a Docs line names a file that does not exist.
Prints what it checked; exit status 0 clean, 1 otherwise.
"""
import os
import re
import subprocess
import sys

HEADER = "core/sync_limits.h"
# Names of that shape that are not limits of a request's work or memory.
ALLOWED = {
    "API_DOUBLE_MAX",  # the size of a number's text buffer (the longest shortest double fits)
    "API_MAX_EXTRA",  # endpoint members a plan request may carry: an array bound of the decoder
    "API_MAX_WATCH",  # = API_MAX_TOLERANCES: the members one sweep or study varies
}
SUPERSCRIPT = str.maketrans("⁰¹²³⁴⁵⁶⁷⁸⁹", "0123456789")
UNITS = {"MiB": 1024 * 1024, "KiB": 1024, "kB": 1000, "MB": 1000 * 1000}
NUMBER = re.compile(r"(\d[\d  ]*(?:\.\d+)?)([⁰¹²³⁴⁵⁶⁷⁸⁹]*)\s*(MiB|KiB|kB|MB)?")


def c_value(text):
    """The value of a #define's text: integer and floating literals, * + - ( )."""
    t = re.sub(r"(?<=\d)(ull|ul|u|l)\b", "", text.split("/*")[0].strip(), flags=re.I)
    if not re.fullmatch(r"[\d.eE+\-*() ]+", t):
        return None
    return float(eval(t))  # only digits and arithmetic, as checked


def numbers(text):
    """The numbers of a document's text, as a person wrote them."""
    out = []
    for m in NUMBER.finditer(text):
        digits, sup, unit = m.group(1), m.group(2), m.group(3)
        base = float(re.sub(r"[  ]", "", digits))
        if sup:
            base = base ** int(sup.translate(SUPERSCRIPT))
        out.append(base * UNITS.get(unit, 1))
    return out


def limits(root):
    """(name, value, [(file, key, k, documented name)]) for each #define of the header."""
    text = open(os.path.join(root, HEADER), encoding="utf-8").read()
    found, docs = [], []
    for line in text.splitlines():
        s = line.strip()
        m = re.match(r"\*?\s*Docs:\s*(\S+)\s*([|~])\s*(.*?)\s*(?:#(\d+))?\s*(?:\((\w+)\))?\s*"
                     r"(?:\*/)?$", s.lstrip("/* "))
        if "Docs:" in s and m:
            docs.append((m.group(1), m.group(2), m.group(3).replace("`", ""), int(m.group(4) or 1),
                         m.group(5)))
            continue
        d = re.match(r"#define\s+([A-Z][A-Z0-9_]*)\s+(.+)$", s)
        if d and "(" not in d.group(1):
            found.append((d.group(1), d.group(2), docs))
            docs = []
    return found


def rows(path):
    """The table rows of a markdown file: (first cell, the rest of the row), back quotes gone."""
    out = []
    for line in open(path, encoding="utf-8"):
        if line.startswith("|") and not re.match(r"\|[\s\-|]+\|?\s*$", line):
            cells = line.replace("`", "").strip().strip("|").split("|")
            out.append((cells[0].strip(), "|".join(cells)))
    return out


def sources(root):
    try:
        out = subprocess.run(["git", "ls-files", "core", "api", "service"], cwd=root,
                             capture_output=True, text=True, check=True).stdout.split()
    except (OSError, subprocess.CalledProcessError):
        out = [os.path.relpath(os.path.join(d, f), root) for top in ("core", "api", "service")
               for d, _, fs in os.walk(os.path.join(root, top)) for f in fs]
    return [f for f in out if f.endswith((".c", ".h"))]


def main():
    root = os.path.abspath(sys.argv[1] if len(sys.argv) > 1 else ".")
    problems, checked = [], 0
    defined = {}
    values = {}
    for name, value, _ in limits(root):
        defined[name] = defined.get(name, 0) + 1
        values[name] = c_value(value)
    for name, count in defined.items():
        if count > 1:
            problems.append(f"{HEADER}: {name} is defined {count} times")
    for name, value, docs in limits(root):
        for path, how, key, k, other in docs:
            subject = other or name
            want = values.get(subject)
            where = f"{path} | {key}"
            if want is None:
                problems.append(f"{HEADER}: {subject} (for {where}) has no numeric value")
                continue
            full = os.path.join(root, path)
            if not os.path.exists(full):
                problems.append(f"{HEADER}: {name} names {path}, which does not exist")
                continue
            if how == "|":
                hits = [rest for first, rest in rows(full) if first.startswith(key)]
            else:  # the first line holding the text
                hits = [ln for ln in open(full, encoding="utf-8") if key in ln]
            if not hits:
                problems.append(f"{path}: no {'table row begins' if how == '|' else 'line has'} "
                                f"'{key}' (it states {subject})")
                continue
            rest = hits[0][hits[0].index(key) + len(key):] if key in hits[0] else hits[0]
            got = numbers(rest)
            checked += 1
            if len(got) < k or abs(got[k - 1] - want) > 1e-9 * abs(want):
                said = got[k - 1] if len(got) >= k else "nothing"
                problems.append(f"{path}: the row '{key}' says {said} where {HEADER} has "
                                f"{subject} = {want:g}")
    shape = re.compile(r"^\s*#define\s+((?:SYNC|API|SVC)_[A-Z0-9_]*(?:MAX|LIMIT|CEILING|DEFAULT)"
                       r"[A-Z0-9_]*)\b")
    for f in sources(root):
        if f == HEADER:
            continue
        for n, line in enumerate(open(os.path.join(root, f), encoding="utf-8"), 1):
            m = shape.match(line)
            if m and m.group(1) not in ALLOWED:
                problems.append(f"{f}:{n}: {m.group(1)} looks like a limit: define it in {HEADER}")
    for p in problems:
        print("limits: " + p)
    print(f"limits: {len(defined)} limits in {HEADER}, {checked} statements in the documents "
          f"checked: {len(problems)} problems")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
