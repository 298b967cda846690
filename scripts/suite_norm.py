#!/usr/bin/env python3
"""Prints the difficulty normalisation of world/difficulty_norm.cpp from a suite's index.csv:
per metric the mean and (population) standard deviation over the rooms, and the quintiles of
the difficulty index as the bin edges.

usage: python3 scripts/suite_norm.py data/maps/suite/index.csv
"""
import csv
import statistics
import sys

METRICS = ["closest_obstacle_m", "visibility_m", "dispersion", "characteristic_dimension_m", "tortuosity",
           "path_length_m", "narrowest_passage_m", "gates", "turning_rad"]
SIGNS = [-1, -1, +1, -1, +1, +1, -1, +1, +1]


def quantile(sorted_values, q):
    """Linear interpolation between order statistics (numpy's default)."""
    pos = q * (len(sorted_values) - 1)
    lo = int(pos)
    hi = min(lo + 1, len(sorted_values) - 1)
    return sorted_values[lo] + (pos - lo) * (sorted_values[hi] - sorted_values[lo])


def main():
    if len(sys.argv) != 2:
        sys.exit(__doc__.strip().splitlines()[-1])
    with open(sys.argv[1], newline="") as f:
        rows = list(csv.DictReader(f))
    if not rows:
        sys.exit(f"{sys.argv[1]}: no rooms")
    for name, sign in zip(METRICS, SIGNS):
        values = [float(r[name]) for r in rows]
        print(f"      {{{sign:+d}, {statistics.fmean(values):.6f}, {statistics.pstdev(values):.6f}}},  // {name}")
    index = sorted(float(r["difficulty"]) for r in rows)
    edges = ", ".join(f"{quantile(index, k / 5):.6f}" for k in range(1, 5))
    print(f"  edges: {{{edges}}}")


if __name__ == "__main__":
    main()
