#!/usr/bin/env python3
"""Wall time of whole CLI runs (process start to exit), medians, for one or more builds side by side.

The solver's own `seconds` leave out what a user also waits for: loading the program and its
libraries. Each command is run --runs times per CLI, the CLIs taking turns so that machine noise
falls on all of them alike.

Usage: bench/cli_startup.py --cli NAME=PATH [--cli NAME=PATH ...] [--runs N] [--output F.md]
       -- COMMAND [; COMMAND ...]
A COMMAND is the CLI's arguments (e.g. `solve-problem x.json`); `;` separates commands.
"""
import argparse
import shlex
import statistics
import subprocess
import sys
import time


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--cli", action="append", required=True, help="NAME=PATH")
    parser.add_argument("--runs", type=int, default=21)
    parser.add_argument("--output")
    parser.add_argument("commands", nargs=argparse.REMAINDER)
    args = parser.parse_args()
    clis = [c.split("=", 1) for c in args.cli]
    words = [w for w in args.commands if w != "--"]
    commands, current = [], []
    for w in words:
        if w == ";":
            commands.append(current)
            current = []
        else:
            current.append(w)
    if current:
        commands.append(current)
    if not commands:
        sys.exit("no command given")
    lines = ["| command | " + " | ".join(f"{n} (ms)" for n, _ in clis) + " |",
             "| --- | " + " | ".join("---:" for _ in clis) + " |"]
    for command in commands:
        seconds = {n: [] for n, _ in clis}
        for _ in range(args.runs):
            for name, path in clis:
                start = time.perf_counter()
                done = subprocess.run([path] + command, stdout=subprocess.DEVNULL,
                                      stderr=subprocess.DEVNULL)
                seconds[name].append(time.perf_counter() - start)
                if done.returncode != 0:
                    sys.exit(f"{name}: {shlex.join(command)} exited {done.returncode}")
        medians = [statistics.median(seconds[n]) * 1000 for n, _ in clis]
        lines.append(f"| `{shlex.join(command)}` | " +
                     " | ".join(f"{m:.1f}" for m in medians) + " |")
    text = "\n".join(lines) + "\n"
    print(text, end="")
    if args.output:
        with open(args.output, "w") as f:
            f.write(text)


if __name__ == "__main__":
    main()
