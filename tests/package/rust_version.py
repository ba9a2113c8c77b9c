"""The Rust crate's declared rust-version against its dependencies'.

The crate's own code is held to its declared rust-version by clippy's incompatible_msrv lint
(the lint stage); what it builds on is then bounded by its dependencies' declared versions. This
takes the normal dependencies the crate resolves to (transitively, from `cargo metadata`), and
fails if any of them declares a later rust-version than the crate, which would then promise a
compiler its dependencies refuse. Prints the declared version and the dependency that sets the
floor.

Usage: python3 tests/package/rust_version.py   (from the repository root)
"""

import json
import subprocess
import sys


def version_tuple(text):
    """MAJOR.MINOR[.PATCH] as three integers ("1.89" is 1.89.0)."""
    parts = [int(part) for part in text.split(".")]
    return tuple(parts + [0] * (3 - len(parts)))


def main():
    metadata = json.loads(
        subprocess.run(
            ["cargo", "metadata", "--format-version", "1", "--locked"], check=True, capture_output=True, text=True
        ).stdout
    )
    packages = {package["id"]: package for package in metadata["packages"]}
    nodes = {node["id"]: node for node in metadata["resolve"]["nodes"]}
    root = next(p for p in packages.values() if p["name"] == "sunsafepoint" and p["source"] is None)
    declared = root.get("rust_version")
    if not declared:
        print("FAIL: the sunsafepoint crate declares no rust-version")
        return 1

    seen, pending = set(), [root["id"]]
    while pending:
        for dependency in nodes[pending.pop()]["deps"]:
            normal = any(kind["kind"] is None for kind in dependency["dep_kinds"])
            if normal and dependency["pkg"] not in seen:
                seen.add(dependency["pkg"])
                pending.append(dependency["pkg"])
    declared_by = sorted(
        (version_tuple(packages[i]["rust_version"]), packages[i]["name"], packages[i]["version"])
        for i in seen
        if packages[i].get("rust_version")
    )
    if not declared_by:
        print("FAIL: no dependency of sunsafepoint declares a rust-version; the check would pass on anything")
        return 1
    floor, name, version = declared_by[-1]
    floor_text = ".".join(map(str, floor))
    print(f"sunsafepoint declares rust-version {declared}; its {len(seen)} dependencies need at least "
          f"{floor_text} ({name} {version})")
    if version_tuple(declared) < floor:
        print(f"FAIL: rust-version {declared} is below {name} {version}'s {floor_text}")
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
