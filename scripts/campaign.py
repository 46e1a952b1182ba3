#!/usr/bin/env python3
"""Reads and validates a training campaign (config/experiments/*.yaml) for experiment.sh.

    scripts/campaign.py FILE [--var NAME=VALUE]... [--runs N] [--games N] [--seed N]
                        [--option server::NAME=VALUE]...

Prints bash assignments (campaign, description, series_names, series_args_I, plot_*) that
experiment.sh evaluates; each series becomes one scripts/train.sh command. Every error names
the file and the key, e.g. "fig4_5.yaml: series.q.wss: must be on or off, not 'maybe'", and
exits 2. The format is described in docs/training.md.
"""
import os
import re
import shlex
import sys

try:
    import yaml
except ImportError:
    sys.exit("campaign.py: python3-yaml is missing (Debian python3-yaml)")

SERIES_KEYS = ("algorithm", "wss", "opponents", "runs", "games", "seed", "server", "server_options",
               "learning")
REQUIRED = ("algorithm", "wss", "opponents", "runs", "games", "seed", "server")
TOP_KEYS = ("campaign", "description", "vars", "defaults", "series", "plots")
PLOT_KEYS = ("file", "title", "series")
NAME = re.compile(r"^[A-Za-z0-9][A-Za-z0-9_.-]*$")
OPTION = re.compile(r"^[a-z][a-z0-9_]*$")
LEARNING_KEY = re.compile(r"^[a-z][a-z0-9_]*(\.[a-z][a-z0-9_]*)*$")
PLACEHOLDER = re.compile(r"\{([A-Za-z_][A-Za-z0-9_]*)\}")


class SpecError(Exception):
    pass


def fail(path, key, message):
    raise SpecError(f"{path}: {key}: {message}")


def positive_int(path, key, value, minimum=1):
    if isinstance(value, bool) or not isinstance(value, int) or value < minimum:
        fail(path, key, f"must be a whole number >= {minimum}, not {value!r}")
    return value


def on_off(path, key, value):
    # YAML 1.1 reads a bare on / off as a boolean.
    if value is True or value == "on":
        return "on"
    if value is False or value == "off":
        return "off"
    fail(path, key, f"must be on or off, not {value!r}")


def scalar_text(value):
    if isinstance(value, bool):
        return "true" if value else "false"
    return str(value)


def load(path):
    try:
        with open(path, encoding="utf-8") as f:
            doc = yaml.safe_load(f)
    except OSError as e:
        raise SpecError(f"{path}: cannot read: {e.strerror}")
    except yaml.YAMLError as e:
        mark = getattr(e, "problem_mark", None)
        where = f" (line {mark.line + 1})" if mark else ""
        raise SpecError(f"{path}: not valid YAML{where}: {getattr(e, 'problem', e)}")
    if not isinstance(doc, dict):
        raise SpecError(f"{path}: the campaign must be a mapping with the keys {', '.join(TOP_KEYS)}")
    return doc


def mapping(path, key, value):
    if value is None:
        return {}
    if not isinstance(value, dict):
        fail(path, key, "must be a mapping")
    return value


def check_keys(path, prefix, given, allowed):
    for k in given:
        if k not in allowed:
            fail(path, f"{prefix}{k}", f"unknown key (allowed: {', '.join(allowed)})")


def resolve_opponent(path, key, text, variables):
    def sub(m):
        name = m.group(1)
        if name not in variables:
            fail(path, key, f"uses {{{name}}}, which vars does not declare")
        if variables[name] is None:
            fail(path, key, f"uses {{{name}}}: give it with experiment.sh --var {name}=COMMAND")
        return variables[name]
    out = PLACEHOLDER.sub(sub, text).strip()
    if not out:
        fail(path, key, "is empty")
    if "'" in out:
        fail(path, key, "a command may not contain a single quote")
    return out


