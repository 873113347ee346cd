#!/usr/bin/env python3
"""Fails when a file includes a header of a layer it may not depend on (DESIGN.md layers).

Usage: check_layers.py [ROOT]   (ROOT defaults to the repository root)
The allowed dependencies are read from ROOT/cmake/layers.txt; they are transitive.
Files under src/<layer>/, tests/<layer>/ and bench/<layer>/ belong to <layer>;
apps/ may include anything.
"""
import pathlib
import re
import sys

INCLUDE = re.compile(r'^\s*#\s*include\s*[<"]vtank/([a-z_]+)/')


def read_layers(path):
    direct = {}
    for number, raw in enumerate(path.read_text().splitlines(), 1):
        line = raw.split("#", 1)[0].strip()
        if not line:
            continue
        if ":" not in line:
            sys.exit(f"{path}:{number}: expected 'layer: deps...'")
        name, deps = line.split(":", 1)
        direct[name.strip()] = deps.split()
    allowed = {}

    def closure(name, seen=()):
        if name in allowed:
            return allowed[name]
        if name in seen:
            sys.exit(f"{path}: dependency cycle through '{name}'")
        deps = direct.get(name, [])
        if deps == ["*"]:
            result = set(direct)
        else:
            result = {name}
            for dep in deps:
                if dep not in direct:
                    sys.exit(f"{path}: layer '{name}' depends on unknown layer '{dep}'")
                result |= closure(dep, seen + (name,))
        allowed[name] = result
        return result

    for name in direct:
        closure(name)
    return allowed


def owner_layer(relative, layers):
    parts = relative.parts
    if parts[0] == "apps":
        return "apps"
    if len(parts) >= 2 and parts[0] in ("src", "tests", "bench") and parts[1] in layers:
        return parts[1]
    return None


def main():
    root = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else pathlib.Path(__file__).parents[1])
    allowed = read_layers(root / "cmake" / "layers.txt")
    violations = []
    for path in sorted(root.rglob("*")):
        if path.suffix not in (".hpp", ".cpp", ".h", ".cc") or not path.is_file():
            continue
        relative = path.relative_to(root)
        if relative.parts[0].startswith("build"):
            continue
        layer = owner_layer(relative, allowed)
        if layer is None:
            continue
        for number, line in enumerate(path.read_text(errors="replace").splitlines(), 1):
            match = INCLUDE.match(line)
            if match and match.group(1) not in allowed[layer]:
                violations.append(
                    f"{relative}:{number}: layer '{layer}' may not include "
                    f"'vtank/{match.group(1)}/...' (allowed: {', '.join(sorted(allowed[layer]))})")
    for violation in violations:
        print(violation)
    if violations:
        print(f"check_layers: {len(violations)} forbidden include(s)")
        return 1
    print("check_layers: ok")
    return 0


if __name__ == "__main__":
    sys.exit(main())
