#!/usr/bin/env python3
"""Makes GLUT's bitmap fonts from the X fonts they came from (Debian's xfonts-base and
xfonts-75dpi, PCF files), in freeglut's layout: for each of the 256 characters of
ISO 8859-1, the advance width, then a cell of that width and (the characters' largest
ascent + largest descent + 1) rows, bottom row first, each row padded to whole bytes, most
significant bit leftmost; the baseline is row (largest descent + 1). A character the font lacks is a blank as wide as the space.
The Adobe fonts' ISO 8859-1 apostrophe, hyphen and grave are taken from the fonts'
ISO 10646 encoding as U+2019, U+2212 and U+2018, the glyphs the X fonts of GLUT's time
had there (OVERRIDE arguments). Pixels outside the cell (negative left bearings,
right bearings past the advance) fall outside it, as in an X capture of the cell.

Usage: gen_bitmap_fonts.py OUT.inc NAME=FILE.pcf.gz[,CODE:UNICODE_FONT.pcf.gz:CODEPOINT...]...
"""
import gzip
import struct
import sys

PCF_ACCELERATORS, PCF_METRICS, PCF_BITMAPS, PCF_BDF_ENCODINGS, PCF_BDF_ACCELERATORS = 1 << 1, 1 << 2, 1 << 3, 1 << 5, 1 << 8


class Reader:
    def __init__(self, data, offset, fmt):
        self.data, self.pos = data, offset
        self.big = bool(fmt & 4)

    def get(self, kind):
        size = struct.calcsize(kind)
        value = struct.unpack((">" if self.big else "<") + kind, self.data[self.pos:self.pos + size])[0]
        self.pos += size
        return value


