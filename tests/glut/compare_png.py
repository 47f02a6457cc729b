#!/usr/bin/env python3
"""Compares two PNG images of the same GLUT program: miniGL's and the reference's.

Passes when both have the same size and at least --min-within1 percent of the pixels
(default 100) agree within +-1 in every channel, and the reference is not blank (a
program that drew nothing must not pass). Prints the figures either way, and the first
differing pixels on failure. Reads 8-bit RGB/RGBA PNGs, any filter, not interlaced.
Usage: compare_png.py [--min-within1 P] MINIGL.png REFERENCE.png
"""
import argparse
import struct
import sys
import zlib


def read_png(path):
    data = open(path, "rb").read()
    if data[:8] != b"\x89PNG\r\n\x1a\n":
        raise ValueError(f"{path}: not a PNG file")
    pos, idat, header = 8, [], None
    while pos < len(data):
        length, kind = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + length]
        pos += 12 + length
        if kind == b"IHDR":
            header = struct.unpack(">IIBBBBB", body)
        elif kind == b"IDAT":
            idat.append(body)
        elif kind == b"IEND":
            break
    width, height, depth, colour, _, _, interlace = header
    if depth != 8 or colour not in (2, 6) or interlace:
        raise ValueError(f"{path}: only 8-bit RGB/RGBA non-interlaced PNGs are read")
    bpp = 3 if colour == 2 else 4
    raw = zlib.decompress(b"".join(idat))
    stride = width * bpp
    rows, prev = [], bytearray(stride)
    for y in range(height):
        f = raw[y * (stride + 1)]
        line = bytearray(raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
        if f == 1:
            for i in range(bpp, stride):
                line[i] = (line[i] + line[i - bpp]) & 255
        elif f == 2:
            for i in range(stride):
                line[i] = (line[i] + prev[i]) & 255
        elif f == 3:
            for i in range(stride):
                left = line[i - bpp] if i >= bpp else 0
                line[i] = (line[i] + ((left + prev[i]) >> 1)) & 255
        elif f == 4:
            for i in range(stride):
                a = line[i - bpp] if i >= bpp else 0
                b, c = prev[i], prev[i - bpp] if i >= bpp else 0
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                pred = a if pa <= pb and pa <= pc else b if pb <= pc else c
                line[i] = (line[i] + pred) & 255
        rows.append(bytes(line))
        prev = line
    return width, height, bpp, b"".join(rows)


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--min-within1", type=float, default=100.0)
    parser.add_argument("minigl")
    parser.add_argument("reference")
    args = parser.parse_args()
    wa, ha, ba, a = read_png(args.minigl)
    wb, hb, bb, b = read_png(args.reference)
    if (wa, ha, ba) != (wb, hb, bb):
        print(f"different images: {wa}x{ha}x{ba} and {wb}x{hb}x{bb}")
        return 1
    n = wa * ha
    if a == b:
        exact = within1 = n
        max_diff = 0
        bad = []
    else:
        exact = within1 = max_diff = 0
        bad = []
        for p in range(n):
            pa, pb = a[p * ba:(p + 1) * ba], b[p * ba:(p + 1) * ba]
            if pa == pb:
                exact += 1
                within1 += 1
                continue
            diff = max(abs(x - y) for x, y in zip(pa, pb))
            max_diff = max(max_diff, diff)
            if diff <= 1:
                within1 += 1
            elif len(bad) < 10:
                bad.append(f"  ({p % wa},{p // wa}) miniGL {tuple(pa)} reference {tuple(pb)}")
    distinct = len({b[i:i + bb] for i in range(0, len(b), bb * 97)})
    print(f"{wa}x{ha}: exact {100.0 * exact / n:.3f}% | +-1 {100.0 * within1 / n:.3f}% | max {max_diff} "
          f"| required +-1 >= {args.min_within1}%")
    if distinct < 2:
        print("the reference image is a single colour: the program drew nothing to compare")
        return 1
    if 100.0 * within1 / n < args.min_within1:
        print("differences beyond +-1 (x,y from the top left):")
        print("\n".join(bad))
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
