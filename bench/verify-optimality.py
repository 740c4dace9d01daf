#!/usr/bin/env python3
"""Checks a claimed lexicographic optimum of an ia-problem/1 file with CBC, independently of the
solver: its own reader, its own ratios, its own integer program, another solver.

    bench/verify-optimality.py PROBLEM.json[.gz] ANSWER.json [--levels K] [--seconds S]

ANSWER is what `iastudio-cli solve-problem --json` prints (its `x`). Let t_1 > t_2 > ... be the
answer's distinct ratios (ties within 1e-9 relative), C_i the number of its ratios at t_i or
above. Level k is checked by asking CBC for an integer point y of every row and bound with
    every ratio <= t_1,
    at most C_i ratios above t_(i+1)           for each i < k,
    at most C_k - 1 ratios at t_k or above.
Such a y is at or under the answer rank by rank on the first C_k ranks and below it at rank C_k,
so lexicographically better. Conversely a better y, differing first at a rank within level k,
meets level k's rows. So "infeasible" for levels 1..K proves the answer's first C_K ratios are
the optimum's; "feasible" is a counterexample (checked here against the rows and compared
rank by rank before it is reported). Each count is a sum of 0/1 indicators: an indicator at 0
holds its variable inside the range where its ratio is at most (or under) the threshold.

Needs CBC (Debian: coinor-cbc). Exit status: 0 every level proved, 1 a counterexample,
3 a level undecided in the time, 4 bad input, 5 this model wrong (the answer's own count
called infeasible; 2 is Python's own: a usage error).
"""

import argparse
import gzip
import json
import math
import os
import subprocess
import sys
import tempfile

TIE = 1e-9


def load(path):
    opener = gzip.open if path.endswith(".gz") else open
    with opener(path, "rt") as f:
        return json.load(f)


def ratio(x, g):
    if x <= 0:
        return math.inf
    return x / g if x >= g else g / x


def range_at_most(g, t, lo, hi):
    """Integers x in [lo, hi] with ratio(x, g) <= t, as (a, b), or None. The ratio falls to 1
    at g and rises either side, so the set is an interval; its ends are found from g / t and g t
    and moved by the exact ratio (a float product can land either side of an integer)."""
    a = max(1, math.ceil(g / t) - 2)
    b = max(1, math.floor(g * t) + 2)
    while a <= b and ratio(a, g) > t:
        a += 1
    while b >= a and ratio(b, g) > t:
        b -= 1
    if lo is not None:
        a = max(a, lo)
    if hi is not None:
        b = min(b, hi)
    return (a, b) if a <= b else None


def goal_ratios(variables, x):
    """The ratio of each variable with a goal, in column order."""
    return [ratio(x[j], v["goal"]) for j, v in enumerate(variables) if v.get("goal") is not None]


def holds(problem, y):
    for j, v in enumerate(problem["variables"]):
        if v.get("lo") is not None and y[j] < v["lo"]:
            return False
        if v.get("hi") is not None and y[j] > v["hi"]:
            return False
    for row in problem["constraints"]:
        s = sum(a * y[c] for c, a in row["terms"]) - row.get("rhs", 0)
        sense = row["sense"]
        if (sense == "=" and s != 0) or (sense == "<=" and s > 0) or (sense == ">=" and s < 0):
            return False
        if sense == "even" and (s % 2 != 0 or s < 4):
            return False
    return True


def levels_of(values):
    """Distinct levels, largest first, ties within TIE relative, with counts at or above."""
    out = []
    for f in sorted(values, reverse=True):
        if out and f >= out[-1][0] * (1 - TIE):
            out[-1][1] += 1
        else:
            out.append([f, (out[-1][1] if out else 0) + 1])
    return out


def term(a, name):
    return f"{'+' if a >= 0 else '-'} {abs(a)} {name}"


