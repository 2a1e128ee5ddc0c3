"""PNG encoding for the texture scripts (standard library only)."""
import struct
import zlib

GREY, RGB = 0, 2  # PNG colour types


def png_bytes(rows, width, height, colour_type):
    """An 8-bit PNG of `rows` (bytes each, top row first) of the colour type."""

    def chunk(kind, data):
        body = kind + data
        return struct.pack(">I", len(data)) + body + struct.pack(">I", zlib.crc32(body) & 0xFFFFFFFF)

    raw = b"".join(b"\x00" + row for row in rows)  # filter type 0 per row
    header = struct.pack(">IIBBBBB", width, height, 8, colour_type, 0, 0, 0)
    return (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", header) + chunk(b"IDAT", zlib.compress(raw, 9)) +
            chunk(b"IEND", b""))
