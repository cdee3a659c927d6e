#!/usr/bin/env python3
"""Tilt x PRF heatmaps (success rate, typing accuracy, share typed) as a PNG, no plotting library:
cells coloured by value (0 dark -> 1 bright), each cell labelled with its value in a 3x5 pixel font."""
import json, struct, zlib, sys
FONT = {'0': ["111","101","101","101","111"], '1': ["010","110","010","010","111"], '2': ["111","001","111","100","111"],
        '3': ["111","001","111","001","111"], '4': ["101","101","111","001","001"], '5': ["111","100","111","001","111"],
        '6': ["111","100","111","101","111"], '7': ["111","001","001","001","001"], '8': ["111","101","111","101","111"],
        '9': ["111","101","111","001","111"], '.': ["000","000","000","000","010"], ' ': ["000"]*5}
res = json.load(open(sys.argv[1]))
tilts = [0, 5, 10, 15, 20, 25]; prfs = [2000, 3500, 5000, 8000]
panels = [("success", lambda r: r["success"]), ("acc", lambda r: r.get("acc") or 0.0),
          ("typed_acc", lambda r: (r.get("acc") or 0.0) / r["cov"] if r.get("cov") else 0.0)]
CW, CH, S, GAP, M = 64, 40, 3, 24, 16
W = M * 2 + len(panels) * len(prfs) * CW + (len(panels) - 1) * GAP
H = M * 2 + len(tilts) * CH
img = [[(255, 255, 255) for _ in range(W)] for _ in range(H)]
def colour(v):
    v = max(0.0, min(1.0, v)); return (int(20 + 200 * v), int(30 + 180 * v), int(90 + 60 * (1 - v)))
def text(x, y, s, c):
    for ch in s:
        g = FONT.get(ch, FONT[' '])
        for gy, row in enumerate(g):
            for gx, bit in enumerate(row):
                if bit == '1':
                    for dy in range(S):
                        for dx in range(S): img[y + gy * S + dy][x + gx * S + dx] = c
        x += 4 * S
for p, (name, f) in enumerate(panels):
    x0 = M + p * (len(prfs) * CW + GAP)
    for i, t in enumerate(tilts):
        for j, prf in enumerate(prfs):
            v = f(res[f"{t},{prf}"]); c = colour(v)
            for y in range(M + i * CH, M + (i + 1) * CH - 1):
                for x in range(x0 + j * CW, x0 + (j + 1) * CW - 1): img[y][x] = c
            label = f"{v:.2f}"
            text(x0 + j * CW + (CW - len(label) * 4 * S) // 2, M + i * CH + (CH - 5 * S) // 2, label,
                 (0, 0, 0) if v > 0.55 else (255, 255, 255))
raw = b"".join(b"\x00" + bytes(v for px in row for v in px) for row in img)
def chunk(t, d): return struct.pack(">I", len(d)) + t + d + struct.pack(">I", zlib.crc32(t + d) & 0xffffffff)
png = b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", W, H, 8, 2, 0, 0, 0)) + chunk(b"IDAT", zlib.compress(raw, 9)) + chunk(b"IEND", b"")
open(sys.argv[2], "wb").write(png)
