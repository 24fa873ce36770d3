#!/usr/bin/python3
"""Writes the scenarios of the terrain benchmark suite: one simulate(1) scenario per cell
(family x difficulty) and seed, and a table of them.

    /usr/bin/python3 examples/terrains/make_suite.py --seeds 20 --out DIR [--families a,b]
        [--cells family:difficulty,...] [--list]

Writes DIR/scenarios/<family>-<difficulty>-j<seed>.yaml, DIR/terrains/ (the heightmap family's
PNGs) and DIR/cells.tsv (file, family, difficulty, seed; one line per scenario). Python's
standard library only. examples/pipelines/terrain-suite.sh runs them; README.md ("The terrain
benchmark suite") describes the families.

Each scenario is the family's terrain at its difficulty; the seed varies, reproducibly (the
same family, difficulty and seed give the same file):
  - the terrain's placement along x, uniform in +-10 cm (every feature moves together);
  - the start pose: x and y uniform in +-5 cm, yaw uniform in +-5 degrees;
  - a rough overlay over the whole terrain (smooth value noise of 1 cm amplitude, 0.3 m
    wavelength, its own seed), so that no two seeds see the same ground;
  - simulate's seed (the sensor noise).
The robot, its controller config (friction coefficient included: the friction family changes
only the ground) and the gait are the project's ANYmal-class example.
"""
import argparse
import math
import os
import random
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
EXAMPLES = os.path.dirname(HERE)
ROBOT_URDF = os.path.join(EXAMPLES, "robots", "anymal_class.urdf")
ROBOT_CONFIG = os.path.join(EXAMPLES, "robots", "anymal_class.yaml")

PLACEMENT_JITTER = 0.10  # m, terrain placement along x
START_JITTER = 0.05  # m, start x and y
YAW_JITTER = math.radians(5.0)  # rad, start yaw
OVERLAY_AMPLITUDE = 0.01  # m, the rough overlay (<= 1 cm)
OVERLAY_WAVELENGTH = 0.3  # m

# family -> (difficulties, unit). Difficulty labels are the cell names' second part.
FAMILIES = {
    "step-up-down": ([5, 10, 15, 20, 25], "cm"),
    "step-down": ([5, 10, 15, 20, 25], "cm"),
    "stairs-up": ([8, 11, 14, 17, 20], "cm"),
    "stairs-down": ([8, 11, 14, 17, 20], "cm"),
    "gap": ([5, 10, 15, 20, 25, 30], "cm"),
    "stepping-stones": ([25], "cm"),
    "incline-up": ([5, 10, 15, 20, 25], "deg"),
    "incline-down": ([5, 10, 15, 20, 25], "deg"),
    "rough": ([2, 4, 6, 8], "cm"),
    "slanted-step": ([15, 30], "deg"),
    "heightmap": ([0], "map"),
    "friction": ([0.3, 0.5, 0.7], "mu"),
    "push": ([5, 10, 15, 20, 25], "Ns"),
}


def label(value, unit):
    if unit == "mu":
        return "mu%g" % value
    if unit == "map":
        return "seeded"
    return "%g%s" % (value, unit)


def yaml_list(values):
    return "[" + ", ".join(num(v) for v in values) + "]"


def num(v):
    if v == math.inf:
        return ".inf"
    if v == -math.inf:
        return "-.inf"
    return "%.6g" % v


def trot(v_x, until):
    """Stand for 1 s, trot at v_x, stand for the last second."""
    return [(0.0, 0.0, "stand"), (1.0, v_x, "trot"), (until - 1.0, 0.0, "stand")]


