#!/usr/bin/python3
"""compare_vtu.py A.vtu B.vtu RTOL: the same cell arrays (flapsim's binary .vtu, UInt64 headers),
every value within RTOL of its array's largest magnitude (parallel_test.sh: 1 rank against 2)."""
import base64
import re
import struct
import sys


def arrays(path):
    text = open(path).read()
    cells = text[text.index("<CellData"):text.index("</CellData>")]
    out = {}
    for m in re.finditer(r'<DataArray type="Float64" Name="([^"]+)"[^>]*format="binary">\s*([A-Za-z0-9+/=]+)\s*<', cells):
        raw = base64.b64decode(m.group(2))
        n = struct.unpack("<Q", raw[:8])[0] // 8
        out[m.group(1)] = struct.unpack(f"<{n}d", raw[8:8 + 8 * n])
    return out


a, b, rtol = arrays(sys.argv[1]), arrays(sys.argv[2]), float(sys.argv[3])
if sorted(a) != sorted(b) or not a:
    sys.exit(f"compare_vtu: different arrays {sorted(a)} against {sorted(b)}")
worst = 0.0
for name in a:
    x, y = a[name], b[name]
    if len(x) != len(y):
        sys.exit(f"compare_vtu: {name} has {len(x)} against {len(y)} values")
    scale = max(max(abs(v) for v in x), 1e-300)
    d = max(abs(p - q) for p, q in zip(x, y)) / scale
    worst = max(worst, d)
    if d > rtol:
        sys.exit(f"compare_vtu: {name} differs by {d:.3g} of its largest value (allowed {rtol:g})")
print(f"largest difference {worst:.3g} of an array's largest value")
