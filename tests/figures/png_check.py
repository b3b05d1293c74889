"""Pure-python PNG decoding (zlib + the five PNG row filters) and a blankness measure.

Used by the figure and report checks (tests/figures, tests/report) with Debian's
/usr/bin/python3 only: no PIL. Supports 8-bit greyscale, RGB, palette, grey+alpha and
RGBA images, which is what gnuplot's pngcairo and Chromium write.
"""
import struct
import zlib

CHANNELS = {0: 1, 2: 3, 3: 1, 4: 2, 6: 4}


def _paeth(a, b, c):
    p = a + b - c
    pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
    if pa <= pb and pa <= pc:
        return a
    return b if pb <= pc else c


def decode_png(path):
    """Returns (width, height, channels, rows), rows a list of bytearrays (unfiltered)."""
    with open(path, "rb") as f:
        data = f.read()
    if data[:8] != b"\x89PNG\r\n\x1a\n":
        raise ValueError(f"{path}: not a PNG file")
    pos, idat, ihdr, palette = 8, [], None, None
    while pos < len(data):
        (length,) = struct.unpack(">I", data[pos:pos + 4])
        kind = data[pos + 4:pos + 8]
        body = data[pos + 8:pos + 8 + length]
        pos += 12 + length
        if kind == b"IHDR":
            ihdr = struct.unpack(">IIBBBBB", body)
        elif kind == b"PLTE":
            palette = body
        elif kind == b"IDAT":
            idat.append(body)
        elif kind == b"IEND":
            break
    if ihdr is None:
        raise ValueError(f"{path}: no IHDR chunk")
    width, height, depth, ctype, _, _, interlace = ihdr
    if depth != 8 or ctype not in CHANNELS or interlace != 0:
        raise ValueError(f"{path}: unsupported PNG (bit depth {depth}, colour type {ctype}, interlace {interlace})")
    ch = CHANNELS[ctype]
    raw = zlib.decompress(b"".join(idat))
    stride = width * ch
    if len(raw) != height * (stride + 1):
        raise ValueError(f"{path}: image data has {len(raw)} bytes, expected {height * (stride + 1)}")
    rows, prev = [], bytearray(stride)
    for y in range(height):
        ftype = raw[y * (stride + 1)]
        line = bytearray(raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
        for i in range(stride):
            a = line[i - ch] if i >= ch else 0
            b = prev[i]
            c = prev[i - ch] if i >= ch else 0
            if ftype == 1:
                line[i] = (line[i] + a) & 255
            elif ftype == 2:
                line[i] = (line[i] + b) & 255
            elif ftype == 3:
                line[i] = (line[i] + ((a + b) >> 1)) & 255
            elif ftype == 4:
                line[i] = (line[i] + _paeth(a, b, c)) & 255
            elif ftype != 0:
                raise ValueError(f"{path}: bad filter type {ftype} in row {y}")
        rows.append(line)
        prev = line
    if ctype == 3:
        if palette is None:
            raise ValueError(f"{path}: palette image without PLTE")
        rows = [bytearray(b for i in r for b in palette[3 * i:3 * i + 3]) for r in rows]
        ch = 3
    return width, height, ch, rows


def luma_statistics(path, step=2):
    """(width, height, variance of the luma, share of pixels away from the background)
    over every step-th pixel in both directions. Background = the most common luma."""
    width, height, ch, rows = decode_png(path)
    values = []
    for y in range(0, height, step):
        r = rows[y]
        for x in range(0, width, step):
            p = r[x * ch:(x + 1) * ch]
            if ch >= 3:
                v = (299 * p[0] + 587 * p[1] + 114 * p[2]) // 1000
            else:
                v = p[0]
            if ch in (2, 4) and p[-1] == 0:
                v = 255  # fully transparent: the page behind it is white
            values.append(v)
    n = len(values)
    mean = sum(values) / n
    var = sum((v - mean) ** 2 for v in values) / n
    counts = {}
    for v in values:
        counts[v] = counts.get(v, 0) + 1
    background = max(counts, key=counts.get)
    ink = sum(1 for v in values if abs(v - background) > 40) / n
    return width, height, var, ink