def cell(family, value, rng, seed, out):
    """The terrain features, extra keys and schedule of one cell. dx: the placement jitter."""
    dx = rng.uniform(-PLACEMENT_JITTER, PLACEMENT_JITTER)
    x0 = 1.0 + dx  # where the feature starts
    features = []  # YAML flow mappings, one per item
    friction_regions = []
    pushes = []
    duration, v_x, goal_x = 16.0, 0.25, 3.0
    center, size = (2.0, 0.0), (8.0, 4.0)
    if family == "step-up-down":
        h = value / 100.0
        features.append("step: {x: %s, height: %s, length: 1.2}" % (num(x0), num(h)))
    elif family == "step-down":
        h = value / 100.0
        features.append("flat: {height: %s}" % num(h))
        features.append("step: {x: %s, height: %s}" % (num(x0), num(-h)))
        duration, goal_x = 12.0, 2.0
    elif family in ("stairs-up", "stairs-down"):
        rise, run, count = value / 100.0, 0.29, 5
        duration, v_x, goal_x = 20.0, 0.2, 3.0
        center, size = (2.5, 0.0), (9.0, 4.0)
        if family == "stairs-up":
            features.append("stairs: {x: %s, rise: %s, run: %s, count: %d}" %
                            (num(x0), num(rise), num(run), count))
        else:
            features.append("flat: {height: %s}" % num(count * rise))
            features.append("stairs: {x: %s, rise: %s, run: %s, count: %d}" %
                            (num(x0), num(-rise), num(run), count))
    elif family == "gap":
        w = value / 100.0
        x_gap = 1.5 + dx
        features.append("gap: {x: %s, width: %s, depth: 1.0}" % (num(x_gap), num(w)))
        duration, goal_x = 16.0, x_gap + w + 0.8
    elif family == "stepping-stones":
        stone, pitch = value / 100.0, 0.35
        # Six rows of stones from x0, the ground between them 0.5 m lower; flat beyond.
        x1 = x0 + 6 * pitch
        features.append("stepping_stones: {stone: %s, spacing: %s, depth: 0.5}" %
                        (num(stone), num(pitch)))
        features[-1] = "%s\n      region: {x: %s, y: [-0.875, 0.875]}" % (
            features[-1], yaml_list([x0, x1]))
        duration, goal_x = 20.0, x1 + 0.5
    elif family in ("incline-up", "incline-down"):
        a = math.radians(value)
        length = 2.0
        duration, goal_x = 18.0, x0 + length + 0.5
        sign = 1.0 if family == "incline-up" else -1.0
        if family == "incline-down":
            features.append("flat: {height: %s}" % num(length * math.tan(a)))
        features.append("slope: {x: %s, angle: %s, from: 0, to: %s}" %
                        (num(x0), num(sign * a), num(length)))
        # The whole incline in the heightfield's range: 2 m at 25 degrees is 0.93 m of height.
        center, size = (2.5, 0.0), (9.0, 4.0)
    elif family == "rough":
        amp = value / 100.0
        features.append("rough: {amplitude: %s, wavelength: 0.4, seed: %d}\n"
                        "      region: {x: [%s, .inf]}" % (num(amp), 1000 + seed, num(x0 - 0.2)))
    elif family == "slanted-step":
        features.append("slanted_step: {x: %s, angle: %s, height: 0.14, length: 1.2}" %
                        (num(x0), num(math.radians(value))))
    elif family == "heightmap":
        png = os.path.join(out, "terrains", "heightmap-j%d.png" % seed)
        os.makedirs(os.path.dirname(png), exist_ok=True)
        sys.path.insert(0, HERE)
        import make_heightmap  # noqa: E402 (next to this file)
        make_heightmap.write(png, make_heightmap.variation(seed))
        features.append("heightmap: {file: %s, resolution: 0.02, min_height: 0.0, "
                        "max_height: 0.3, center: [%s, 0.0]}" % (png, num(2.5 + dx)))
        center, size = (2.5, 0.0), (7.0, 4.0)
        duration, goal_x = 18.0, 4.0
    elif family == "friction":
        features.append("flat: {height: 0.0}")
        friction_regions.append((x0, x0 + 1.5, value))
        duration, v_x, goal_x = 14.0, 0.3, 3.0
    elif family == "push":
        features.append("flat: {height: 0.0}")
        # Lateral, while trotting; the side and the instant (within one gait cycle) vary.
        side = 1.0 if rng.random() < 0.5 else -1.0
        pushes.append((5.0 + rng.uniform(0.0, 0.8), float(value), side))
        duration, v_x, goal_x = 12.0, 0.3, 2.0
    else:
        raise ValueError(family)
    return dict(features=features, friction_regions=friction_regions, pushes=pushes,
                duration=duration, v_x=v_x, goal_x=goal_x, center=center, size=size)


