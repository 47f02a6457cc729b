#!/usr/bin/env python3
"""Compares two raw RGBA8 images written by prog.c (miniGL's and Mesa's run).

Passes when both cover the same pixels (a pixel is covered when it differs from the
clear colour) and every channel of every pixel is within +-1. Prints the agreement
figures either way, and the first few differing pixels on failure.
Usage: compare_rgba.py WIDTH HEIGHT MINIGL.rgba MESA.rgba
"""
import sys


def main() -> int:
    width, height = int(sys.argv[1]), int(sys.argv[2])
    a = open(sys.argv[3], "rb").read()
    b = open(sys.argv[4], "rb").read()
    size = width * height * 4
    if len(a) != size or len(b) != size:
        print(f"size mismatch: {len(a)} and {len(b)} bytes, expected {size}")
        return 1
    background = bytes((0, 0, 0, 255))
    exact = within1 = coverage_mismatches = covered = max_diff = 0
    bad = []
    for i in range(0, size, 4):
        pa, pb = a[i:i + 4], b[i:i + 4]
        diff = max(abs(x - y) for x, y in zip(pa, pb))
        max_diff = max(max_diff, diff)
        exact += diff == 0
        within1 += diff <= 1
        ca, cb = pa != background, pb != background
        covered += cb
        if ca != cb:
            coverage_mismatches += 1
        if diff > 1 or ca != cb:
            if len(bad) < 10:
                p = i // 4
                bad.append(f"  ({p % width},{p // width}) miniGL {tuple(pa)} Mesa {tuple(pb)}")
    n = width * height
    print(f"{n} pixels, {covered} covered by Mesa: exact {100.0 * exact / n:.2f}% | "
          f"+-1 {100.0 * within1 / n:.2f}% | max {max_diff} | coverage mismatches {coverage_mismatches}")
    if covered == 0:
        print("Mesa's image is empty: the program drew nothing")
        return 1
    if bad:
        print("differences beyond +-1 or in coverage (x,y from the bottom left):")
        print("\n".join(bad))
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
