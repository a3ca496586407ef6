"""Writes the height-field test images: an 8-bit grey PNG, a 16-bit grey PNG, an 8-bit
palette PNG and a binary PGM, each a small terrain of bumps (no gamma chunks)."""
import math
import struct
import zlib


def chunk(kind, data):
    c = struct.pack(">I", len(data)) + kind + data
    return c + struct.pack(">I", zlib.crc32(kind + data) & 0xFFFFFFFF)


def png(path, w, h, bits, colour_type, rows, palette=None):
    raw = b"".join(b"\0" + r for r in rows)
    out = b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", w, h, bits, colour_type, 0, 0, 0))
    if palette:
        out += chunk(b"PLTE", b"".join(bytes(p) for p in palette))
    out += chunk(b"IDAT", zlib.compress(raw)) + chunk(b"IEND", b"")
    open(path, "wb").write(out)


def terrain(x, y, w, h):
    u, v = x / (w - 1), y / (h - 1)
    a = 0.5 + 0.3 * math.sin(u * 7.0) * math.cos(v * 5.0)
    a += 0.2 * math.exp(-((u - 0.6) ** 2 + (v - 0.4) ** 2) * 20.0)
    return min(max(a, 0.0), 1.0)


W, H = 33, 25
png("grey8.png", W, H, 8, 0, [bytes(int(terrain(x, y, W, H) * 255) for x in range(W)) for y in range(H)])
W16, H16 = 48, 40
png("grey16.png", W16, H16, 16, 0,
    [b"".join(struct.pack(">H", int(terrain(y, x, H16, W16) * 65535)) for x in range(W16)) for y in range(H16)])
WP, HP = 20, 20
pal = [(i, 255 - i, 128) for i in range(256)]
png("palette.png", WP, HP, 8, 3, [bytes((int(terrain(x, y, WP, HP) * 200) // 10) * 10 for x in range(WP)) for y in range(HP)], pal)
WG, HG = 30, 30
with open("bumps.pgm", "wb") as f:
    f.write(b"P5\n%d %d\n255\n" % (WG, HG))
    f.write(bytes(int(255 * (0.5 + 0.5 * math.sin(x * 0.5) * math.sin(y * 0.4))) for y in range(HG) for x in range(WG)))
