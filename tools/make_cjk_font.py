#!/usr/bin/env python3
"""Makes assets/fonts/NotoSansSC-tutor.otf: the glyphs of Noto Sans CJK SC that the message
catalogue's strings and the glossary's terms use (every character of i18n/*/*.ftl and
i18n/glossary.md from U+2000 up, plus the ASCII and
Latin-1 letters so a label can be drawn in one font), and assets/fonts/OFL.txt, its licence.

src/text.rs draws a character with DejaVu Sans when DejaVu has it and with this subset when not;
tests/i18n.rs fails when a catalogue string has a character that neither has, which is when to
run this script again:

    apt-get update && apt-get install fonts-noto-cjk   # Debian's 1:20220127+repack1-1
    pip install fonttools                              # 4.69.1 made the committed file
    python3 tools/make_cjk_font.py

The output depends only on the catalogue, the Debian font and fontTools' version: the same
inputs give the same bytes (no timestamps are rewritten).
"""
import pathlib
import re
import sys

from fontTools import subset
from fontTools.ttLib import TTCollection

ROOT = pathlib.Path(__file__).resolve().parent.parent
SOURCE = pathlib.Path("/usr/share/fonts/opentype/noto/NotoSansCJK-Regular.ttc")
COPYRIGHT = pathlib.Path("/usr/share/doc/fonts-noto-cjk/copyright")
FACE = "Noto Sans CJK SC"
OUT = ROOT / "assets" / "fonts" / "NotoSansSC-tutor.otf"
LICENCE = ROOT / "assets" / "fonts" / "OFL.txt"


def catalogue_characters():
    chars = set(chr(c) for c in range(0x20, 0x7F)) | set(chr(c) for c in range(0xA0, 0x100))
    for ftl in sorted((ROOT / "i18n").glob("*/*.ftl")) + [ROOT / "i18n" / "glossary.md"]:
        for line in ftl.read_text(encoding="utf-8").splitlines():
            # Comments are not shown to anyone.
            if not line.lstrip().startswith("#"):
                chars.update(c for c in line if ord(c) >= 0x2000)
    return "".join(sorted(chars))


def face_index(collection):
    for i, font in enumerate(collection.fonts):
        if font["name"].getDebugName(4) == FACE:
            return i
    sys.exit(f"{SOURCE} has no face named {FACE!r}")


def licence_text(copyright_line):
    text = COPYRIGHT.read_text(encoding="utf-8")
    block = text.split("License: SIL-1.1\n", 2)[-1]
    lines = []
    for line in block.splitlines():
        if line and not line.startswith(" "):
            break
        lines.append("" if line.strip() == "." else line[1:])
    body = "\n".join(lines).strip("\n")
    return (
        f"{FACE}, subset for tutor by tools/make_cjk_font.py (from Debian's fonts-noto-cjk).\n"
        f"{copyright_line}\n\nThis Font Software is licensed under the SIL Open Font License, "
        f"Version 1.1.\n\n{body}\n"
    )


def main():
    if not SOURCE.exists():
        sys.exit(f"{SOURCE} is missing: apt-get install fonts-noto-cjk")
    collection = TTCollection(str(SOURCE))
    index = face_index(collection)
    copyright_line = collection.fonts[index]["name"].getDebugName(0)
    chars = catalogue_characters()
    options = subset.Options()
    options.font_number = index
    options.layout_features = ["kern", "vert"]
    options.name_IDs = [0, 1, 2, 3, 4, 5, 6, 13, 14]
    options.notdef_outline = True
    options.recalc_timestamp = False
    options.hinting = False
    font = subset.load_font(str(SOURCE), options)
    subsetter = subset.Subsetter(options)
    subsetter.populate(text=chars)
    subsetter.subset(font)
    OUT.parent.mkdir(parents=True, exist_ok=True)
    subset.save_font(font, str(OUT), options)
    LICENCE.write_text(licence_text(copyright_line), encoding="utf-8")
    cjk = sum(1 for c in chars if ord(c) >= 0x2000)
    print(f"{OUT.relative_to(ROOT)}: {OUT.stat().st_size} bytes, {cjk} characters from U+2000 up")


if __name__ == "__main__":
    main()