def write_lp(problem, levels, k, path, at=None):
    """The level-k question as a CPLEX LP file; None when a bound already contradicts it. With
    no levels, the rows and bounds alone (is there any point?). With `at` (the answer), level
    k's count is the answer's own and every variable is fixed at the answer's value: the
    answer is a point of that, so CBC must call it feasible."""
    variables = problem["variables"]
    t1 = levels[0][0] * (1 + TIE) if levels else math.inf
    bounds, general, binary, rows = [], [], [], []
    allowed = {}
    for j, v in enumerate(variables):
        lo, hi = v.get("lo"), v.get("hi")
        if v.get("goal") is not None and levels:
            r = range_at_most(v["goal"], t1, lo, hi)
            if r is None:
                return None  # no point at all under t_1: the answer itself breaks a bound
            lo, hi = r
            allowed[j] = r
        lo_text = "-inf" if lo is None else str(lo)
        hi_text = "+inf" if hi is None else str(hi)
        if at is not None:
            lo_text = hi_text = str(at[j])
        bounds.append(f" {lo_text} <= x{j} <= {hi_text}")
        general.append(f"x{j}")
    for r, row in enumerate(problem["constraints"]):
        lhs = " ".join(term(a, f"x{c}") for c, a in row["terms"])
        rhs = row.get("rhs", 0)
        sense = row["sense"]
        if sense == "even":
            rows.append(f" r{r}: {lhs} - 2 e{r} = {rhs}")
            bounds.append(f" 2 <= e{r} <= +inf")
            general.append(f"e{r}")
        else:
            op = {"=": "=", "<=": "<=", ">=": ">="}[sense]
            rows.append(f" r{r}: {lhs} {op} {rhs}")
    # Counts: level i < k bounds the ratios above t_(i+1); level k the ratios at t_k or above.
    questions = [(levels[i + 1][0] * (1 + TIE), levels[i][1]) for i in range(k - 1)]
    if levels:
        questions.append((levels[k - 1][0] * (1 - TIE), levels[k - 1][1] - (at is None)))
    for q, (threshold, most) in enumerate(questions):
        indicators = []
        for j, (a_all, b_all) in allowed.items():
            g = variables[j]["goal"]
            # Inside: the ratio at most the threshold (t_k's lowered by the tie, so under t_k).
            inside = range_at_most(g, threshold, a_all, b_all)
            if inside == (a_all, b_all):
                continue  # never counted
            z = f"z{q}_{j}"
            indicators.append(z)
            binary.append(z)
            if inside is None:  # always counted
                rows.append(f" c{q}_{j}: {z} = 1")
                continue
            a, b = inside
            if a > a_all:
                rows.append(f" lo{q}_{j}: x{j} {term(a - a_all, z)} >= {a}")
            if b < b_all:
                rows.append(f" hi{q}_{j}: x{j} {term(-(b_all - b), z)} <= {b}")
        if len(indicators) > most:
            rows.append(f" count{q}: " + " ".join(f"+ {z}" for z in indicators) + f" <= {most}")
    if not rows:
        rows.append(" dummy: x0 >= -1e30")
    with open(path, "w") as f:
        f.write("Minimize\n obj: 0 x0\nSubject To\n")
        f.write("\n".join(rows) + "\n")
        f.write("Bounds\n" + "\n".join(bounds) + "\n")
        f.write("General\n " + " ".join(general) + "\n")
        if binary:
            f.write("Binary\n " + " ".join(binary) + "\n")
        f.write("End\n")
    return path


