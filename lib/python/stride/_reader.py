"""Framing, encoding detection and the walk from FlatBuffers (or JSON) into Python values.

A payload becomes a dict with every field of its table (formats/README.md): scalars (their
default when absent), enums by name, strings (None when absent), structs and tables as dicts
(None when absent), vectors of numbers as numpy arrays of the schema's type (empty when
absent), other vectors as lists. Binary and JSON Lines give the same values.

The binary frames are read through the classes `flatc --python` generates (stride.fb); this
module only knows which accessor to call for which field, from stride._schema (generated from
formats/frame.fbs at build time). It checks the framing (length prefix, file identifier) but,
unlike the tools, does not verify the FlatBuffers themselves: Python's flatbuffers package has
no verifier. Pass untrusted streams through `frames cat` first.
"""
import importlib
import json
import re
import struct

import numpy as np

from ._schema import SCHEMA

ZSTD_MAGIC = b"\x28\xb5\x2f\xfd"
FILE_IDENTIFIER = b"STRD"
DELTA_IDENTIFIER = b"STRX"  # a delta frame of a record (formats/README.md, "Delta frames")
_NO_REFERENCE = (1 << 64) - 1
_UNKNOWN_WORD = 0x7fc00000
MAX_FRAME_SIZE = 256 << 20  # the tools' default --max-frame-size

_DTYPES = {
    "bool": np.bool_, "byte": np.int8, "ubyte": np.uint8, "short": np.int16,
    "ushort": np.uint16, "int": np.int32, "uint": np.uint32, "long": np.int64,
    "ulong": np.uint64, "float": np.float32, "double": np.float64, "int8": np.int8,
    "uint8": np.uint8, "int16": np.int16, "uint16": np.uint16, "int32": np.int32,
    "uint32": np.uint32, "int64": np.int64, "uint64": np.uint64, "float32": np.float32,
    "float64": np.float64,
}
_ENUM_NAMES = {name: [f[0] for f in t["fields"]] for name, t in SCHEMA.items()
               if t["kind"] == "enum"}
_PAYLOAD_NAMES = [f[0] for f in SCHEMA["Payload"]["fields"]]  # union value 1, 2, ...


class FormatError(ValueError):
    """A stream that is not a stride stream (the message names the frame and byte offset)."""


def _camel(name):
    return "".join(part[:1].upper() + part[1:] for part in name.split("_"))


_classes = {}


def _class(type_name):
    cls = _classes.get(type_name)
    if cls is None:
        module = importlib.import_module("stride.fb." + type_name)
        cls = _classes[type_name] = getattr(module, type_name)
    return cls


def _kind(type_name):
    return SCHEMA[type_name]["kind"] if type_name in SCHEMA else "scalar"


# --- binary: generated classes -> Python values ------------------------------------------------

def _from_binary(obj, type_name):
    """A table or struct object of the generated classes as a dict."""
    in_struct = _kind(type_name) == "struct"
    out = {}
    for name, ftype, _ in SCHEMA[type_name]["fields"]:
        accessor = getattr(obj, _camel(name))
        if ftype.startswith("["):
            element = ftype[1:-1]
            if element in _DTYPES:
                values = getattr(obj, _camel(name) + "AsNumpy")()
                # The generated code returns 0 for an absent vector.
                out[name] = (np.empty(0, _DTYPES[element]) if isinstance(values, int)
                             else values)
                continue
            n = getattr(obj, _camel(name) + "Length")()
            if element == "string":
                out[name] = [accessor(j).decode("utf-8") for j in range(n)]
            elif _kind(element) == "enum":
                out[name] = [_ENUM_NAMES[element][accessor(j)] for j in range(n)]
            else:
                out[name] = [_from_binary(accessor(j), element) for j in range(n)]
        elif ftype in _DTYPES:
            out[name] = accessor()
        elif ftype == "string":
            s = accessor()
            out[name] = None if s is None else s.decode("utf-8")
        elif _kind(ftype) == "enum":
            out[name] = _ENUM_NAMES[ftype][accessor()]
        elif _kind(ftype) == "struct" and in_struct:
            out[name] = _from_binary(accessor(_class(ftype)()), ftype)
        else:  # a struct or table in a table
            value = accessor()
            out[name] = None if value is None else _from_binary(value, ftype)
    return out


def _payload_from_binary(root, payload_type):
    table = root.Payload()
    if table is None:
        return None
    obj = _class(payload_type)()
    obj.Init(table.Bytes, table.Pos)
    return _from_binary(obj, payload_type)


# --- JSON: FlatBuffers' JSON form -> the same Python values -------------------------------------