def read_pcf(path):
    data = gzip.open(path).read() if path.endswith(".gz") else open(path, "rb").read()
    if data[:4] != b"\x01fcp":
        raise ValueError(f"{path}: not a PCF font")
    count = struct.unpack("<i", data[4:8])[0]
    tables = {}
    for i in range(count):
        kind, fmt, size, offset = struct.unpack("<iiii", data[8 + 16 * i:24 + 16 * i])
        tables[kind] = (fmt, offset)

    def table(kind):
        fmt, offset = tables[kind]
        r = Reader(data, offset, struct.unpack("<i", data[offset:offset + 4])[0])
        r.get("i")
        return r, struct.unpack("<i", data[offset:offset + 4])[0]

    r, fmt = table(PCF_BDF_ACCELERATORS if PCF_BDF_ACCELERATORS in tables else PCF_ACCELERATORS)
    r.pos += 8  # noOverlap ... padding: eight bytes of flags
    ascent, descent = r.get("i"), r.get("i")

    r, fmt = table(PCF_METRICS)
    metrics = []
    if fmt & 0x100:
        n = r.get("h")
        for _ in range(n):
            lsb, rsb, width, asc, desc = (r.get("B") - 0x80 for _ in range(5))
            metrics.append((lsb, rsb, width, asc, desc))
    else:
        n = r.get("i")
        for _ in range(n):
            lsb, rsb, width, asc, desc, _attr = (r.get("h") for _ in range(6))
            metrics.append((lsb, rsb, width, asc, desc))

    r, fmt = table(PCF_BITMAPS)
    n = r.get("i")
    offsets = [r.get("i") for _ in range(n)]
    sizes = [r.get("i") for _ in range(4)]
    pad = 1 << (fmt & 3)
    msb_bit = bool(fmt & 8)
    unit = 1 << ((fmt >> 4) & 3)
    base = r.pos
    bitmaps = data[base:base + sizes[fmt & 3]]

    def glyph_bits(index):
        lsb, rsb, width, asc, desc = metrics[index]
        w, h = rsb - lsb, asc + desc
        row_bytes = ((w + 7) // 8 + pad - 1) // pad * pad
        rows = []
        for y in range(h):
            row = bytearray(bitmaps[offsets[index] + y * row_bytes:offsets[index] + (y + 1) * row_bytes])
            if not r.big and unit > 1:  # little-endian scan units: swap bytes within each unit
                for u in range(0, len(row), unit):
                    row[u:u + unit] = row[u:u + unit][::-1]
            bits = []
            for x in range(w):
                byte = row[x // 8]
                bit = (byte >> (7 - x % 8)) & 1 if msb_bit else (byte >> (x % 8)) & 1
                bits.append(bit)
            rows.append(bits)
        return rows

    r, fmt = table(PCF_BDF_ENCODINGS)
    min2, max2, min1, max1, default = (r.get("h") for _ in range(5))
    cols = max2 - min2 + 1
    indices = [r.get("H") for _ in range(cols * (max1 - min1 + 1))]

    def index_of(code):
        b1, b2 = code >> 8, code & 0xff
        if not (min1 <= b1 <= max1 and min2 <= b2 <= max2):
            return 0xffff
        return indices[(b1 - min1) * cols + (b2 - min2)]

    return ascent, descent, metrics, glyph_bits, index_of, default


def font_table(path, overrides=None):
    """overrides: {code: (unicode_font_path, codepoint)}, characters taken from another
    encoding of the same font."""
    _, _, metrics, glyph_bits, index_of, default = read_pcf(path)
    sources = {}
    for code, (upath, cp) in (overrides or {}).items():
        u = read_pcf(upath)
        if u[4](cp) != 0xffff:
            sources[code] = (u[2], u[3], u[4](cp))
    # The cell spans the tallest ascent and deepest descent of the 256 characters.
    present = [metrics[index_of(c)] for c in range(256) if index_of(c) != 0xffff]
    ascent, descent = max(m[3] for m in present), max(m[4] for m in present)
    height, yorig = ascent + descent + 1, descent + 1
    glyphs = []
    for code in range(256):
        index = index_of(code)
        glyph_metrics, glyph_source = metrics, glyph_bits
        if code in sources:
            glyph_metrics, glyph_source, index = sources[code]
        if index == 0xffff:
            # A character the font lacks: a blank as wide as the space, as freeglut has.
            glyphs.append(bytes([metrics[index_of(32)][2]]) + bytes(((metrics[index_of(32)][2] + 7) // 8) * height))
            continue
        lsb, rsb, width, asc, desc = glyph_metrics[index]
        bits = glyph_source(index)
        row_bytes = (width + 7) // 8
        cell = bytearray(row_bytes * height)
        for gy, row in enumerate(bits):
            cy = yorig + asc - 1 - gy  # rows count up from the bottom
            if not 0 <= cy < height:
                continue
            for gx, bit in enumerate(row):
                cx = lsb + gx
                if bit and 0 <= cx < width:
                    cell[cy * row_bytes + cx // 8] |= 0x80 >> (cx % 8)
        glyphs.append(bytes([width]) + bytes(cell))
    return height, yorig, glyphs


def main():
    out = sys.argv[1]
    lines = ["// GENERATED by src/glut/gen_bitmap_fonts.py from the X fonts named below; do not edit.", ""]
    for spec in sys.argv[2:]:
        name, rest = spec.split("=", 1)
        path, *extra = rest.split(",")
        overrides = {}
        for o in extra:
            code, upath, cp = o.split(":")
            overrides[int(code, 0)] = (upath, int(cp, 0))
        height, yorig, glyphs = font_table(path, overrides)
        lines.append(f"// {name}: {path.rsplit('/', 1)[-1]}")
        for code, g in enumerate(glyphs):
            lines.append(f"constexpr unsigned char {name}_{code}[] = {{{', '.join(str(b) for b in g)}}};")
        lines.append(f"constexpr const unsigned char *{name}_chars[256] = {{")
        lines.append(", ".join(f"{name}_{c}" for c in range(256)))
        lines.append("};")
        lines.append(f"constexpr BitmapFont {name} = {{{height}, {yorig}, {name}_chars}};")
        lines.append("")
    open(out, "w").write("\n".join(lines) + "\n")


if __name__ == "__main__":
    main()
