"""png_shrink.py IN.png OUT.png: a smaller copy of an 8-bit RGB(A) PNG, for the docs' figures.

Keeps the top 6 bits of each channel (no visible change on a rendered scene, far fewer distinct
values to compress), picks each row's PNG filter by the smallest sum of magnitudes, and deflates
at level 9. The standard library only: no imaging package is needed."""
import struct
import sys
import zlib


def chunks(data):
    at = 8
    while at < len(data):
        (size,) = struct.unpack(">I", data[at:at + 4])
        yield data[at + 4:at + 8], data[at + 8:at + 8 + size]
        at += 12 + size


def unfilter(raw, width, height, bpp):
    stride, out, prev, at = width * bpp, bytearray(), bytearray(width * bpp), 0
    for _ in range(height):
        kind, line = raw[at], bytearray(raw[at + 1:at + 1 + stride])
        at += 1 + stride
        for i in range(stride):
            a = line[i - bpp] if i >= bpp else 0
            b = prev[i]
            c = prev[i - bpp] if i >= bpp else 0
            if kind == 1:
                line[i] = (line[i] + a) & 255
            elif kind == 2:
                line[i] = (line[i] + b) & 255
            elif kind == 3:
                line[i] = (line[i] + (a + b) // 2) & 255
            elif kind == 4:
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                line[i] = (line[i] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
        out += line
        prev = line
    return out


def refilter(pixels, width, height, bpp):
    stride, raw, prev = width * bpp, bytearray(), bytes(width * bpp)
    cost = lambda row: sum(v if v < 128 else 256 - v for v in row)
    for y in range(height):
        line = pixels[y * stride:(y + 1) * stride]
        sub = bytes((line[i] - (line[i - bpp] if i >= bpp else 0)) & 255 for i in range(stride))
        up = bytes((line[i] - prev[i]) & 255 for i in range(stride))
        kind, row = min(((0, line), (1, sub), (2, up)), key=lambda t: cost(t[1]))
        raw.append(kind)
        raw += row
        prev = line
    return bytes(raw)


def main(source, target):
    data = open(source, "rb").read()
    header, idat = None, b""
    for kind, body in chunks(data):
        if kind == b"IHDR":
            header = body
        elif kind == b"IDAT":
            idat += body
    width, height, depth, colour = struct.unpack(">IIBB", header[:10])
    if depth != 8 or colour not in (2, 6) or header[12] != 0:
        sys.exit("png_shrink.py: only 8-bit RGB or RGBA, non-interlaced")
    bpp = 3 if colour == 2 else 4
    pixels = bytes(v & 0xFC for v in unfilter(zlib.decompress(idat), width, height, bpp))

    def chunk(kind, body):
        return struct.pack(">I", len(body)) + kind + body + struct.pack(">I", zlib.crc32(kind + body))

    deflated = zlib.compress(refilter(pixels, width, height, bpp), 9)
    with open(target, "wb") as out:
        out.write(b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", header) + chunk(b"IDAT", deflated) +
                  chunk(b"IEND", b""))


if __name__ == "__main__":
    main(*sys.argv[1:3])
