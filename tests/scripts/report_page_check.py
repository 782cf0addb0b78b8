#!/usr/bin/env python3
"""Checks a `vtolsim report` page as a browser showed it (tests/scripts/check_report_browser.sh).

Usage: report_page_check.py PROBE_DOM SCREENSHOT_PNG FIGURES
  PROBE_DOM       chromium's --dump-dom of the probe copy of the page: its <title> holds the
                  JSON that the probe script wrote (every <img>'s box and whether it decoded,
                  the <script> elements, whether an injected script ran)
  SCREENSHOT_PNG  chromium's --screenshot of the page itself, at the same window size
  FIGURES         how many figures the directory holds (its *.svg files)

Fails (exit 1, saying why) unless every figure is an <img> that decoded, no script but the
probe's is in the page and none ran, and each figure inside the screenshot is drawn: its box
is not of one colour, it has dark pixels (axes, text, curves) and mostly light ones (paper).
The PNG is decoded here with zlib alone (8-bit RGB or RGBA, not interlaced: what chromium
writes), so the check needs no imaging package.
"""
import html
import json
import re
import struct
import sys
import zlib


def read_png(path):
    data = open(path, "rb").read()
    if data[:8] != b"\x89PNG\r\n\x1a\n":
        raise SystemExit(f"{path}: not a PNG")
    pos, idat, width = 8, b"", None
    while pos < len(data):
        length, kind = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + length]
        pos += 12 + length
        if kind == b"IHDR":
            width, height, depth, colour, _, _, interlace = struct.unpack(">IIBBBBB", body)
            if depth != 8 or colour not in (2, 6) or interlace:
                raise SystemExit(f"{path}: a PNG of depth {depth}, colour type {colour}, "
                                 f"interlace {interlace}: not read here")
            channels = 3 if colour == 2 else 4
        elif kind == b"IDAT":
            idat += body
        elif kind == b"IEND":
            break
    raw = zlib.decompress(idat)
    stride = width * channels
    rows, prev = [], bytearray(stride)
    for y in range(height):
        f = raw[y * (stride + 1)]
        line = bytearray(raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
        for i in range(stride):
            a = line[i - channels] if i >= channels else 0
            b = prev[i]
            c = prev[i - channels] if i >= channels else 0
            if f == 1:
                line[i] = (line[i] + a) & 0xFF
            elif f == 2:
                line[i] = (line[i] + b) & 0xFF
            elif f == 3:
                line[i] = (line[i] + ((a + b) >> 1)) & 0xFF
            elif f == 4:
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                pred = a if pa <= pb and pa <= pc else (b if pb <= pc else c)
                line[i] = (line[i] + pred) & 0xFF
        rows.append(bytes(line))
        prev = line
    return width, height, channels, rows


def region_stats(png, x0, y0, x1, y1):
    """Distinct colours, and the fractions of dark (< 100) and light (> 200) grey levels."""
    width, height, channels, rows = png
    colours, dark, light, n = set(), 0, 0, 0
    for y in range(max(0, y0), min(height, y1), 2):
        row = rows[y]
        for x in range(max(0, x0), min(width, x1), 2):
            px = row[x * channels:x * channels + 3]
            colours.add(px)
            grey = (px[0] + px[1] + px[2]) / 3
            dark += grey < 100
            light += grey > 200
            n += 1
    return len(colours), dark / max(n, 1), light / max(n, 1)


def main():
    if len(sys.argv) != 4:
        raise SystemExit(__doc__)
    dom_path, png_path, figures = sys.argv[1], sys.argv[2], int(sys.argv[3])
    dom = open(dom_path, encoding="utf-8").read()
    m = re.search(r"<title>(.*?)</title>", dom, re.S)
    if not m:
        raise SystemExit(f"{dom_path}: no <title>: the probe did not run")
    try:
        probe = json.loads(html.unescape(m.group(1)))
    except ValueError:
        raise SystemExit(f"{dom_path}: the probe did not finish; the title is {m.group(1)[:200]!r}")
    failures = []
    if probe["injected"]:
        failures.append("an injected script ran: " + probe["injected"])
    if probe["scripts"] != 1:
        failures.append(f"{probe['scripts']} <script> elements, not only the probe's")
    images = probe["images"]
    if len(images) != figures:
        failures.append(f"{len(images)} <img> elements for {figures} figures")
    png = read_png(png_path)
    width, height = png[0], png[1]
    seen = 0
    for img in images:
        name, (x, y, w, h) = img["alt"], img["box"]
        if not img["decoded"]:
            failures.append(f"{name}: the image did not decode")
            continue
        if w < 200 or h < 100:
            failures.append(f"{name}: drawn {w:.0f}x{h:.0f} px, too small to read")
        x0, y0, x1, y1 = int(x) + 2, int(y) + 2, int(x + w) - 2, int(y + h) - 2
        if y1 > height or x1 > width:
            continue  # below the screenshot
        seen += 1
        colours, dark, light = region_stats(png, x0, y0, x1, y1)
        print(f"{name}: box {x0},{y0}-{x1},{y1}: {colours} colours, {dark:.1%} dark, "
              f"{light:.1%} light")
        if colours < 8 or dark < 0.002 or light < 0.5:
            failures.append(f"{name}: its box in the screenshot is not a drawn figure "
                            f"({colours} colours, {dark:.1%} dark, {light:.1%} light)")
    if seen < min(2, figures):
        failures.append(f"only {seen} figures inside the {width}x{height} screenshot")
    for f in failures:
        print("FAIL: " + f)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
