"""stride.read and stride.series against the tools (run by ctest with Debian's python3).

Data: one frame of every payload type (formats/README.md's examples, made binary by `frames
cat`) and a short `simulate --hold` record; each also zstd-compressed. The independent truth is
what the C++ tools print: `frames cat --json` (every value, parsed by Python's json) and
`frames csv`.
"""
import csv
import io
import json
import math
import os
import pathlib
import subprocess
import sys
import tempfile
import unittest

import numpy as np

import stride

FRAMES = os.environ["FRAMES"]
SIMULATE = os.environ["SIMULATE"]
SOURCE = pathlib.Path(os.environ["STRIDE_SOURCE_DIR"])

SCENARIO = """robot:
  urdf: {robots}/anymal_class.urdf
  config: {robots}/anymal_class.yaml
terrain:
  center: [0.5, 0.0]
  size: [3.0, 2.0]
  friction: 0.9
  features: [{{step: {{x: 1.0, height: 0.1}}}}]
  friction_regions: [{{region: {{x: [1.5, .inf]}}, friction: 0.4}}]
sensor: {{width: 16, height: 12}}
commands: [{{t: 0.05, v_x: 0.2, gait: trot}}]
duration: 0.2
seed: 3
"""


def run(*args, stdin=None):
    return subprocess.run(args, input=stdin, capture_output=True, check=True).stdout


