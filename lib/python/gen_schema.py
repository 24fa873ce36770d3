#!/usr/bin/env python3
"""Writes stride/_schema.py: the tables, structs, enums and the union of formats/frame.fbs as
plain Python data, for the reader's walk over the classes `flatc --python` generates (those
classes have accessors but no field list, and flatc 2.0's Python output has no reflection).
Parsed by formats/field_tables.py, the parser that writes formats/README.md's field tables.
  gen_schema.py FORMATS_DIR OUTPUT
"""
import pathlib
import pprint
import sys

formats = pathlib.Path(sys.argv[1])
sys.path.insert(0, str(formats))
import field_tables  # noqa: E402

types = field_tables.parse((formats / "frame.fbs").read_text())
schema = {
    t["name"]: {
        "kind": t["kind"],
        "fields": [(f["name"], f["type"], f["default"]) for f in t["fields"]],
    }
    for t in types
}
pathlib.Path(sys.argv[2]).write_text(
    "# Generated from formats/frame.fbs by lib/python/gen_schema.py; do not edit.\n"
    "SCHEMA = " + pprint.pformat(schema, width=100) + "\n")
