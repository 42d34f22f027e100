#!/usr/bin/python3
# SPDX-License-Identifier: MIT
"""The test of `rsr render`: valid PNG and well-formed SVG, and clear errors.

    check-render.py RSR MAPS_DIR [PNG_READBACK]

PNG files are checked here byte by byte (signature, chunk CRCs, the image
data inflating to the size IHDR promises) and decoded by libpng through
PNG_READBACK; without it (rsr built without libpng) PNG output must fail
with a clear message instead.
"""
import os
import re
import struct
import subprocess
import sys
import tempfile
import xml.etree.ElementTree as ET
import zlib

SVG = "{http://www.w3.org/2000/svg}"
failures = []


def check(cond, message):
    if not cond:
        failures.append(message)
        print("FAIL", message)
    return cond


def run(rsr, *args):
    r = subprocess.run([rsr, "render", *args], capture_output=True, text=True, timeout=120)
    return r.returncode, r.stdout, r.stderr


def png_chunks(data):
    """[(type, body)], checking the signature and every CRC."""
    if data[:8] != b"\x89PNG\r\n\x1a\n":
        raise ValueError("bad PNG signature %r" % data[:8])
    pos, chunks = 8, []
    while pos < len(data):
        (length,) = struct.unpack(">I", data[pos:pos + 4])
        kind, body = data[pos + 4:pos + 8], data[pos + 8:pos + 8 + length]
        (crc,) = struct.unpack(">I", data[pos + 8 + length:pos + 12 + length])
        if zlib.crc32(kind + body) != crc:
            raise ValueError("bad CRC in chunk %r" % kind)
        chunks.append((kind, body))
        pos += 12 + length
    if not chunks or chunks[0][0] != b"IHDR" or chunks[-1][0] != b"IEND":
        raise ValueError("chunks must run from IHDR to IEND")
    return chunks


def check_png(path, want_w, want_h, readback):
    with open(path, "rb") as f:
        data = f.read()
    try:
        chunks = png_chunks(data)
    except ValueError as e:
        return check(False, "%s: %s" % (path, e))
    w, h, depth, colour = struct.unpack(">IIBB", chunks[0][1][:10])
    check((w, h) == (want_w, want_h), "%s is %dx%d, expected %dx%d" % (path, w, h, want_w, want_h))
    check((depth, colour) == (8, 2), "%s: expected 8-bit RGB" % path)
    raw = zlib.decompress(b"".join(body for kind, body in chunks if kind == b"IDAT"))
    check(len(raw) == h * (1 + 3 * w), "%s: image data has %d bytes" % (path, len(raw)))
    r = subprocess.run([readback, path], capture_output=True, text=True)
    check(r.returncode == 0 and r.stdout.split() == [str(w), str(h)],
          "%s: libpng cannot read it back: %s" % (path, r.stderr.strip()))


def check_svg(path, rectangles, path_cells):
    try:
        root = ET.parse(path).getroot()
    except ET.ParseError as e:
        return check(False, "%s is not well-formed XML: %s" % (path, e))
    check(root.tag == SVG + "svg", "%s: root is %s" % (path, root.tag))
    check(int(root.get("width")) > 0 and int(root.get("height")) > 0, "%s: no size" % path)
    rects = root.findall(".//" + SVG + "rect")
    check(len(rects) == rectangles + 1, "%s: %d rect elements for %d rectangles"
          % (path, len(rects), rectangles))
    lines = root.findall(".//" + SVG + "polyline")
    if path_cells:
        check(len(lines) == 1 and len(lines[0].get("points").split()) == path_cells,
              "%s: the path polyline does not have %d points" % (path, path_cells))
    else:
        check(not lines, "%s: a path where none was asked for" % path)


def numbers(stdout):
    """(width, height, scale, rectangles, path cells or 0) from render's report line."""
    m = re.search(r"(\d+)x(\d+) cells at (\d+) px, (\d+) rectangles", stdout)
    cells = re.search(r"over (\d+) cells", stdout)
    return tuple(map(int, m.groups())) + (int(cells.group(1)) if cells else 0,)


def main():
    rsr, maps = sys.argv[1], sys.argv[2]
    readback = sys.argv[3] if len(sys.argv) > 3 and sys.argv[3] else None
    den = os.path.join(maps, "den101d.map")
    with tempfile.TemporaryDirectory() as tmp:
        out = lambda name: os.path.join(tmp, name)
        for args, svg in [((den, "--path", "10", "26", "60", "20"), "den.svg"),
                          ((den, "--4", "--scale", "3"), "den4.svg"),
                          ((den, "--path", "10", "26", "60", "20", "--scale", "1"), "den1.svg")]:
            rc, so, se = run(rsr, *args, "--out", out(svg))
            if check(rc == 0, "render %s exited %d: %s" % (" ".join(args), rc, se)):
                w, h, scale, rects, cells = numbers(so)
                check_svg(out(svg), rects, cells)
            png = svg.replace(".svg", ".png")
            rc, so, se = run(rsr, *args, "--out", out(png))
            if readback:
                if check(rc == 0, "render %s to PNG exited %d: %s" % (" ".join(args), rc, se)):
                    w, h, scale, rects, cells = numbers(so)
                    check_png(out(png), w * scale, h * scale, readback)
            else:
                check(rc == 2 and "libpng" in se, "PNG without libpng: %d %s" % (rc, se))
        # The default output name, in the current folder.
        rc, so, se = subprocess.run([rsr, "render", den], cwd=tmp, capture_output=True,
                                    text=True).returncode, None, None
        check(rc == 0 and os.path.exists(out("den101d.svg")), "default --out den101d.svg")
        for bad, why in [((den, "--out", out("x.gif")), ".svg or .png"),
                         ((den, "--scale", "0"), "--scale"), ((den, "--scale", "x"), "--scale"),
                         ((den, "--path", "1", "2"), "SX SY GX GY"),
                         ((den, "--path", "a", "2", "3", "4"), "not a coordinate"),
                         ((den, "--bogus"), "unknown option"),
                         ((os.path.join(tmp, "missing.map"),), "cannot load"),
                         ((den, "--path", "0", "0", "60", "20"), "blocked"),
                         ((den, "--out", os.path.join(tmp, "no", "such", "dir.svg")), "cannot write")]:
            rc, so, se = run(rsr, *bad)
            check(rc == 2 and why in se, "render %s: exit %d, stderr %r" % (" ".join(bad), rc, se))
        rc, so, se = run(rsr, "--help")
        check(rc == 0 and "--path SX SY GX GY" in so, "render --help")
    print("%d failures" % len(failures))
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