class Reader(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory()
        tmp = pathlib.Path(cls.tmp.name)
        examples = [line for line in (SOURCE / "formats/README.md").read_text().splitlines()
                    if line.startswith("{")]
        cls.examples_json = tmp / "examples.jsonl"
        cls.examples_json.write_text("\n".join(examples) + "\n")
        cls.examples = tmp / "examples.strd"
        cls.examples.write_bytes(run(FRAMES, "cat", str(cls.examples_json)))
        scenario = tmp / "scenario.yaml"
        scenario.write_text(SCENARIO.format(robots=SOURCE / "examples/robots"))
        cls.record = tmp / "record.strd"
        run(SIMULATE, "--scenario", str(scenario), "--hold", "--record", str(cls.record))
        # The golden stream of delta frames (tests/io/data, lib/io's format test): maps that
        # moved, of two sources and two resolutions, and clouds.
        cls.deltas = SOURCE / "tests/io/data/delta-frames.strd"
        cls.binaries = [cls.examples, cls.record, cls.deltas]
        try:
            import zstandard
        except ImportError:
            cls.compressed = None
        else:
            cls.compressed = tmp / "record.strd.zst"
            cls.compressed.write_bytes(zstandard.ZstdCompressor().compress(
                cls.record.read_bytes()))

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    def assertMatches(self, raw, value, where):
        """Every value of a `frames cat --json` frame is the same in stride's frame."""
        if isinstance(raw, dict):
            self.assertIsInstance(value, dict, where)
            for key, item in raw.items():
                self.assertIn(key, value, where)
                self.assertMatches(item, value[key], f"{where}.{key}")
        elif isinstance(raw, list):
            if isinstance(value, np.ndarray):
                np.testing.assert_array_equal(value, np.array(raw, value.dtype), err_msg=where)
            else:
                self.assertEqual(len(raw), len(value), where)
                for i, (a, b) in enumerate(zip(raw, value)):
                    self.assertMatches(a, b, f"{where}[{i}]")
        elif isinstance(raw, float) and math.isnan(raw):
            self.assertTrue(math.isnan(value), where)
        else:
            self.assertEqual(raw, value, where)
            self.assertEqual(type(raw) is bool, type(value) is bool, where)

    def test_read_gives_the_frames_and_values_of_frames_cat_json(self):
        for path in self.binaries:
            printed = [json.loads(line) for line in run(FRAMES, "cat", "--json", str(path))
                       .decode().splitlines()]
            frames = list(stride.read(path))
            self.assertEqual(len(frames), len(printed), path)
            for i, (raw, f) in enumerate(zip(printed, frames)):
                for key in ("version", "stamp", "seq", "source", "compute_time",
                            "payload_type"):
                    self.assertEqual(raw[key], getattr(f, key), f"{path.name}[{i}].{key}")
                self.assertMatches(raw["payload"], f.payload, f"{path.name}[{i}].payload")

    def test_every_payload_type_and_the_terrain(self):
        types = {f.payload_type for f in stride.read(self.examples)}
        self.assertEqual(types, set(stride._reader._PAYLOAD_NAMES))
        terrain = [f for f in stride.read(self.record) if f.payload_type == "Terrain"]
        self.assertEqual(len(terrain), 1)
        t = terrain[0].payload
        heights = t["heights"].reshape(t["ny"], t["nx"])  # ix fastest
        x = t["origin"]["x"] + t["resolution"] * np.arange(t["nx"])
        np.testing.assert_array_equal(heights[0], np.where(x >= 1.0 - 1e-9, 0.1, 0.0)
                                      .astype(np.float32))
        self.assertEqual([r["friction"] for r in t["friction_regions"]], [0.4])

    def test_json_lines_and_compressed_records_read_the_same(self):
        pairs = [(self.examples, self.examples_json)]
        if self.compressed is not None:
            pairs.append((self.record, self.compressed))
        json_record = self.record.with_suffix(".jsonl")
        json_record.write_bytes(run(FRAMES, "cat", "--json", str(self.record)))
        pairs.append((self.record, json_record))
        for a, b in pairs:
            fa, fb = list(stride.read(a)), list(stride.read(b))
            self.assertEqual(len(fa), len(fb), b)
            for x, y in zip(fa, fb):
                self.assertEqual((x.stamp, x.seq, x.payload_type), (y.stamp, y.seq, y.payload_type))
                self.assertMatches(_plain(x.payload), y.payload, f"{b.name}: {y!r}")

    def test_series_matches_frames_csv(self):
        cases = [("RobotState", ["base_pose.position.x", "base_pose.orientation.w",
                                 "feet[2].force.z", "feet[1].contact", "joint_position[3]",
                                 "feet[7].position.x"]),
                 ("PointCloud", ["sensor_pose.position.z", "noise.k"])]
        for payload_type, fields in cases:
            table = list(csv.DictReader(io.StringIO(run(
                FRAMES, "csv", "--type", payload_type, "--fields", ",".join(fields),
                str(self.record)).decode())))
            self.assertGreater(len(table), 0)
            for field in fields:
                stamps, values = stride.series(self.record, payload_type, field)
                np.testing.assert_array_equal(stamps, [float(r["stamp"]) for r in table])
                expected = [float(r[field]) if r[field] != "" else math.nan for r in table]
                np.testing.assert_array_equal(values, expected, err_msg=field)
        _, status = stride.series(self.examples, "Footholds", "solve.status")
        self.assertEqual(list(status), ["Optimal"])

    def test_the_fig_6_5_example_draws_a_png(self):
        png = pathlib.Path(self.tmp.name) / "com.png"
        subprocess.run([sys.executable, str(SOURCE / "examples/python/com.py"), str(self.record),
                        str(png)], check=True, env=dict(os.environ, MPLBACKEND="Agg"))
        self.assertEqual(png.read_bytes()[:8], b"\x89PNG\r\n\x1a\n")

    def test_bad_paths_and_streams(self):
        with self.assertRaisesRegex(ValueError, "RobotState has no field 'base'"):
            stride.series(self.record, "RobotState", "base.x")
        with self.assertRaisesRegex(ValueError, "unknown payload type"):
            stride.series(self.record, "Robot", "x")
        data = self.examples.read_bytes()  # a plain stream (frames cat's stdout)
        bad = pathlib.Path(self.tmp.name) / "bad.strd"
        bad.write_bytes(data[: len(data) - 3])
        with self.assertRaisesRegex(stride.FormatError, "stream ends after"):
            list(stride.read(bad))
        bad.write_bytes(data[:4] + b"\0\0\0\0XXXX" + data[12:])
        with self.assertRaisesRegex(stride.FormatError, "frame 0 at byte 0: file identifier"):
            list(stride.read(bad))
        # A delta frame's CRC-32 (the last trailer byte of the first map, frame 2), and the
        # first map dropped (the next one's reference is missing).
        data = bytearray(self.deltas.read_bytes())
        starts, at = [], 0
        while at < len(data):
            starts.append(at)
            at += 4 + int.from_bytes(data[at:at + 4], "little")
        corrupt = bytearray(data)
        corrupt[starts[3] - 1] ^= 0x01
        bad.write_bytes(bytes(corrupt))
        with self.assertRaisesRegex(stride.FormatError,
                                    f"frame 2 at byte {starts[2]}: delta frame: the restored "
                                    "map's CRC-32"):
            list(stride.read(bad))
        bad.write_bytes(bytes(data[:starts[2]] + data[starts[3]:]))
        with self.assertRaisesRegex(stride.FormatError, "not the previous map"):
            list(stride.read(bad))


def _plain(value):
    """A decoded payload as JSON would give it (numpy arrays as lists)."""
    if isinstance(value, dict):
        return {k: _plain(v) for k, v in value.items()}
    if isinstance(value, np.ndarray):
        return value.tolist()
    if isinstance(value, list):
        return [_plain(v) for v in value]
    return value


if __name__ == "__main__":
    unittest.main()