def _default(ftype, default):
    if _kind(ftype) == "enum":
        return default or _ENUM_NAMES[ftype][0]
    if ftype == "bool":
        return default == "true"
    if not default:
        return 0.0 if ftype in ("float", "double") else 0
    return float(default) if ftype in ("float", "double") else int(default)


def _from_json(d, type_name):
    out = {}
    for name, ftype, default in SCHEMA[type_name]["fields"]:
        value = d.get(name)
        if ftype.startswith("["):
            element = ftype[1:-1]
            if element in _DTYPES:
                out[name] = np.array(value if value is not None else [], _DTYPES[element])
            elif value is None:
                out[name] = []
            elif element == "string" or _kind(element) == "enum":
                out[name] = list(value)
            else:
                out[name] = [_from_json(v, element) for v in value]
        elif value is None:
            out[name] = None if ftype == "string" or _kind(ftype) in ("struct", "table") \
                else _default(ftype, default)
        elif _kind(ftype) in ("struct", "table"):
            out[name] = _from_json(value, ftype)
        elif ftype == "bool":
            out[name] = bool(value)
        else:
            out[name] = value
    return out


# --- frames --------------------------------------------------------------------------------------

class Frame:
    """One frame: the header fields, payload_type (the payload's type name, e.g.
    "RobotState") and payload (a dict, decoded when first used)."""

    __slots__ = ("version", "stamp", "seq", "source", "compute_time", "payload_type",
                 "_decode", "_payload")

    def __init__(self, version, stamp, seq, source, compute_time, payload_type, decode):
        self.version, self.stamp, self.seq = version, stamp, seq
        self.source, self.compute_time, self.payload_type = source, compute_time, payload_type
        self._decode, self._payload = decode, None

    @property
    def payload(self):
        if self._decode is not None:
            self._payload, self._decode = self._decode(), None
        return self._payload

    def get(self, path):
        """The value at a field path into the payload ("feet[2].force.z"); None when a table
        on the way is absent or an index is out of range."""
        return _walk(self.payload, _parse_path(self.payload_type, path))

    def __repr__(self):
        return (f"Frame(stamp={self.stamp!r}, seq={self.seq}, source={self.source!r}, "
                f"payload_type={self.payload_type!r})")


class _Source:
    """A byte stream with the first bytes looked at put back."""

    def __init__(self, stream, head=b""):
        self.stream, self.head = stream, head

    def read(self, n):
        if self.head:
            out, self.head = self.head[:n], self.head[n:]
            if len(out) < n:
                out += self.stream.read(n - len(out))
            return out
        return self.stream.read(n)


def _read_exactly(source, n):
    chunks, got = [], 0
    while got < n:
        chunk = source.read(n - got)
        if not chunk:
            break
        chunks.append(chunk)
        got += len(chunk)
    return b"".join(chunks)


def _planes(buf, start, n):
    """The n words stored as four byte planes at buf[start:], as uint32."""
    planes = np.frombuffer(buf, np.uint8, 4 * n, start).reshape(4, n).astype(np.uint32)
    return planes[0] | planes[1] << 8 | planes[2] << 16 | planes[3] << 24


def _vector_at(table, slot):
    """(start, length) of the vector in field `slot` (its vtable offset) of a generated table."""
    o = table._tab.Offset(slot)
    if o == 0:
        return None
    return table._tab.Vector(o), table._tab.VectorLen(o)


