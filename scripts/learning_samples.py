#!/usr/bin/env python3
"""How much experience each learner gets: rewarded decisions per player and game.

    scripts/learning_samples.py OUT

Reads OUT/decisions.csv (train.sh's rows: run,game,cycle,unum,activity,candidate,...,
outcome,reward) and prints, for pass, dribble and shoot:

- decisions: the rewarded decisions (every outcome but `unresolved`) of one player in one
  game, mean and range over the (run, game, player) triples of the file, counting a player
  with none as 0; each is one update of that activity's learner (of the fuzzy states the
  candidate's state variables touch);
- without: the share of those triples with no rewarded decision of the activity at all.

Exit status: 0 on success, 1 when OUT/decisions.csv is missing or malformed (the message names
the file and the line), 2 on bad arguments.
"""
import argparse
import collections
import csv
import os
import statistics
import sys

ACTIVITIES = ("pass", "dribble", "shoot")
NEEDED = ("run", "game", "unum", "activity", "candidate", "outcome")


def read_rows(path):
    """The rewarded decisions as (run, game, unum, activity, candidate) tuples, and every
    (run, game, unum) seen, rewarded or not."""
    rows, seen = [], set()
    with open(path, newline="") as f:
        reader = csv.DictReader(f)
        missing = [c for c in NEEDED if c not in (reader.fieldnames or [])]
        if missing:
            raise ValueError(f"{path}: line 1: missing column(s) {', '.join(missing)}")
        for line, r in enumerate(reader, start=2):
            try:
                key = (int(r["run"]), int(r["game"]), int(r["unum"]))
            except (TypeError, ValueError):
                raise ValueError(f"{path}: line {line}: run, game and unum must be integers")
            if r["activity"] not in ACTIVITIES:
                raise ValueError(f"{path}: line {line}: unknown activity '{r['activity']}'")
            seen.add(key)
            if r["outcome"] in ("", "unresolved"):
                continue
            rows.append(key + (r["activity"], r["candidate"]))
    return rows, seen


def summarise(rows, seen):
    per_game = collections.defaultdict(collections.Counter)  # (run, game, unum) -> activity
    for run, game, unum, activity, _ in rows:
        per_game[(run, game, unum)][activity] += 1
    out = {}
    for a in ACTIVITIES:
        counts = [per_game[k][a] for k in sorted(seen)] or [0]
        out[a] = {
            "decisions": statistics.mean(counts),
            "min": min(counts),
            "max": max(counts),
            "without": sum(1 for c in counts if c == 0) / len(counts),
        }
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("out", help="a train.sh output folder (holds decisions.csv)")
    args = ap.parse_args()
    path = os.path.join(args.out, "decisions.csv")
    try:
        rows, seen = read_rows(path)
    except (OSError, ValueError) as e:
        print(f"learning_samples.py: {e}", file=sys.stderr)
        return 1
    runs = len({k[0] for k in seen})
    games = len({k[:2] for k in seen})
    print(f"{path}: {runs} run(s), {games} game(s), {len(rows)} rewarded decisions")
    print("activity,decisions_per_player_game,min,max,share_without")
    for a, s in summarise(rows, seen).items():
        print(f"{a},{s['decisions']:.1f},{s['min']},{s['max']},{s['without']:.2f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
