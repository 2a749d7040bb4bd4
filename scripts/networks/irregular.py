#!/usr/bin/env python3
"""Writes the plain-XML nodes and edges of an irregular town for netconvert.

A jittered grid with missing blocks, one-way streets (30 %), a three-lane 70 km/h arterial and a
six-node roundabout ring at the centre: the shapes a regular netgenerate grid lacks. The same seed
gives the same town.

    irregular.py --seed 11 --out DIR   # DIR/irregular.nod.xml, DIR/irregular.edg.xml
"""
import argparse
import math
import os
import random


def town(seed):
    rng = random.Random(seed)
    nx, ny, dx, dy = 9, 8, 200.0, 170.0
    centre = (4, 4)  # replaced by the roundabout
    nodes, edges = [], []

    def name(i, j):
        return f"n{i}_{j}"

    def street(a, b, lanes=1, speed=13.89, oneway=False):
        edges.append((f"{a}to{b}", a, b, lanes, speed))
        if not oneway:
            edges.append((f"{b}to{a}", b, a, lanes, speed))

    for i in range(nx):
        for j in range(ny):
            if (i, j) != centre:
                nodes.append((name(i, j), i * dx + rng.uniform(-50, 50), j * dy + rng.uniform(-45, 45)))
    radius = 45.0
    for k in range(6):
        a = 2 * math.pi * k / 6
        nodes.append((f"r{k}", centre[0] * dx + radius * math.cos(a), centre[1] * dy + radius * math.sin(a)))
        edges.append((f"ring{k}", f"r{k}", f"r{(k + 1) % 6}", 1, 8.33))
    for (i, j), ring_node in {(5, 4): "r0", (4, 5): "r1", (3, 4): "r3", (4, 3): "r4"}.items():
        street(name(i, j), ring_node)
    for i in range(nx):
        for j in range(ny):
            if (i, j) == centre:
                continue
            for di, dj in ((1, 0), (0, 1)):
                a, b = (i, j), (i + di, j + dj)
                if b[0] >= nx or b[1] >= ny or b == centre or rng.random() < 0.08:
                    continue
                if dj == 0 and j == 2:
                    street(name(*a), name(*b), lanes=3, speed=19.44)
                elif rng.random() < 0.3:
                    if rng.random() < 0.5:
                        a, b = b, a
                    street(name(*a), name(*b), oneway=True)
                else:
                    street(name(*a), name(*b), lanes=rng.choice([1, 1, 2]))
    return nodes, edges


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--seed", type=int, default=11)
    parser.add_argument("--out", required=True)
    args = parser.parse_args()
    nodes, edges = town(args.seed)
    with open(os.path.join(args.out, "irregular.nod.xml"), "w") as f:
        f.write("<nodes>\n")
        for n, x, y in nodes:
            f.write(f'  <node id="{n}" x="{x:.1f}" y="{y:.1f}" type="priority"/>\n')
        f.write("</nodes>\n")
    with open(os.path.join(args.out, "irregular.edg.xml"), "w") as f:
        f.write("<edges>\n")
        for e, a, b, lanes, speed in edges:
            f.write(f'  <edge id="{e}" from="{a}" to="{b}" numLanes="{lanes}" speed="{speed}"/>\n')
        f.write("</edges>\n")


if __name__ == "__main__":
    main()
