#!/usr/bin/env python3
"""The include rule of doc/architecture.md ("Layers"): a folder of
include/invertible_elasticity/ and source/ includes headers of its own
folder and of lower layers only. Prints every include against the rule and
exits 1 if there is any."""
import os
import re
import sys

# Lowest first; folders in one layer do not include each other.
LAYERS = [
    ["base"],
    ["kinematics"],
    ["material", "mesh", "solver"],
    ["solid"],
    ["assembly"],
    ["contact"],
    ["postprocessing"],
    ["output"],
    ["time_integration"],
    ["simulation"],
    ["app"],
]
RANK = {folder: i for i, layer in enumerate(LAYERS) for folder in layer}
INCLUDE = re.compile(r'^\s*#\s*include\s*<invertible_elasticity/([^/>]+)/')


def main(root):
    bad = []
    seen = set()
    for top in ("include/invertible_elasticity", "source"):
        base = os.path.join(root, top)
        for folder in sorted(os.listdir(base)):
            path = os.path.join(base, folder)
            if not os.path.isdir(path):
                continue
            if folder not in RANK:
                bad.append("%s/%s: a folder no layer names (add it to "
                           "tests/check_layering.py and doc/architecture.md)"
                           % (top, folder))
                continue
            for dirpath, _, files in os.walk(path):
                for name in sorted(files):
                    if not name.endswith((".h", ".cc")):
                        continue
                    file = os.path.join(dirpath, name)
                    with open(file, encoding="utf-8") as f:
                        for number, line in enumerate(f, 1):
                            m = INCLUDE.match(line)
                            if not m:
                                continue
                            target = m.group(1)
                            seen.add((folder, target))
                            if target not in RANK:
                                bad.append("%s:%d: includes an unknown folder "
                                           "'%s'" % (os.path.relpath(file, root),
                                                     number, target))
                            elif target != folder and RANK[target] >= RANK[folder]:
                                bad.append("%s:%d: %s/ includes %s/, which is "
                                           "not below it"
                                           % (os.path.relpath(file, root),
                                              number, folder, target))
    for line in bad:
        print(line)
    print("%d folder dependencies checked, %d against the layers"
          % (len(seen), len(bad)))
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1] if len(sys.argv) > 1 else
                  os.path.join(os.path.dirname(__file__), "..")))
