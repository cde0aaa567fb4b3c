#!/usr/bin/env python3
"""A journal's checks of one figure PDF, as poppler-utils reads it back.

    check_figure_pdf.py FIGURE.pdf WIDTH [HEIGHT]

WIDTH and HEIGHT as spp takes them (8.6cm, 86mm, 3.4in, 244pt), or a
figure file (FILE.toml) whose width and height (where it gives one) the
page must have.

- pdffonts: every font is embedded;
- pdfinfo: the page is WIDTH_PT (and HEIGHT_PT, where given) to 0.1 mm;
- pdftotext -bbox: no word set under 5 pt (sub- and superscripts included)
  and no two words' boxes overlapping;
- pdfimages -list: no bitmap.

Prints one line a failure and exits 1 if there is any; 0 otherwise.
"""
import re
import subprocess
import sys
import xml.etree.ElementTree as ElementTree

# DejaVu Sans: a word's box (ascender to descender) is this many times its size.
BOX_PER_POINT = (1901 + 483) / 2048
SMALLEST_POINTS = 5.0
TOLERANCE_PT = 0.1 / 25.4 * 72  # 0.1 mm


def run(*args):
    return subprocess.run(args, check=True, capture_output=True, text=True).stdout


def fonts(pdf):
    rows = run("pdffonts", pdf).splitlines()[2:]
    problems = []
    if not rows:
        problems.append("pdffonts lists no font (the text is not text)")
    for row in rows:
        # name type encoding emb sub uni object ID: the emb column is the 4th from the end but 3.
        fields = row.split()
        if len(fields) < 7 or fields[-5] != "yes":
            problems.append(f"font not embedded: {row.strip()}")
    return problems


def page_size(pdf, width, height):
    text = run("pdfinfo", pdf)
    match = re.search(r"Page size:\s+([\d.]+) x ([\d.]+) pts", text)
    if not match:
        return ["pdfinfo gives no page size"]
    w, h = float(match.group(1)), float(match.group(2))
    problems = []
    if abs(w - width) > TOLERANCE_PT:
        problems.append(f"page width {w} pt, asked for {width:.2f} pt")
    if height is not None and abs(h - height) > TOLERANCE_PT:
        problems.append(f"page height {h} pt, asked for {height:.2f} pt")
    return problems


def words(pdf):
    text = run("pdftotext", "-bbox", pdf, "-")
    text = re.sub(r"<!DOCTYPE[^>]*>", "", text)
    root = ElementTree.fromstring(text)
    out = []
    for w in root.iter("{http://www.w3.org/1999/xhtml}word"):
        box = [float(w.get(k)) for k in ("xMin", "yMin", "xMax", "yMax")]
        out.append((w.text or "", box))
    return out


def text_problems(pdf):
    found = words(pdf)
    problems = []
    if not found:
        problems.append("pdftotext finds no words")
    for text, (x0, y0, x1, y1) in found:
        size = (y1 - y0) / BOX_PER_POINT
        if size < SMALLEST_POINTS - 0.01:
            problems.append(f'"{text}" is set at {size:.2f} pt, under {SMALLEST_POINTS} pt')
    for i, (a, (ax0, ay0, ax1, ay1)) in enumerate(found):
        for b, (bx0, by0, bx1, by1) in found[i + 1:]:
            # Overlap by more than a pixel at 300 dpi: a letter and its
            # subscript (h_H) are two words to pdftotext, set on whole
            # pixels, and may touch by that much.
            dx = min(ax1, bx1) - max(ax0, bx0)
            dy = min(ay1, by1) - max(ay0, by0)
            if dx > 0.25 and dy > 0.25:
                problems.append(f'"{a}" and "{b}" overlap ({dx:.2f} x {dy:.2f} pt)')
    return problems


def images(pdf):
    rows = run("pdfimages", "-list", pdf).splitlines()[2:]
    return [f"a bitmap in the figure: {row.strip()}" for row in rows if row.strip()]


POINTS_PER = {"cm": 72 / 2.54, "mm": 72 / 25.4, "in": 72.0, "pt": 1.0}


def points(length):
    match = re.fullmatch(r"([\d.]+)(cm|mm|in|pt)", length)
    if not match:
        raise SystemExit(f"not a length: {length}")
    return float(match.group(1)) * POINTS_PER[match.group(2)]


def expected(args):
    if args[0].endswith(".toml"):
        import tomllib
        with open(args[0], "rb") as f:
            figure = tomllib.load(f)
        columns = figure.get("columns", len(figure.get("panel", [])))
        width = figure.get("width", "17.8cm" if columns > 1 else "8.6cm")
        height = figure.get("height")
        return points(width), points(height) if height else None
    return points(args[0]), points(args[1]) if len(args) > 1 else None


def main():
    if len(sys.argv) not in (3, 4):
        print(__doc__, file=sys.stderr)
        return 2
    pdf = sys.argv[1]
    width, height = expected(sys.argv[2:])
    problems = fonts(pdf) + page_size(pdf, width, height) + text_problems(pdf) + images(pdf)
    for p in problems:
        print(f"{pdf}: {p}")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