class _DeltaDecoder:
    """Restores the delta frames of a record in stream order, as lib/io/delta_frame.cpp."""

    def __init__(self):
        self.maps = {}  # source -> (seq, crc, resolution, nx, ny, ox, oy, {name: words})

    def restore(self, buf, where):
        import zlib
        from stride.fb.Frame import Frame as FbFrame
        from stride.fb.ElevationMap import ElevationMap
        from stride.fb.PointCloud import PointCloud

        if len(buf) < 12 + 16:
            raise FormatError(f"{where}: delta frame of {len(buf)} bytes is too small")
        ref_seq, ref_crc, crc = struct.unpack_from("<QII", buf, len(buf) - 16)
        del buf[len(buf) - 16:]
        buf[4:8] = FILE_IDENTIFIER
        root = FbFrame.GetRootAs(buf, 0)
        t = root.PayloadType()
        source = root.Source()
        source = b"" if source is None else bytes(source)
        table = root.Payload()
        if t == _PAYLOAD_NAMES.index("ElevationMap") + 1 and table is not None:
            m = ElevationMap()
            m.Init(table.Bytes, table.Pos)
            ref = None
            if ref_seq != _NO_REFERENCE:
                ref = self.maps.get(source)
                if ref is None or ref[0] != ref_seq or ref[1] != ref_crc:
                    raise FormatError(f"{where}: delta frame: the map is predicted from the map "
                                      f"of tick {ref_seq}, which is not the previous map from "
                                      f"{source.decode('utf-8', 'replace')!r} in this stream")
            nx, ny, res = m.Nx(), m.Ny(), m.Resolution()
            origin = m.Origin()
            ox, oy = (origin.X(), origin.Y()) if origin is not None else (None, None)
            restored = {}
            for j in range(m.LayersLength()):
                layer = m.Layers(j)
                at = _vector_at(layer, 6)
                if at is None:
                    continue
                start, n = at
                pred = np.full(n, _UNKNOWN_WORD, np.uint32)
                name = layer.Name()
                if (ref is not None and origin is not None and nx > 0 and n == nx * ny
                        and ref[2] == res and name is not None and bytes(name) in ref[7]):
                    qx, qy = (ox - ref[5]) / res, (oy - ref[6]) / res
                    words = ref[7][bytes(name)]
                    if abs(qx) < 1e9 and abs(qy) < 1e9 and words.size == ref[3] * ref[4]:
                        dx, dy = int(np.floor(qx + 0.5)), int(np.floor(qy + 0.5))
                        rnx, rny = ref[3], ref[4]
                        src = words.reshape(rny, rnx)
                        dst = pred.reshape(ny, nx)
                        y0, y1 = max(0, -dy), min(ny, rny - dy)
                        x0, x1 = max(0, -dx), min(nx, rnx - dx)
                        if y0 < y1 and x0 < x1:
                            dst[y0:y1, x0:x1] = src[y0 + dy:y1 + dy, x0 + dx:x1 + dx]
                words = _planes(buf, start, n) ^ pred
                buf[start:start + 4 * n] = words.astype("<u4").tobytes()
                if name is not None:
                    restored[bytes(name)] = words
            if zlib.crc32(buf) != crc:
                raise FormatError(f"{where}: delta frame: the restored map's CRC-32 does not "
                                  "match the record's (a corrupt record)")
            self.maps[source] = (root.Seq(), crc, res, nx, ny, ox or 0.0, oy or 0.0, restored)
            return
        if t == _PAYLOAD_NAMES.index("PointCloud") + 1 and table is not None:
            c = PointCloud()
            c.Init(table.Bytes, table.Pos)
            at = _vector_at(c, 10)
            if at is not None:
                start, n = at
                w = _planes(buf, start, n)
                k = n - n % 3
                w[:k] = np.bitwise_xor.accumulate(w[:k].reshape(-1, 3), axis=0).ravel()
                for i in range(k, n):  # a malformed tail (the tools refuse it after this)
                    w[i] ^= w[i - 3] if i >= 3 else 0
                buf[start:start + 4 * n] = w.astype("<u4").tobytes()
            if zlib.crc32(buf) != crc:
                raise FormatError(f"{where}: delta frame: the restored cloud's CRC-32 does not "
                                  "match the record's (a corrupt record)")
            return
        raise FormatError(f"{where}: delta frame of payload type {t}: only ElevationMap and "
                          "PointCloud frames are stored as delta frames")


def _binary_frames(source, max_frame_size):
    from stride.fb.Frame import Frame as FbFrame

    deltas = None
    index = offset = 0
    while True:
        prefix = _read_exactly(source, 4)
        if not prefix:
            return
        if len(prefix) < 4:
            raise FormatError(f"frame {index} at byte {offset}: stream ends inside the length "
                              "prefix")
        (size,) = struct.unpack("<I", prefix)
        if size < 8 or size > max_frame_size:
            raise FormatError(f"frame {index} at byte {offset}: length {size} is not a frame "
                              f"(8 to {max_frame_size} bytes)")
        buf = _read_exactly(source, size)
        if len(buf) < size:
            raise FormatError(f"frame {index} at byte {offset}: stream ends after {len(buf)} "
                              f"of {size} bytes")
        if buf[4:8] == DELTA_IDENTIFIER:
            buf = bytearray(buf)
            deltas = deltas or _DeltaDecoder()
            deltas.restore(buf, f"frame {index} at byte {offset}")
        if buf[4:8] != FILE_IDENTIFIER:
            raise FormatError(f"frame {index} at byte {offset}: file identifier "
                              f"{bytes(buf[4:8])!r}, not {FILE_IDENTIFIER!r}")
        root = FbFrame.GetRootAs(buf, 0)
        t = root.PayloadType()
        if not 1 <= t <= len(_PAYLOAD_NAMES):
            raise FormatError(f"frame {index} at byte {offset}: unknown payload type {t}")
        payload_type = _PAYLOAD_NAMES[t - 1]
        source_name = root.Source()
        yield Frame(root.Version(), root.Stamp(), root.Seq(),
                    None if source_name is None else source_name.decode("utf-8"),
                    root.ComputeTime(), payload_type,
                    lambda root=root, payload_type=payload_type:
                    _payload_from_binary(root, payload_type))
        index += 1
        offset += 4 + size


