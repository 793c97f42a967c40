#!/usr/bin/env python3
"""Writes the sample work cell as binary STL in millimetres (the way CAD exports it): a table, a fixture
on it, a workpiece plate held by the fixture, and a fence. Each part is a set of closed, non-overlapping
boxes, so that ray parity decides inside and outside. Rerun to regenerate; the outputs are committed."""
import struct

QUADS = [(0, 2, 3, 1), (4, 5, 7, 6), (0, 1, 5, 4), (2, 6, 7, 3), (0, 4, 6, 2), (1, 3, 7, 5)]

def box(lo, hi):
    v = [(hi[0] if i & 1 else lo[0], hi[1] if i & 2 else lo[1], hi[2] if i & 4 else lo[2]) for i in range(8)]
    return [(v[q[0]], v[q[1]], v[q[2]]) for q in QUADS] + [(v[q[0]], v[q[2]], v[q[3]]) for q in QUADS]

def write(name, boxes):
    tris = [t for b in boxes for t in box(*b)]
    with open(name, "wb") as f:
        f.write(("wearplace sample cell: " + name).encode().ljust(80, b" "))
        f.write(struct.pack("<I", len(tris)))
        for t in tris:
            f.write(struct.pack("<3f", 0, 0, 0))
            for p in t:
                f.write(struct.pack("<3f", *p))
            f.write(b"\0\0")

# millimetres, cell frame (z up, origin on the floor under the table's centre)
legs = [((x, y, 0), (x + 50, y + 50, 760)) for x in (-600, 550) for y in (-400, 350)]
write("table.stl", [((-600, -400, 760), (600, 400, 800))] + legs)
write("fixture.stl", [((150, -100, 800), (450, 100, 860)), ((170, -80, 860), (190, 80, 900)), ((410, -80, 860), (430, 80, 900))])
write("workpiece.stl", [((160, -110, 900), (440, 110, 908))])
write("fence.stl", [((-1000, 700, 0), (1000, 720, 1800)), ((-1020, -700, 0), (-1000, 720, 1800))])