def run_cbc(cbc, lp, seconds, n, preprocess=True):
    sol = lp + ".sol"
    if os.path.exists(sol):
        os.remove(sol)
    options = [] if preprocess else ["preprocess", "off"]
    try:  # CBC reads commands from stdin when an argument fails: never let it wait there
        out = subprocess.run([cbc, lp] + options + ["sec", str(seconds), "solve", "solu", sol],
                             capture_output=True, text=True, stdin=subprocess.DEVNULL,
                             timeout=2 * seconds + 30)
    except subprocess.TimeoutExpired:
        return "undecided", None
    text = out.stdout
    # "Result - Problem proven infeasible" after a search; the LP's own line where its
    # presolve or relaxation ends it before any.
    result = text.split("Result -")[1][:60] if "Result -" in text else text
    if "infeasible" in result.lower():
        return "infeasible", None
    if not os.path.exists(sol):
        return "undecided", None
    y = [0] * n
    with open(sol) as f:
        header = f.readline().lower()
        if "infeasible" in header:
            return "infeasible", None
        if "no integer solution" in header or not (header.startswith("optimal")
                                                    or header.startswith("stopped")):
            return "undecided", None
        for line in f:
            parts = line.split()
            if len(parts) >= 3 and parts[1].startswith("x"):
                y[int(parts[1][1:])] = round(float(parts[2]))
    return "feasible", y


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("problem")
    ap.add_argument("answer")
    ap.add_argument("--levels", type=int, default=3)
    ap.add_argument("--seconds", type=float, default=60)
    ap.add_argument("--cbc", default="cbc")
    args = ap.parse_args()
    try:
        problem = load(args.problem)
        answer = load(args.answer)
        x = answer.get("x") or []
    except (OSError, ValueError, KeyError) as e:
        print(f"bad input: {e}", file=sys.stderr)
        return 4
    variables = problem["variables"]
    if answer.get("status") == "infeasible":
        # The claim is that no point exists at all: CBC on the rows and bounds alone.
        with tempfile.TemporaryDirectory() as tmp:
            lp = write_lp(problem, [], 0, os.path.join(tmp, "rows.lp"))
            status, y = run_cbc(args.cbc, lp, args.seconds, len(variables))
        if status == "infeasible":
            print("infeasible: proved")
            return 0
        if status == "feasible" and holds(problem, y):
            print("infeasible claimed: COUNTEREXAMPLE, a point of every row and bound")
            return 1
        print("infeasible claimed: undecided in the time")
        return 3
    if len(x) != len(variables) or not holds(problem, x):
        print("the answer breaks a row or bound (or has the wrong length)")
        return 1
    ours = goal_ratios(variables, x)
    if not ours:
        print("no goals: nothing to check")
        return 0
    levels = levels_of(ours)
    mine = sorted(ours, reverse=True)

    def beaten(line, y):
        """Whether CBC's point y keeps every row and bound and beats ours (said, with the rank)."""
        theirs = sorted(goal_ratios(variables, y), reverse=True)
        rank = next((r for r in range(len(mine)) if abs(theirs[r] - mine[r]) > TIE * mine[r]),
                    None)
        if holds(problem, y) and rank is not None and theirs[rank] < mine[rank]:
            print(line + f"COUNTEREXAMPLE better from rank {rank + 1}: "
                  f"{theirs[rank]:.9g} vs {mine[rank]:.9g}")
            return True
        return False
    worst = 0
    with tempfile.TemporaryDirectory() as tmp:
        for k in range(1, min(args.levels, len(levels)) + 1):
            lp = write_lp(problem, levels, k, os.path.join(tmp, f"level{k}.lp"))
            if lp is None:
                print(f"level {k}: the answer's bounds contradict themselves")
                return 1
            t, count = levels[k - 1]
            line = f"level {k}: ratio {t:.9g}, {count} ratios at or above: "
            # The same question with the answer's own count at the answer first: "infeasible"
            # there would be an error of this model (its indicators or ranges), not a proof.
            own = write_lp(problem, levels, k, os.path.join(tmp, f"own{k}.lp"), at=x)
            if run_cbc(args.cbc, own, args.seconds, len(variables))[0] == "infeasible":
                print(line + "MODEL ERROR: the answer's own count is called infeasible")
                return 5
            status, y = run_cbc(args.cbc, lp, args.seconds, len(variables))
            if status == "feasible":
                if beaten(line, y):
                    return 1
                # CBC's preprocessing can hand back a point its substitutions made fractional
                # (an even row's helper at 49.5: random-general-local-50-1048, level 14);
                # asked again without it, that question was proved infeasible.
                again, y = run_cbc(args.cbc, lp, args.seconds, len(variables), preprocess=False)
                if again == "infeasible":
                    print(line + "proved (without CBC's preprocessing, whose point did not check)")
                    continue
                if again == "feasible" and beaten(line, y):
                    return 1
                print(line + "CBC's point does not check (treated as undecided)")
                worst = max(worst, 3)
                continue
            print(line + ("proved" if status == "infeasible" else "undecided in the time"))
            if status != "infeasible":
                worst = max(worst, 3)
    return worst


if __name__ == "__main__":
    sys.exit(main())
