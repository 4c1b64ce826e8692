#!/usr/bin/env python3
"""units.py - every numeric request member of api/openapi.yaml has its x-unit; the api's unit table
(api/base/api_units.c) says the same, member by member, both ways; sweep and tolerance CSV headers
and sweep SVG axes carry those units. Usage: units.py SYNCPLAN OPENAPI.json (the document as JSON, which lint.sh
writes with npm's yaml, so that no YAML module of Python is needed)."""
import json
import re
import subprocess
import sys
from pathlib import Path

top = Path(__file__).resolve().parents[2]
bin_, doc_json = sys.argv[1], sys.argv[2]
doc = json.loads(Path(doc_json).read_text(encoding="utf-8"))
schemas = doc["components"]["schemas"]
failures = []


def walk(s, path, site, profile, found):
    """Records (pointer pattern, unit) for every number under schema s at path. site: the unit
    its referencing member gives it (through $ref, oneOf and array items); profile: the unit of
    the profile it stands in, for "{profile}"."""
    unit = s.get("x-unit", site)
    if "$ref" in s:
        name, *inside = s["$ref"].split("/")[3:]  # a schema, or a member inside one
        target = schemas[name]
        for key in inside:
            target = target[key]
        walk(target, path, unit, unit if name == "Profile" and not inside else profile, found)
        return
    if unit is not None and "{profile}" in unit:
        unit = unit.replace("{profile}", profile or "?")
    for key in ("allOf", "oneOf", "anyOf"):
        for alt in s.get(key, []):
            walk(alt, path, unit if key != "allOf" else None, profile, found)
    if s.get("type") in ("number", "integer"):
        found.setdefault(path, set()).add(unit)
    if isinstance(s.get("items"), dict):
        walk(s["items"], path + "/*", unit, profile, found)
    for name, sub in s.get("properties", {}).items():
        walk(sub, path + "/" + name, None, profile, found)


found = {}
for req in ("PlanRequest", "ParetoRequest", "SweepRequest", "InverseRequest", "ToleranceRequest", "ShiftRequest",
            "OptimizeRequest", "BatchRequest"):
    walk(schemas[req], "", None, None, found)
everywhere = dict(found)  # and a gearbox's members: each with its unit, not in the plan's table
gearbox = {}
walk(schemas["GearboxRequest"], "", None, None, gearbox)
walk(schemas["OptimizeGearboxRequest"], "", None, None, gearbox)
everywhere.update({"gearbox:" + p: u for p, u in gearbox.items()})
for path, units in sorted(everywhere.items()):
    if None in units or any("?" in u for u in units):
        failures.append(f"{path}: a number without its x-unit")
    if len(units) > 1:
        failures.append(f"{path}: two units {sorted(units, key=str)}")
# the plan's members (a batch's plans are plans; sweep, tolerance and optimize members are the
# parameter's or the figure's)
openapi = {p: next(iter(u)) for p, u in found.items()
           if not p.startswith(("/plans/", "/sweep", "/tolerances", "/optimize")) and None not in u}

source = (top / "api/base/api_units.c").read_text(encoding="utf-8")
macro = re.search(r"#define PROFILE_ROWS\(p, u\)(.*?)\n/\* clang-format on", source, re.S).group(1).replace("\\\n", " ")
expand = [(m.group(1), m.group(2)) for m in re.finditer(r"\{(p(?: \"[^\"]*\")?), ([^}]*)\}", macro)]
table = {}
body = source[source.index("} units[] = {"):]
for m in re.finditer(r"\{\"([^\"]+)\", \"([^\"]+)\"\}|PROFILE_ROWS\(\"([^\"]+)\", \"([^\"]+)\"\)", body):
    if m.group(1):
        table[m.group(1)] = m.group(2)
        continue
    p, u = m.group(3), m.group(4)
    for pat, unit in expand:
        pattern = p + (pat[3:-1] if pat != "p" else "")
        unit = unit.strip()
        table[pattern] = u + unit[3:-1] if unit.startswith("u ") else (u if unit == "u" else unit.strip('"'))
for p, u in sorted(openapi.items()):
    if table.get(p) != u:
        failures.append(f"{p}: x-unit {u!r}, the api's table {table.get(p)!r}")
for p, u in sorted(table.items()):
    if p not in openapi:
        failures.append(f"{p}: in the api's table ({u!r}) but no number of the OpenAPI document")
print(f"units: {len(openapi)} numeric members of a plan, pareto and inverse request, "
      f"{len(everywhere)} in all (a gearbox's included), {len(table)} rows of the table")


def unit_of(pointer):
    """The x-unit of a concrete pointer, by the OpenAPI document's patterns."""
    tokens = pointer.split("/")
    for pattern, unit in openapi.items():
        pt = pattern.split("/")
        if len(pt) == len(tokens) and all(a == "*" or a == b for a, b in zip(pt, tokens)):
            k = tokens[-1]
            return unit.replace("/s^k", "" if k == "0" else "/s" if k == "1" else f"/s^{k}")
    return None


for example in ("sweep-phase", "sweep-grid"):
    path = top / f"api/examples/{example}.json"
    csv = subprocess.run([bin_, "solve", "--format", "csv", "sweep", str(path)], check=True,
                         capture_output=True, text=True).stdout
    svg = subprocess.run([bin_, "solve", "--format", "svg", "sweep", str(path)], check=True,
                         capture_output=True, text=True).stdout
    sw = json.loads(path.read_text())["sweep"]
    for axis in sw if isinstance(sw, list) else [sw]:
        name = f"{axis['parameter']} ({unit_of(axis['parameter'])})"
        if unit_of(axis["parameter"]) is None or name not in csv.split("\r\n")[0].split(","):
            failures.append(f"{example}: CSV header {csv.splitlines()[0]!r} lacks {name!r}")
        if f">{name}</text>" not in svg:
            failures.append(f"{example}: no SVG axis titled {name!r}")
for example in ("tolerance-design-lhs", "tolerance-corners"):
    path = top / f"api/examples/{example}.json"
    csv = subprocess.run([bin_, "solve", "--format", "csv", "tolerance", str(path)], check=True,
                         capture_output=True, text=True).stdout
    want = [f"{t['parameter']} ({unit_of(t['parameter'])})"
            for t in json.loads(path.read_text())["tolerances"]]
    if csv.split("\r\n")[0].split(",")[1:1 + len(want)] != want:
        failures.append(f"{example}: CSV header {csv.splitlines()[0]!r}, not {want!r}")
for f in failures:
    print("FAIL", f)
print(f"units: {0 if failures else 1} passed, {len(failures)} failed")
sys.exit(1 if failures else 0)