def series_args(path, name, s, variables, overrides):
    prefix = f"series.{name}."
    for k, v in overrides.items():
        if v is not None:
            s[k] = v
    for k in REQUIRED:
        if k not in s:
            fail(path, prefix + k, "missing (give it in the series or in defaults)")
    algorithm = s["algorithm"]
    if algorithm not in ("q", "phc", "wolf", "pdwolf"):
        fail(path, prefix + "algorithm", f"must be q, phc, wolf or pdwolf, not {algorithm!r}")
    wss = on_off(path, prefix + "wss", s["wss"])
    runs = positive_int(path, prefix + "runs", s["runs"])
    games = positive_int(path, prefix + "games", s["games"])
    seed = positive_int(path, prefix + "seed", s["seed"], 0)
    opponents = s["opponents"]
    if isinstance(opponents, str):
        opponents = [opponents]
    if not isinstance(opponents, list) or not opponents:
        fail(path, prefix + "opponents", "must be a list of opponents, one per game (the last repeats)")
    if len(opponents) > games and overrides.get("games") is None:
        fail(path, prefix + "opponents", f"names {len(opponents)} games, but the series has games: {games}")
    resolved = []
    for i, o in enumerate(opponents):
        if not isinstance(o, str):
            fail(path, f"{prefix}opponents[{i}]", f"must be baseline, self or a start command, not {o!r}")
        resolved.append(resolve_opponent(path, f"{prefix}opponents[{i}]", o, variables))
    args = ["--runs", str(runs), "--games", str(games), "--algorithm", algorithm, "--wss", wss,
            "--seed", str(seed), "--opponents", ",".join(f"'{o}'" if "," in o else o for o in resolved)]
    server = s["server"]
    if not isinstance(server, str) or not server:
        fail(path, prefix + "server", "must be fuzzball-server or the path of a server binary")
    if server != "fuzzball-server":
        binary = os.path.expanduser(server)
        if not os.path.isabs(binary):
            binary = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(path)), binary))
        if not (os.path.isfile(binary) and os.access(binary, os.X_OK)):
            fail(path, prefix + "server", f"{binary} not found or not executable")
        args += ["--server", binary]
    options = mapping(path, prefix + "server_options", s.get("server_options"))
    for k, v in options.items():
        if not isinstance(k, str) or not OPTION.match(k):
            fail(path, f"{prefix}server_options.{k}", "not a server parameter name")
        if isinstance(v, (dict, list)) or v is None:
            fail(path, f"{prefix}server_options.{k}", "must be a single value")
        args.append(f"server::{k}={scalar_text(v)}")
    # learning::KEY=VALUE: train.sh checks the key against config/learning.yaml.
    for k, v in mapping(path, prefix + "learning", s.get("learning")).items():
        if not isinstance(k, str) or not LEARNING_KEY.match(k):
            fail(path, f"{prefix}learning.{k}", "not a dotted key of config/learning.yaml (e.g. learner.gamma)")
        if isinstance(v, dict) or v is None:
            fail(path, f"{prefix}learning.{k}", "must be a value or a list")
        text = yaml.safe_dump(v, default_flow_style=True).strip().removesuffix("...").strip()
        args.append(f"learning::{k}={text}")
    return args


