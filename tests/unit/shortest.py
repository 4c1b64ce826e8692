#!/usr/bin/env python3
"""shortest.py - syncplan prints every double with exactly the digits of Python's repr (the
shortest that reads back, closest to the double among those; David Gay's dtoa, mode 0), and reads
back to the same bits. Usage: shortest.py PRINT_DOUBLES_BINARY [COUNT]"""
import math
import random
import struct
import subprocess
import sys
from decimal import Decimal


def bits_of(x):
    return struct.unpack("<Q", struct.pack("<d", x))[0]


def cases(count):
    rng = random.Random(20261214)
    special = [0.0, -0.0, 5e-324, 2.2250738585072014e-308, 2.225073858507201e-308,
               1.7976931348623157e308, 0.1, 0.2, 0.3, 1 / 3, 1e21, 1e22, 1e23, 9007199254740993.0,
               123456789012345678.0, 1e-7, 1e-6, 0.000001234, 150.0, 5.0, 100.0, 4.35, 0.3e-300]
    for x in special:
        yield bits_of(x)
    for e in range(-1074, 1024):  # every power of two and both neighbours
        p = math.ldexp(1.0, e)
        for x in (p, math.nextafter(p, 0.0), math.nextafter(p, math.inf)):
            yield bits_of(x)
    for d in range(1, 18):  # short decimals of every length and scale: the exact-tie paths
        for _ in range(400):
            m = rng.randrange(10 ** (d - 1), 10**d)
            x = float("%de%d" % (m, rng.randrange(-330, 300)))
            if math.isfinite(x):
                yield bits_of(x)
    for _ in range(count):  # random bit patterns: every exponent equally likely
        b = rng.getrandbits(64)
        if (b >> 52) & 0x7FF != 0x7FF:
            yield b
    for _ in range(count // 4):  # integers, the small-integer path and beyond 2^53
        yield bits_of(float(rng.getrandbits(rng.randrange(1, 64))))


def main():
    binary, count = sys.argv[1], int(sys.argv[2]) if len(sys.argv) > 2 else 200000
    patterns = list(cases(count))
    text = "".join("%016x\n" % b for b in patterns)
    out = subprocess.run([binary], input=text, capture_output=True, text=True, check=True)
    printed = out.stdout.split("\n")[:-1]
    if len(printed) != len(patterns):
        print("FAIL: %d numbers in, %d out" % (len(patterns), len(printed)))
        return 1
    bad = 0
    for b, s in zip(patterns, printed):
        x = struct.unpack("<d", struct.pack("<Q", b))[0]
        ok = bits_of(float(s)) == b and (
            Decimal(s).normalize().as_tuple() == Decimal(repr(x)).normalize().as_tuple()
            or x == 0.0)
        if not ok:
            bad += 1
            if bad <= 10:
                print("FAIL: %016x printed %s, repr %r" % (b, s, x))
    print("%d doubles: %d differ from Python's repr or do not read back" % (len(patterns), bad))
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