def scenario(family, value, unit, seed, out):
    rng = random.Random("%s/%s/%d" % (family, value, seed))
    c = cell(family, value, rng, seed, out)
    sx = rng.uniform(-START_JITTER, START_JITTER)
    sy = rng.uniform(-START_JITTER, START_JITTER)
    yaw = rng.uniform(-YAW_JITTER, YAW_JITTER)
    overlay_seed = rng.randrange(1, 1 << 30)
    name = "%s-%s" % (family, label(value, unit))
    lines = [
        "# Terrain suite cell %s, seed %d (examples/terrains/make_suite.py; do not edit)." %
        (name, seed),
        "robot:",
        "  urdf: %s" % ROBOT_URDF,
        "  config: %s" % ROBOT_CONFIG,
        "  position: %s" % yaml_list([sx, sy]),
        "  yaw: %s" % num(yaw),
        "terrain:",
        "  center: %s" % yaml_list(c["center"]),
        "  size: %s" % yaml_list(c["size"]),
        "  resolution: 0.01",
        "  friction: 0.8",
        "  features:",
    ]
    for f in c["features"]:
        lines.append("    - " + f)
    lines.append("    - rough: {amplitude: %s, wavelength: %s, seed: %d}" %
                 (num(OVERLAY_AMPLITUDE), num(OVERLAY_WAVELENGTH), overlay_seed))
    if c["friction_regions"]:
        lines.append("  friction_regions:")
        for x_min, x_max, mu in c["friction_regions"]:
            lines.append("    - {region: {x: %s}, friction: %s}" %
                         (yaml_list([x_min, x_max]), num(mu)))
    lines += [
        "sensor:",
        "  rate: 20",
        "rates: {physics: 1200, control: 400}",
        "commands:",
    ]
    for t, v, gait in trot(c["v_x"], c["duration"]):
        lines.append("  - {t: %s, v_x: %s, gait: %s}" % (num(t), num(v), gait))
    if c["pushes"]:
        lines.append("pushes:")
        for t, impulse, side in c["pushes"]:
            lines.append("  - {t: %s, impulse: %s, direction: [0.0, %s, 0.0]}" %
                         (num(t), num(impulse), num(side)))
    lines += [
        "duration: %s" % num(c["duration"]),
        "seed: %d" % seed,
        "goal: {x: [%s, .inf]}" % num(c["goal_x"]),
    ]
    return name, "\n".join(lines) + "\n"


def parse_cells(text):
    cells = []
    for item in text.split(","):
        family, _, difficulty = item.partition(":")
        if family not in FAMILIES:
            raise SystemExit("make_suite.py: unknown family %s (known: %s)" %
                             (family, ", ".join(FAMILIES)))
        values, unit = FAMILIES[family]
        matches = [v for v in values if label(v, unit) == difficulty or "%g" % v == difficulty]
        if not matches:
            raise SystemExit("make_suite.py: %s has no difficulty %s (known: %s)" %
                             (family, difficulty, ", ".join(label(v, unit) for v in values)))
        cells.append((family, matches[0]))
    return cells


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--seeds", type=int, default=20, help="seeds 1..N (default 20)")
    p.add_argument("--seed-list", help="seeds, e.g. '3,7' (instead of --seeds)")
    p.add_argument("--families", help="comma-separated families (default: all)")
    p.add_argument("--cells", help="comma-separated family:difficulty cells, e.g. "
                   "step-up-down:20cm,gap:15 (instead of --families)")
    p.add_argument("--out", help="output folder")
    p.add_argument("--list", action="store_true", help="print the families and difficulties")
    a = p.parse_args()
    if a.list:
        for family, (values, unit) in FAMILIES.items():
            print("%s\t%s" % (family, " ".join(label(v, unit) for v in values)))
        return
    if not a.out:
        p.error("--out is required")
    if a.cells:
        cells = parse_cells(a.cells)
    else:
        families = a.families.split(",") if a.families else list(FAMILIES)
        for f in families:
            if f not in FAMILIES:
                p.error("unknown family %s (known: %s)" % (f, ", ".join(FAMILIES)))
        cells = [(f, v) for f in families for v in FAMILIES[f][0]]
    seeds = ([int(s) for s in a.seed_list.replace(",", " ").split()] if a.seed_list
             else list(range(1, a.seeds + 1)))
    os.makedirs(os.path.join(a.out, "scenarios"), exist_ok=True)
    out = os.path.abspath(a.out)
    with open(os.path.join(out, "cells.tsv"), "w") as table:
        table.write("file\tfamily\tdifficulty\tseed\n")
        for family, value in cells:
            unit = FAMILIES[family][1]
            for seed in seeds:
                name, text = scenario(family, value, unit, seed, out)
                path = os.path.join(out, "scenarios", "%s-j%d.yaml" % (name, seed))
                with open(path, "w") as f:
                    f.write(text)
                table.write("%s\t%s\t%s\t%d\n" % (path, family, label(value, unit), seed))


if __name__ == "__main__":
    main()
