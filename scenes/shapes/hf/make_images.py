"""Writes the height-field test images: an 8-bit grey PNG, a 16-bit grey PNG, an 8-bit
palette PNG, a binary PGM and a Fractint continuous-potential file (POT: a GIF twice as
wide as the field, high bytes of the heights on the left, low bytes on the right), each a
small terrain of bumps (no gamma chunks)."""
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


def gif(path, w, h, indices):
    """An 8-bit GIF87a with a grey palette, its LZW data sent as 9-bit literal codes
    with a clear code every 250 of them, so that the code width never grows."""
    out = b"GIF87a" + struct.pack("<HHBBB", w, h, 0xF7, 0, 0)
    out += b"".join(bytes((i, i, i)) for i in range(256))
    out += b"," + struct.pack("<HHHHB", 0, 0, w, h, 0)
    codes = []
    for k, i in enumerate(indices):
        if k % 250 == 0:
            codes.append(256)
        codes.append(i)
    codes.append(257)
    acc = bits = 0
    data = bytearray()
    for c in codes:
        acc |= c << bits
        bits += 9
        while bits >= 8:
            data.append(acc & 0xFF)
            acc >>= 8
            bits -= 8
    if bits:
        data.append(acc & 0xFF)
    out += b"\x08"
    for k in range(0, len(data), 255):
        block = data[k:k + 255]
        out += bytes((len(block),)) + bytes(block)
    out += b"\x00;"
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
WT, HT = 40, 30


def crater(x, y):
    r2 = (x / (WT - 1) - 0.45) ** 2 + (y / (HT - 1) - 0.55) ** 2
    a = 0.35 + 0.5 * math.exp(-r2 * 9.0) - 0.25 * math.exp(-r2 * 60.0) + 0.04 * math.sin(x * 0.9) * math.cos(y * 1.3)
    return int(65535 * min(max(a, 0.0), 1.0))


heights = [[crater(x, y) for x in range(WT)] for y in range(HT)]
gif("crater.pot", 2 * WT, HT, [b for row in heights for b in [v >> 8 for v in row] + [v & 0xFF for v in row]])
