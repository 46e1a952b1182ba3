#!/usr/bin/env python3
"""Writes a copy of a learning configuration with some values changed, for ablations.

    scripts/learning_options.py IN OUT KEY=VALUE...

KEY is a dotted path into IN (`initial_return`, `learner.gamma`, `shoot.max_distance_m`);
VALUE is YAML (`22`, `sample`, `[0, 2]`). Every KEY must already be in IN and name a value,
not a section, and the new value must be of the same kind as the old one (a number for a
number, true/false for a flag, text for text, a list for a list): the error names the key and
exits 2. Only the changed lines differ from IN, so its comments stay. OUT is written to a
temporary file and renamed. The player validates ranges when it loads OUT.
"""
import os
import sys

try:
    import yaml
except ImportError:
    sys.exit("learning_options.py: python3-yaml is missing (Debian python3-yaml)")


def fail(message):
    print(f"learning_options.py: {message}", file=sys.stderr)
    sys.exit(2)


def kind(v):
    if isinstance(v, bool):
        return "true or false"
    if isinstance(v, (int, float)):
        return "a number"
    if isinstance(v, list):
        return "a list"
    if isinstance(v, dict):
        return "a section"
    return "text"


def find_line(lines, path, source):
    """Index of the line that holds the dotted key, found by indentation (two spaces a level)."""
    start, end = 0, len(lines)
    for depth, part in enumerate(path):
        prefix = "  " * depth + part + ":"
        for i in range(start, end):
            if lines[i].startswith(prefix) and (len(lines[i]) == len(prefix) or lines[i][len(prefix)] in " \n"):
                start = i + 1
                if depth == len(path) - 1:
                    return i
                # the section ends at the next line indented as little as its key
                end = next((j for j in range(start, end)
                            if lines[j].strip() and not lines[j].lstrip().startswith("#")
                            and len(lines[j]) - len(lines[j].lstrip()) <= 2 * depth), end)
                break
        else:
            break
    fail(f"{source}: {'.'.join(path)}: no such key")


def main(argv):
    if len(argv) < 3:
        fail("usage: learning_options.py IN OUT KEY=VALUE...")
    source, target, options = argv[0], argv[1], argv[2:]
    try:
        text = open(source, encoding="utf-8").read()
        doc = yaml.safe_load(text)
    except (OSError, yaml.YAMLError) as e:
        fail(f"{source}: {e}")
    lines = text.splitlines(keepends=True)
    for option in options:
        key, sep, raw = option.partition("=")
        if not sep or not key:
            fail(f"'{option}': expected KEY=VALUE, e.g. learner.gamma=0.5")
        path = key.split(".")
        node = doc
        for part in path:
            if not isinstance(node, dict) or part not in node:
                fail(f"{source}: {key}: no such key")
            node = node[part]
        try:
            value = yaml.safe_load(raw)
        except yaml.YAMLError:
            fail(f"{key}={raw}: not a YAML value")
        if isinstance(node, dict):
            fail(f"{source}: {key}: is a section; name one of its keys ({', '.join(node)})")
        if kind(value) != kind(node):
            fail(f"{key}={raw}: must be {kind(node)}, as in {source}")
        i = find_line(lines, path, source)
        indent = "  " * (len(path) - 1)
        lines[i] = f"{indent}{path[-1]}: {yaml.safe_dump(value, default_flow_style=True).strip().removesuffix('...').strip()}\n"
    tmp = f"{target}.tmp.{os.getpid()}"
    with open(tmp, "w", encoding="utf-8") as f:
        f.writelines(lines)
        f.flush()
        os.fsync(f.fileno())
    os.replace(tmp, target)


if __name__ == "__main__":
    main(sys.argv[1:])
