#!/usr/bin/env python3
"""The style presets side by side: one strobe PNG per preset from the CLI's --png, halved,
posterized and tiled two per row into docs/img/styles.png (standard library only).

Usage: tools/style_strobes.py CPGWALK_BINARY OUT_PNG   (`make style-images`)
"""
import os
import struct
import subprocess
import sys
import tempfile
import zlib

PRESETS = ["neutral", "brisk", "stroll", "tired", "elderly", "proud", "sneak", "limp_left", "limp_right", "march"]
COLUMNS = 2
LEVELS = 8  # per colour channel after posterizing (keeps the PNG small)


def read_png(path):
    """8-bit RGB or RGBA, non-interlaced PNG -> (width, height, rows of RGB bytes)."""
    data = open(path, "rb").read()
    assert data[:8] == b"\x89PNG\r\n\x1a\n", path
    pos, idat, w = 8, b"", 0
    while pos < len(data):
        n, kind = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + n]
        if kind == b"IHDR":
            w, h, depth, ctype, _, _, interlace = struct.unpack(">IIBBBBB", body)
            assert depth == 8 and ctype in (2, 6) and interlace == 0, (path, depth, ctype)
            bpp = 3 if ctype == 2 else 4
        elif kind == b"IDAT":
            idat += body
        pos += 12 + n
    raw = zlib.decompress(idat)
    stride = w * bpp
    rows, prev = [], bytearray(stride)
    for y in range(h):
        f = raw[y * (stride + 1)]
        line = bytearray(raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
        for i in range(stride):
            a = line[i - bpp] if i >= bpp else 0
            b = prev[i]
            c = prev[i - bpp] if i >= bpp else 0
            if f == 1:
                line[i] = (line[i] + a) & 255
            elif f == 2:
                line[i] = (line[i] + b) & 255
            elif f == 3:
                line[i] = (line[i] + (a + b) // 2) & 255
            elif f == 4:
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                line[i] = (line[i] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
        prev = line
        rgb = bytearray()
        for x in range(w):
            px = line[x * bpp:x * bpp + 3]
            if bpp == 4:  # over white
                al = line[x * bpp + 3]
                px = bytes(255 - ((255 - v) * al) // 255 for v in px)
            rgb += px
        rows.append(rgb)
    return w, h, rows


def halve(w, h, rows):
    """2x2 box filter, posterized to LEVELS per channel."""
    step = 255 / (LEVELS - 1)
    out = []
    for y in range(0, h - 1, 2):
        r0, r1 = rows[y], rows[y + 1]
        line = bytearray()
        for x in range(0, w - 1, 2):
            for ch in range(3):
                i, j = 3 * x + ch, 3 * x + 3 + ch
                v = (r0[i] + r0[j] + r1[i] + r1[j]) / 4
                line.append(int(round(round(v / step) * step)))
        out.append(line)
    return w // 2, h // 2, out


def write_png(path, w, h, rows):
    raw = b"".join(b"\x02" + bytes(a ^ 0 if False else (b - p) & 255 for b, p in zip(r, prev)) for r, prev in zip(rows, [bytearray(len(rows[0]))] + rows[:-1]))
    chunk = lambda k, d: struct.pack(">I", len(d)) + k + d + struct.pack(">I", zlib.crc32(k + d) & 0xFFFFFFFF)
    png = b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", w, h, 8, 2, 0, 0, 0)) + chunk(b"IDAT", zlib.compress(raw, 9)) + chunk(b"IEND", b"")
    open(path, "wb").write(png)


def main():
    binary, out = sys.argv[1], sys.argv[2]
    tiles = []
    with tempfile.TemporaryDirectory() as tmp:
        for name in PRESETS:
            scen = os.path.join(tmp, name + ".toml")
            open(scen, "w").write(f'name = "{name}"\nduration = 3.2\ndt = 0.001\nsample_rate = 100\n[walker]\nstyle = "{name}"\n')
            d = os.path.join(tmp, name)
            subprocess.run([binary, "run", scen, "--out", d, "--quiet", "--png", "--arms", "--strobe-interval", "0.32"], check=True)
            tiles.append(halve(*read_png(os.path.join(d, "strobe.png"))))
    tw, th = max(t[0] for t in tiles), max(t[1] for t in tiles)
    n_rows = (len(tiles) + COLUMNS - 1) // COLUMNS
    white = bytes([255]) * (3 * tw)
    rows = []
    for r in range(n_rows):
        for y in range(th):
            line = bytearray()
            for c in range(COLUMNS):
                k = r * COLUMNS + c
                if k < len(tiles) and y < tiles[k][1]:
                    t = tiles[k][2][y]
                    line += t + white[len(t):]
                else:
                    line += white
            rows.append(line)
    write_png(out, tw * COLUMNS, th * n_rows, rows)
    print(f"{out}: {tw * COLUMNS}x{th * n_rows}, {os.path.getsize(out)} bytes")


if __name__ == "__main__":
    main()
