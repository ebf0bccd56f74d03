#!/usr/bin/env python3
# Copyright (c) 2026 The Mesh_backtracking project.
# SPDX-License-Identifier: GPL-3.0-or-later
#
# The same mesh with its cells in another order, to measure how much a result depends on the
# order of the input (the noise of a comparison between two versions):
#
#   shuffle_medit.py IN.mesh OUT.mesh SEED
#
# permutes the Tetrahedra section of a MEDIT file and turns the vertices of each tetrahedron by a
# random even permutation (the orientation is kept); every other section is copied as it is.
import random
import sys

EVEN = [(0, 1, 2, 3), (1, 2, 0, 3), (2, 0, 1, 3), (0, 2, 3, 1), (0, 3, 1, 2), (1, 0, 3, 2),
        (2, 3, 0, 1), (3, 2, 1, 0), (1, 3, 2, 0), (2, 1, 3, 0), (3, 0, 2, 1), (3, 1, 0, 2)]


def main():
    if len(sys.argv) != 4:
        sys.exit("usage: shuffle_medit.py IN.mesh OUT.mesh SEED")
    source, target, seed = sys.argv[1], sys.argv[2], int(sys.argv[3])
    rnd = random.Random(seed)
    lines = open(source).read().split('\n')
    out = []
    i = 0
    while i < len(lines):
        line = lines[i]
        if line.strip().lower() == 'tetrahedra':
            n = int(lines[i + 1].split()[0])
            rows = [r.split() for r in lines[i + 2:i + 2 + n]]
            if len(rows) != n or any(len(r) != 5 for r in rows):
                sys.exit(f"{source}: a Tetrahedra section of {n} lines of 4 vertices and a reference expected")
            rnd.shuffle(rows)
            out += [line, lines[i + 1]]
            for r in rows:
                p = rnd.choice(EVEN)
                out.append(' '.join([r[p[0]], r[p[1]], r[p[2]], r[p[3]], r[4]]))
            i += 2 + n
            continue
        out.append(line)
        i += 1
    with open(target, 'w') as f:
        f.write('\n'.join(out))


if __name__ == '__main__':
    main()
