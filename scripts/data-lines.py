#!/usr/bin/env python3
"""Prints the data lines of every output file under a folder, provenance left out.

Used by scripts/same-results.sh to compare the outputs of two builds. Provenance is what names
the program, its version, the settings or the input paths: comment lines ('#') of body,
skeleton and feature files; the '@wormsim' and 'metadata' parts of a WCON file; the program,
version and software keys of a JSON file, and its wall-clock figures. Everything else is data and is printed, one line per
line of a text file and the canonical JSON of each JSON file, prefixed by the file's path.
"""
import json
import os
import re
import sys

# wall-clock figures a command prints, which differ from run to run
TIMING = re.compile(r"\d+(\.\d+)? s \(\d+ per minute\)")
PROVENANCE_KEYS = {"program", "version", "software", "@wormsim", "metadata", "wallSeconds", "evaluationsPerMinute"}


def strip(node):
    if isinstance(node, dict):
        return {k: strip(v) for k, v in node.items() if k not in PROVENANCE_KEYS}
    if isinstance(node, list):
        return [strip(v) for v in node]
    return node


def main(root):
    for folder, dirs, files in sorted(os.walk(root)):
        dirs[:] = sorted(d for d in dirs if not os.path.islink(os.path.join(folder, d)))
        for name in sorted(files):
            path = os.path.join(folder, name)
            rel = os.path.relpath(path, root)
            if name.endswith((".wcon", ".json")):
                with open(path, encoding="utf-8") as f:
                    print(rel, json.dumps(strip(json.load(f)), sort_keys=True))
            elif name.endswith((".csv", ".txt")):
                with open(path, encoding="utf-8") as f:
                    for line in f:
                        if not line.startswith("#"):
                            print(rel, TIMING.sub("(wall time)", line.rstrip("\n")))
            else:
                print(rel, "(binary file,", os.path.getsize(path), "bytes)")


if __name__ == "__main__":
    main(sys.argv[1])