def read_campaign(path, cli_vars, overrides, cli_options):
    doc = load(path)
    check_keys(path, "", doc, TOP_KEYS)
    campaign = doc.get("campaign") or os.path.splitext(os.path.basename(path))[0]
    if not isinstance(campaign, str) or not NAME.match(campaign):
        fail(path, "campaign", "must be a name of letters, digits, '-', '_' or '.'")
    description = doc.get("description", "")
    if not isinstance(description, str):
        fail(path, "description", "must be text")
    variables = mapping(path, "vars", doc.get("vars"))
    for k, v in variables.items():
        if v is not None and not isinstance(v, str):
            fail(path, f"vars.{k}", "must be text or null (null: to be given with --var)")
    for k, v in cli_vars.items():
        if k not in variables:
            fail(path, "vars", f"--var {k}: the campaign declares no such variable "
                 f"(it has: {', '.join(variables) or 'none'})")
        variables[k] = v
    defaults = mapping(path, "defaults", doc.get("defaults"))
    check_keys(path, "defaults.", defaults, SERIES_KEYS)
    series = mapping(path, "series", doc.get("series"))
    if not series:
        fail(path, "series", "missing or empty: name at least one series")
    names, all_args = [], []
    for name, body in series.items():
        if not isinstance(name, str) or not NAME.match(name):
            fail(path, f"series.{name}", "a series name is letters, digits, '-', '_' or '.'")
        body = mapping(path, f"series.{name}", body)
        check_keys(path, f"series.{name}.", body, SERIES_KEYS)
        merged = dict(defaults)
        merged.update(body)
        opts = dict(mapping(path, "defaults.server_options", defaults.get("server_options")))
        opts.update(mapping(path, f"series.{name}.server_options", body.get("server_options")))
        merged["server_options"] = opts
        learn = dict(mapping(path, "defaults.learning", defaults.get("learning")))
        learn.update(mapping(path, f"series.{name}.learning", body.get("learning")))
        merged["learning"] = learn
        args = series_args(path, name, merged, variables, overrides) + cli_options
        names.append(name)
        all_args.append(args)
    plots = doc.get("plots") or []
    if not isinstance(plots, list):
        fail(path, "plots", "must be a list of {file, title, series}")
    plot_rows = []
    for i, p in enumerate(plots):
        p = mapping(path, f"plots[{i}]", p)
        check_keys(path, f"plots[{i}].", p, PLOT_KEYS)
        f = p.get("file")
        if not isinstance(f, str) or not re.match(r"^[A-Za-z0-9_.-]+\.png$", f):
            fail(path, f"plots[{i}].file", "must be a file name ending in .png")
        title = p.get("title", f)
        if not isinstance(title, str):
            fail(path, f"plots[{i}].title", "must be text")
        members = p.get("series")
        if not isinstance(members, list) or not members:
            fail(path, f"plots[{i}].series", "must list series names")
        for m in members:
            if m not in series:
                fail(path, f"plots[{i}].series", f"{m!r} is not a series of this campaign")
        plot_rows.append((f, title, members))
    return campaign, description, names, all_args, plot_rows


def main(argv):
    if not argv or argv[0] in ("-h", "--help"):
        print(__doc__.strip())
        return 0
    path, rest = argv[0], argv[1:]
    cli_vars, cli_options = {}, []
    overrides = {"runs": None, "games": None, "seed": None}
    i = 0
    while i < len(rest):
        flag = rest[i]
        if i + 1 >= len(rest):
            sys.exit(f"campaign.py: {flag} needs a value")
        value = rest[i + 1]
        if flag == "--var":
            k, sep, v = value.partition("=")
            if not sep or not k:
                sys.exit(f"campaign.py: --var wants NAME=VALUE, not {value!r}")
            cli_vars[k] = v
        elif flag in ("--runs", "--games", "--seed"):
            if not value.isdigit():
                sys.exit(f"campaign.py: {flag} must be a number, not {value!r}")
            overrides[flag[2:]] = int(value)
        elif flag == "--option":
            cli_options.append(value)
        else:
            sys.exit(f"campaign.py: unknown argument {flag!r}")
        i += 2
    try:
        campaign, description, names, all_args, plots = read_campaign(path, cli_vars, overrides, cli_options)
    except SpecError as e:
        print(f"campaign.py: {e}", file=sys.stderr)
        return 2
    q = shlex.quote
    print(f"campaign={q(campaign)}")
    print(f"description={q(' '.join(description.split()))}")
    print("series_names=(" + " ".join(q(n) for n in names) + ")")
    for i, args in enumerate(all_args):
        print(f"series_args_{i}=(" + " ".join(q(a) for a in args) + ")")
    print("plot_files=(" + " ".join(q(p[0]) for p in plots) + ")")
    print("plot_titles=(" + " ".join(q(p[1]) for p in plots) + ")")
    for i, p in enumerate(plots):
        print(f"plot_series_{i}=(" + " ".join(q(m) for m in p[2]) + ")")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
