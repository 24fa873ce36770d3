"""Read stride records and streams from Python.

    import stride
    for f in stride.read("run.strd"):
        if f.payload_type == "RobotState":
            print(f.stamp, f.payload["base_pose"]["position"]["x"])
    t, x = stride.series("run.strd", "RobotState", "base_pose.position.x")
    stride.evaluate(plan.payload["trajectory"], t)   # a PiecewisePolynomial at time t

Reads what the tools write: size-prefixed binary FlatBuffers, JSON Lines (`frames cat
--json`), either of them zstd-compressed (detected by the zstd magic; needs python3-zstandard).
The binary frames are read through the classes `flatc --python` generates from
formats/frame.fbs (module stride.fb); formats/README.md documents every field.
"""
from ._poly import evaluate
from ._reader import Frame, FormatError, frames_of, read, series

__all__ = ["Frame", "FormatError", "evaluate", "frames_of", "read", "series"]
