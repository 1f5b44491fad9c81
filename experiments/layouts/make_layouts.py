#!/usr/bin/env python3
"""Writes the example layout inputs of experiments/layouts/ (standard library only).

  ring.csv        24 positions on a 3 m circle around the nest (resources.file)
  left_half.png   a 32x32 mask, black on the left half, white on the right
  gradient.png    a 64x64 mask, dark in the top-right corner fading to white (alpha 255)

Run `experiments/layouts/make_layouts.py [FOLDER]` (default: this script's folder); the
outputs are committed, so this only documents and reproduces them.
"""
import math
import pathlib
import struct
import sys
import zlib


def write_png(path, rows, gray_alpha=False):
    """rows: lists of 0..255 gray values (or (gray, alpha) pairs); 8-bit gray / gray+alpha."""
    height, width = len(rows), len(rows[0])
    color_type = 4 if gray_alpha else 0
    raw = bytearray()
    for row in rows:
        raw.append(0)  # filter: none
        for value in row:
            raw.extend(value if gray_alpha else (value,))

    def chunk(tag, data):
        body = tag + data
        return struct.pack(">I", len(data)) + body + struct.pack(">I", zlib.crc32(body))

    header = struct.pack(">IIBBBBB", width, height, 8, color_type, 0, 0, 0)
    png = (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", header) +
           chunk(b"IDAT", zlib.compress(bytes(raw), 9)) + chunk(b"IEND", b""))
    pathlib.Path(path).write_bytes(png)


def main():
    folder = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else pathlib.Path(__file__).parent)
    lines = ["# 24 resources on a circle of radius 3 m around the nest", "x_m,y_m"]
    for k in range(24):
        angle = 2 * math.pi * k / 24
        lines.append(f"{3 * math.cos(angle):.4f},{3 * math.sin(angle):.4f}")
    (folder / "ring.csv").write_text("\n".join(lines) + "\n")
    write_png(folder / "left_half.png", [[0] * 16 + [255] * 16 for _ in range(32)])
    write_png(folder / "gradient.png",
              [[min(255, int(255 * math.hypot(63 - x, y) / 63)) for x in range(64)]
               for y in range(64)])


if __name__ == "__main__":
    main()