def _json_frames(source):
    pending = b""
    index = 0
    while True:
        chunk = source.read(1 << 20)
        pending += chunk
        lines = pending.split(b"\n")
        pending = lines.pop() if chunk else b""
        for line in lines:
            if not line.strip():
                continue
            try:
                d = json.loads(line)
            except ValueError as e:
                raise FormatError(f"frame {index}: not JSON: {e}") from None
            if not isinstance(d, dict):
                raise FormatError(f"frame {index}: not a JSON object")
            payload_type = d.get("payload_type")
            if payload_type not in _PAYLOAD_NAMES:
                raise FormatError(f"frame {index}: unknown payload_type {payload_type!r}")
            payload = d.get("payload")
            yield Frame(d.get("version", 0), d.get("stamp", 0.0), d.get("seq", 0),
                        d.get("source"), d.get("compute_time", 0.0), payload_type,
                        lambda payload=payload, payload_type=payload_type:
                        None if payload is None else _from_json(payload, payload_type))
            index += 1
        if not chunk:
            return


def frames_of(stream, max_frame_size=MAX_FRAME_SIZE):
    """Frames of an open binary stream (a file, sys.stdin.buffer, a pipe)."""
    head = _read_exactly(stream, 4)
    if head == ZSTD_MAGIC:
        try:
            import zstandard
        except ImportError:
            raise FormatError("zstd-compressed stream: install python3-zstandard") from None
        reader = zstandard.ZstdDecompressor().stream_reader(
            _Source(stream, head), read_across_frames=True)
        yield from frames_of(reader, max_frame_size)
        return
    source = _Source(stream, head)
    if head[:1] == b"{":
        yield from _json_frames(source)
    else:
        yield from _binary_frames(source, max_frame_size)


def read(path, max_frame_size=MAX_FRAME_SIZE):
    """Yields the frames of a record or stream file (binary or JSON Lines, plain or zstd)."""
    with open(path, "rb") as stream:
        yield from frames_of(stream, max_frame_size)


# --- field paths and series ---------------------------------------------------------------------

_STEP = re.compile(r"([A-Za-z_]\w*)(?:\[(\d+)\])?$")


def _parse_path(type_name, path):
    """Resolves "a.b[2].c" in type_name; raises ValueError naming the step that fails."""
    steps, current = [], type_name
    for part in path.split("."):
        m = _STEP.match(part)
        if not m or _kind(current) not in ("table", "struct"):
            raise ValueError(f"{path}: {part!r} does not resolve in {current}")
        fields = {f[0]: f[1] for f in SCHEMA[current]["fields"]}
        name, index = m.group(1), m.group(2)
        if name not in fields:
            raise ValueError(f"{path}: {current} has no field {name!r} (fields: "
                             f"{', '.join(fields)})")
        ftype = fields[name]
        if index is not None:
            if not ftype.startswith("["):
                raise ValueError(f"{path}: {current}.{name} is not a vector")
            ftype = ftype[1:-1]
        steps.append((name, None if index is None else int(index)))
        current = ftype
    return steps


def _walk(value, steps):
    for name, index in steps:
        if value is None:
            return None
        value = value[name]
        if index is not None:
            value = value[index] if index < len(value) else None
    return value


def series(path, payload_type, field, max_frame_size=MAX_FRAME_SIZE):
    """stamps, values: numpy arrays over the frames of payload_type, one entry per frame like
    `frames csv --type TYPE --fields FIELD`. Numbers and bools as float64 (NaN where the value
    is absent); enums and strings as an object array."""
    if payload_type not in _PAYLOAD_NAMES:
        raise ValueError(f"unknown payload type {payload_type!r} (types: "
                         f"{', '.join(_PAYLOAD_NAMES)})")
    steps = _parse_path(payload_type, field)
    stamps, values = [], []
    for f in read(path, max_frame_size):
        if f.payload_type != payload_type:
            continue
        stamps.append(f.stamp)
        values.append(_walk(f.payload, steps))
    numeric = all(v is None or isinstance(v, (int, float, bool, np.number, np.bool_))
                  for v in values)
    if numeric:
        out = np.array([np.nan if v is None else float(v) for v in values], np.float64)
    else:
        out = np.array(values, dtype=object)
    return np.array(stamps, np.float64), out
