#!/usr/bin/env python3
"""Converts a leader model file of format formation-bench-model/1 to formation-bench-model/2.

Version 2 adds a checksum line covering the header and the weights (version 1 sealed the
weights only). The header and weights are kept byte for byte apart from the format tag, so the
network is unchanged. Usage: scripts/upgrade_model.py FILE [FILE ...] (rewrites each in place).
"""
import os
import sys
import tempfile

OLD, NEW = b"formation-bench-model/1", b"formation-bench-model/2"


def fnv1a64(data: bytes) -> str:
    h = 1469598103934665603
    for c in data:
        h = ((h ^ c) * 1099511628211) & 0xFFFFFFFFFFFFFFFF
    return f"{h:016x}"


def upgrade(path: str) -> None:
    data = open(path, "rb").read()
    if not data.startswith(OLD + b"\n"):
        raise SystemExit(f"{path}: not a formation-bench-model/1 file")
    rest = data[len(OLD) + 1:]
    nl = rest.index(b"\n")
    header_len = int(rest[:nl])
    header, weights = rest[nl + 1:nl + 1 + header_len], rest[nl + 1 + header_len:]
    tag = b"format: " + OLD
    if tag not in header:
        raise SystemExit(f"{path}: header lacks '{tag.decode()}'")
    header = header.replace(tag, b"format: " + NEW, 1)
    body = header + weights
    out = NEW + b"\n" + str(len(header)).encode() + b"\n" + b"fnv1a64:" + fnv1a64(body).encode() + b"\n" + body
    fd, tmp = tempfile.mkstemp(dir=os.path.dirname(os.path.abspath(path)))
    with os.fdopen(fd, "wb") as f:
        f.write(out)
    os.replace(tmp, path)


if __name__ == "__main__":
    if len(sys.argv) < 2:
        raise SystemExit(__doc__)
    for p in sys.argv[1:]:
        upgrade(p)
        print(f"upgraded {p}")
