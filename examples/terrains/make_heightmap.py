#!/usr/bin/env python3
"""Writes heightmap.png, the 16-bit terrain of examples/scenarios/heightmap.yaml.

Python's standard library only (zlib, struct), so anyone can regenerate the committed file:
    python3 examples/terrains/make_heightmap.py   # writes examples/terrains/heightmap.png
Seeded variations of the same terrain (the terrain suite's heightmap family, make_suite.py):
    python3 examples/terrains/make_heightmap.py --seed N --out FILE
move the mound (+-0.3 m in x and y) and vary its height (6-10 cm), the platform's height
(10-14 cm) and the ripples' phase; variation(seed) says exactly how.

Convention (grid_map's image convention, as lib/sim reads it): seen from above with x of W up and
y of W left, so row 0 is the +x edge and column 0 the +y edge. 0.02 m per pixel, 200 rows x 150
columns = 4 m along x by 3 m along y, centred at (2.5, 0); pixel value v is the height
0.3 m * v / 65535.

The terrain, as a function of W coordinates (m), is height(x, y) below: flat start for x < 1, a
smooth 8 cm mound around (1.8, 0.4), a 12 cm platform over 2.6 <= x < 3.4, |y| < 1, and 2 cm
ripples beyond x = 3.6.
"""
import argparse
import math
import os
import random
import struct
import zlib

RESOLUTION = 0.02
ROWS, COLS = 200, 150
CENTER = (2.5, 0.0)
MAX_HEIGHT = 0.3


# The committed heightmap.png; variation(seed) changes these.
DEFAULT = {"mound_x": 1.8, "mound_y": 0.4, "mound_height": 0.08, "platform_height": 0.12,
           "ripple_phase": 0.0}


def variation(seed):
    rng = random.Random("heightmap/%d" % seed)
    return {"mound_x": 1.8 + rng.uniform(-0.3, 0.3), "mound_y": 0.4 + rng.uniform(-0.3, 0.3),
            "mound_height": rng.uniform(0.06, 0.10), "platform_height": rng.uniform(0.10, 0.14),
            "ripple_phase": rng.uniform(0.0, 2 * math.pi)}


def height(x, y, v=DEFAULT):
    h = 0.0
    if x >= 1.0:
        h += v["mound_height"] * math.exp(-((x - v["mound_x"]) ** 2 + (y - v["mound_y"]) ** 2) /
                                          0.15)
    if 2.6 <= x < 3.4 and abs(y) < 1.0:
        h += v["platform_height"]
    if x >= 3.6:
        h += 0.01 * (1.0 + math.sin(2 * math.pi * (x - 3.6) / 0.4 + v["ripple_phase"]) *
                     math.cos(2 * math.pi * y / 0.6))
    return h


def pixel_centre(row, col):
    return (CENTER[0] + (ROWS / 2 - row - 0.5) * RESOLUTION,
            CENTER[1] + (COLS / 2 - col - 0.5) * RESOLUTION)


def png_chunk(kind, data):
    return (struct.pack(">I", len(data)) + kind + data +
            struct.pack(">I", zlib.crc32(kind + data) & 0xFFFFFFFF))


def write(out, v=DEFAULT):
    raw = bytearray()
    for row in range(ROWS):
        raw.append(0)  # filter type: none
        for col in range(COLS):
            x, y = pixel_centre(row, col)
            value = round(min(max(height(x, y, v) / MAX_HEIGHT, 0.0), 1.0) * 65535)
            raw += struct.pack(">H", value)
    header = struct.pack(">IIBBBBB", COLS, ROWS, 16, 0, 0, 0, 0)  # 16-bit greyscale
    png = (b"\x89PNG\r\n\x1a\n" + png_chunk(b"IHDR", header) +
           png_chunk(b"IDAT", zlib.compress(bytes(raw), 9)) + png_chunk(b"IEND", b""))
    with open(out, "wb") as f:
        f.write(png)


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--seed", type=int, help="a seeded variation instead of the committed map")
    p.add_argument("--out", help="output file (default: heightmap.png next to this script)")
    a = p.parse_args()
    out = a.out or os.path.join(os.path.dirname(os.path.abspath(__file__)), "heightmap.png")
    write(out, DEFAULT if a.seed is None else variation(a.seed))


if __name__ == "__main__":
    main()
