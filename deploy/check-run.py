#!/usr/bin/env python3
# SPDX-License-Identifier: Apache-2.0
"""Checks one pipeline run from what a DDS subscriber saw (streak-echo JSON lines) and the
counts the services logged: one prediction per state tick, each test-day prediction of session k
(household k, ingest's order) from model version k + 1, the final model version, samples stored
equal to samples published. Prints one line of figures; exits 1 naming every problem."""
import argparse
import json
import sys


def json_lines(path):
    with open(path) as lines:
        return [json.loads(line) for line in lines if line.strip()]


def main():
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--name", required=True, help="the run's name in the messages")
    parser.add_argument("--predictions", required=True, help="streak/predict/relocations lines")
    parser.add_argument("--states", help="streak/graph/state lines (optional)")
    parser.add_argument("--ticks", type=int, required=True, help="ticks the graph reported")
    parser.add_argument("--households", type=int, required=True)
    parser.add_argument("--published", type=int, required=True, help="samples the graph sent")
    parser.add_argument("--stored", type=int, required=True, help="samples the buffer stored")
    parser.add_argument("--seconds", default="?", help="the run's wall time, for the line")
    args = parser.parse_args()

    ticked = [p for p in json_lines(args.predictions) if p["request_id"] == 0]
    keys = {(p["household"], p["day"], p["tick"], p["split"]) for p in ticked}
    test = [p for p in ticked if p["split"] == 1]
    stale = [p for p in test
             if p["model_version"] != int(p["household"].removeprefix("household")) + 1]
    newest = max((p["model_version"] for p in ticked), default=0)
    states = json_lines(args.states) if args.states else None
    seen = f" ({len(states)} states seen)" if states is not None else ""
    print(f"{args.name}: {len(ticked)} predictions for {args.ticks} state ticks{seen}, "
          f"{len(test)} test-day predictions, {len(stale)} from another model than their "
          f"session's, newest model v{newest}, {args.stored} of {args.published} samples stored, "
          f"{args.seconds} s")
    problems = []
    if args.ticks == 0:
        problems.append("no state ticks")
    if len(ticked) != args.ticks or len(keys) != args.ticks:
        problems.append("not one prediction per tick")
    if states is not None and len(states) != args.ticks:
        problems.append("the state echo did not see every tick")
    if not test:
        problems.append("no test-day predictions")
    if stale:
        first = stale[0]
        problems.append(f"stale: {first['household']} day {first['day']} tick {first['tick']} "
                        f"from v{first['model_version']}")
    if newest != args.households:
        problems.append(f"newest model v{newest}, expected v{args.households}")
    if args.published == 0 or args.stored != args.published:
        problems.append("samples stored != published")
    for problem in problems:
        print(f"{args.name}: {problem}", file=sys.stderr)
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
