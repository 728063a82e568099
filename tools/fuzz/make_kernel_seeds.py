#!/usr/bin/python3
"""Writes the seed corpus of fuzz_pair_kernels (tools/fuzz/corpus/pair_kernels/).

Each seed is a placement encoded in the byte layout that pair_kernel_check.hpp decodes
(fields read in order, little-endian; a u16 maps linearly or logarithmically onto a range).
The seeds cover the paper's octagon-like platelets face to face at contact, at the cut-off
and overlapping, exactly parallel and exactly perpendicular, a spun and tilted pair, and a
thin needle against a wide plate, so that fuzzing starts from inputs reaching the laws.
Run: /usr/bin/python3 tools/fuzz/make_kernel_seeds.py
"""
import math
import os
import struct

HERE = os.path.dirname(os.path.abspath(__file__))
OUT = os.path.join(HERE, "corpus", "pair_kernels")


def u8(v):
    return struct.pack("<B", v & 0xFF)


def u16(v):
    return struct.pack("<H", max(0, min(65535, int(round(v)))))


def i16(v):
    return struct.pack("<h", max(-32768, min(32767, int(round(v)))))


def lin(value, lo, hi):  # inverse of ByteReader::range
    return u16((value - lo) / (hi - lo) * 65535)


def log(value, lo, hi):  # inverse of ByteReader::logRange
    return lin(math.log(value), math.log(lo), math.log(hi))


def positive(value, lo, hi):  # ByteReader::positive, typical branch
    return u8(1) + log(value, lo, hi)


def ellipse(n, radius, stretch, start_deg=0.0):
    return (u8(1) + u8(n - 3) + log(radius, 1.0, 3000.0) + log(stretch, 0.01, 100.0) +
            lin(math.radians(start_deg), 0, 2 * math.pi) + b"".join(u8(0) for _ in range(n)))


def thickness(t):
    return u8(1) + log(t, 0.1, 500.0)


def medium(mol=0.16, valence=1, potential=0.2, paper_eq3=False):
    return (lin(293.0, 250, 400) + log(mol, 1e-5, 3.0) + u8(valence - 1) + lin(80.1, 2, 100) +
            lin(potential, 0, 0.45) + log(100.0, 0.1, 1000.0) + u8(1 if paper_eq3 else 0) + u8(1))


def interaction(bands=False, cutoff=10.0, gap=0.9):
    return (u8(1 if bands else 0) + u16(7) + positive(cutoff, 1, 30) +
            positive(gap, 0.05, 3) + lin(73, 0, 90) + u8(1) + u8(1) + lin(0.5, 0, 5) +
            positive(10, 0.1, 1000) + u8(1) + positive(2, 0.5, 5) + u8(1) +
            positive(0.5, 0.05, 2) + u8(1) + positive(0.15, 0.01, 1) + u8(0))


def seed(name, poly1, poly2, orientation, tilt_deg=0.0, spin_deg=0.0, target_mode=4,
         target=1.0, direction=(0, 0, 1), bands=False, mol=0.16, placement=2):
    data = poly1 + poly2 + thickness(40.0) + thickness(40.0)
    data += i16(16384) + i16(0) + i16(0) + i16(0)  # platelet 2: identity orientation
    data += i16(0) + i16(0) + i16(0) + log(1.0, 1e-3, 10.0)  # at the origin
    data += lin(math.radians(spin_deg), 0, 2 * math.pi) + lin(0, 0, 2 * math.pi)
    data += u8(orientation)
    if orientation == 0:
        data += i16(12000) + i16(3000) + i16(-5000) + i16(800)  # a random orientation
    if orientation == 5:
        data += lin(tilt_deg, 0, 90)
    data += medium(mol=mol) + interaction(bands=bands)
    data += u8(placement) + b"".join(i16(c) for c in direction)
    if placement >= 2:
        data += u8(target_mode)
        data += lin(target, -40, 0) if target_mode == 3 else lin(target, 0, 10 + 5)
    data += b"".join(i16(100) for _ in range(12))  # a small relative motion
    with open(os.path.join(OUT, name + ".bin"), "wb") as f:
        f.write(data)


def main():
    os.makedirs(OUT, exist_ok=True)
    octagon = ellipse(8, 450.0, 1.0)
    long_octagon = ellipse(8, 400.0, 1.5, 10.0)
    seed("parallel_at_contact", octagon, long_octagon, 1, target_mode=1)
    seed("parallel_at_cutoff", octagon, long_octagon, 2, spin_deg=17, target_mode=2)
    seed("parallel_overlap", octagon, long_octagon, 1, target_mode=3, target=-5.0)
    seed("parallel_bands_low_salt", octagon, octagon, 1, target=2.0, bands=True, mol=0.001)
    seed("perpendicular_touching", octagon, long_octagon, 3, target_mode=0,
         direction=(1000, 0, 1000))
    seed("tilted_30deg", octagon, long_octagon, 5, tilt_deg=30, spin_deg=45, target=1.5)
    seed("tilted_80deg_cuboid", octagon, long_octagon, 5, tilt_deg=80, target=3.0,
         direction=(500, 200, 1000))
    seed("flipped", octagon, octagon, 4, target=0.95)
    seed("needle_on_plate", ellipse(5, 40.0, 20.0), ellipse(12, 1500.0, 1.0), 5, tilt_deg=60,
         target=0.5, direction=(0, 0, 1))
    seed("same_centroid", octagon, long_octagon, 0, placement=0)


if __name__ == "__main__":
    main()
