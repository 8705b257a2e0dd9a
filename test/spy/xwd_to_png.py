#!/usr/bin/python3
"""Converts an X window dump (xwd -root, as from Xvfb) to PNG, cropped to the non-black part.

usage: xwd_to_png.py IN.xwd OUT.png [--max-bytes N] [--text-rows]

Prints "WIDTHxHEIGHT BYTES" of the PNG written; with --text-rows also the number of rows of text
in lcm-spy's channel table (bands of dark pixels between the table header and the Clear button) and
their y coordinates, comma-separated ("800x600 9624 7 27,43,59,75,91,107,123"). Only what Xvfb produces is read: a ZPixmap,
TrueColor or DirectColor, 24 or 32 bits per pixel, 8 bits per channel. Uses Pillow (Debian's
python3-pil, which python3-matplotlib depends on); no ImageMagick or netpbm needed. With
--max-bytes the PNG is re-encoded with fewer colours (an adaptive palette) when it is larger.
"""
import struct
import sys

from PIL import Image

XWD_HEADER_WORDS = 25
ZPIXMAP = 2
TRUE_COLOR, DIRECT_COLOR = 4, 5


def read_xwd(path):
    with open(path, "rb") as f:
        data = f.read()
    if len(data) < 4 * XWD_HEADER_WORDS:
        raise ValueError(f"{path}: too short for an XWD header ({len(data)} bytes)")
    # The header is big-endian unless the file was written on a machine that wrote it otherwise:
    # the first word is the header size and the second the version (7).
    order = ">"
    if struct.unpack(">I", data[4:8])[0] != 7:
        order = "<"
        if struct.unpack("<I", data[4:8])[0] != 7:
            raise ValueError(f"{path}: not an XWD file (version is not 7)")
    h = struct.unpack(order + "25I", data[: 4 * XWD_HEADER_WORDS])
    (header_size, _version, pixmap_format, _depth, width, height, _xoffset, byte_order,
     _bitmap_unit, _bit_order, _pad, bits_per_pixel, bytes_per_line, visual_class,
     red_mask, green_mask, blue_mask, bits_per_rgb, _cmap_entries, ncolors) = h[:20]
    if pixmap_format != ZPIXMAP or visual_class not in (TRUE_COLOR, DIRECT_COLOR):
        raise ValueError(f"{path}: format {pixmap_format}, visual class {visual_class}: "
                         "only ZPixmap TrueColor dumps are supported")
    if bits_per_rgb != 8 or (red_mask, green_mask, blue_mask) != (0xFF0000, 0xFF00, 0xFF):
        raise ValueError(f"{path}: colour masks {red_mask:#x} {green_mask:#x} {blue_mask:#x}, "
                         f"{bits_per_rgb} bits: only 8-bit RGB is supported")
    if bits_per_pixel == 32:
        raw_mode = "BGRX" if byte_order == 0 else "XRGB"
    elif bits_per_pixel == 24:
        raw_mode = "BGR" if byte_order == 0 else "RGB"
    else:
        raise ValueError(f"{path}: {bits_per_pixel} bits per pixel: only 24 and 32 are supported")
    offset = header_size + 12 * ncolors  # the window name ends the header; then the colour map
    pixels = data[offset: offset + bytes_per_line * height]
    if len(pixels) < bytes_per_line * height:
        raise ValueError(f"{path}: truncated ({len(pixels)} of {bytes_per_line * height} pixel bytes)")
    return Image.frombuffer("RGB", (width, height), pixels, "raw", raw_mode, bytes_per_line, 1)


def main(argv):
    args = [a for a in argv[1:]]
    max_bytes = None
    text_rows = "--text-rows" in args
    if text_rows:
        args.remove("--text-rows")
    if "--max-bytes" in args:
        i = args.index("--max-bytes")
        max_bytes = int(args[i + 1])
        del args[i: i + 2]
    if len(args) != 2:
        print(__doc__.strip().splitlines()[2], file=sys.stderr)
        return 2
    src, dst = args
    try:
        image = read_xwd(src)
    except (OSError, ValueError) as e:
        print(f"xwd_to_png: {e}", file=sys.stderr)
        return 1
    box = image.getbbox()  # the bounding box of the non-black pixels: the windows on the root
    if box is None:
        print(f"xwd_to_png: {src}: the screen is all black (no window mapped?)", file=sys.stderr)
        return 1
    image = image.crop(box)
    image.save(dst, optimize=True)
    for colours in (256, 64, 16):
        size = _size(dst)
        if max_bytes is None or size <= max_bytes:
            break
        image.quantize(colors=colours).save(dst, optimize=True)
    line = f"{image.width}x{image.height} {_size(dst)}"
    if text_rows:
        rows = table_rows(image.convert("RGB"))
        line += f" {len(rows)} " + ",".join(str(y) for y in rows)
    print(line)
    return 0


def table_rows(image, dark=100, min_dark=8, max_gap=2):
    """The rows of text in the table of a window at the top left of the image, as the middle
    scanline of each: bands of scanlines with more than min_dark dark (text) pixels (the grid lines
    are lighter), bands at most max_gap scanlines apart joined (a descender, an underscore), less
    the first (the column headers) and the last (the Clear button)."""
    grey = image.convert("L")
    width, height = grey.size
    pixels = grey.load()
    text = [sum(1 for x in range(width) if pixels[x, y] < dark) > min_dark for y in range(height)]
    bands = []  # [first, last] scanline
    for y, t in enumerate(text):
        if not t:
            continue
        if bands and y - bands[-1][1] - 1 <= max_gap:
            bands[-1][1] = y
        else:
            bands.append([y, y])
    return [(a + b) // 2 for a, b in bands[1:-1]]


def _size(path):
    with open(path, "rb") as f:
        return len(f.read())


if __name__ == "__main__":
    sys.exit(main(sys.argv))
