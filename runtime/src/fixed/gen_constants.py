#!/usr/bin/env python3
"""Prints every constant and table of runtime/src/fixed/ at 60 significant digits.

The runtime's tables were pasted from this script's output; tests/runtime checks them
against long double. Run: python3 runtime/src/fixed/gen_constants.py (needs mpmath).
"""
from mpmath import mp, mpf, atan, pi, log, sqrt, nint

mp.dps = 60

CORDIC_STEPS = 48
EXP_TABLE_BITS = 5


def r(x):
    return int(nint(x))


def main():
    print("// CORDIC: atan(2^-i) in Q64 turns (a full turn is 2^64)")
    for i in range(CORDIC_STEPS):
        print(f"    {r(atan(mpf(2) ** -i) / (2 * pi) * mpf(2) ** 64)}u,  // i = {i}")
    gain = mpf(1)
    for i in range(CORDIC_STEPS):
        gain *= sqrt(1 + mpf(4) ** -i)
    print(f"kCordicInverseGainQ60 = {r(mpf(2) ** 60 / gain)}")
    print(f"kPiQ28 = {r(pi * mpf(2) ** 28)}")
    print(f"kPiQ61 = {r(pi * mpf(2) ** 61)}")
    print(f"kTurnsPerRadianQ63 = {r(mpf(2) ** 63 / pi)}  // 2^63/pi: radians to Q64 turns")
    print(f"kInvLn2Q62 = {r(mpf(2) ** 62 / log(2))}")
    print(f"kLn2Q64 = {r(log(2) * mpf(2) ** 64)}")
    print("// 2^(-j/32) in Q62")
    for j in range(2 ** EXP_TABLE_BITS):
        print(f"    {r(mpf(2) ** (mpf(-j) / 2 ** EXP_TABLE_BITS) * mpf(2) ** 62)}u,  // j = {j}")
    for k, f in ((3, 6), (4, 24), (5, 120)):
        print(f"1/{k}! Q62 = {r(mpf(2) ** 62 / f)}")
    print(f"48/17 Q31 = {r(mpf(48) / 17 * mpf(2) ** 31)}")
    print(f"32/17 Q31 = {r(mpf(32) / 17 * mpf(2) ** 31)}")


if __name__ == "__main__":
    main()
