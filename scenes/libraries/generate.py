#!/usr/bin/env python3
"""Writes one sample-grid scene per standard include library (textures.inc, woods.inc,
stones1.inc, stones2.inc, glass.inc, metals.inc, golds.inc, skies.inc, finish.inc): every
texture, pigment, normal, finish, material and interior the library declares, on a ball of
its own, in declaration order, row by row. Run from the repository root:

    python3 scenes/libraries/generate.py [INCLUDE_DIR] [--readme]

With --readme it also prints the README gallery (the images and the samples' names).

The scenes are ours; the libraries are read where POV-Ray installs them.
"""
import math
import os
import re
import sys

ARGS = [a for a in sys.argv[1:] if not a.startswith("--")]
INCLUDE = ARGS[0] if ARGS else "/usr/share/povray-3.7/include"
OUT = os.path.dirname(os.path.abspath(__file__))
LIBRARIES = [
    "textures.inc", "woods.inc", "stones1.inc", "stones2.inc", "glass.inc",
    "metals.inc", "golds.inc", "skies.inc", "finish.inc",
]
KINDS = ("texture", "pigment", "normal", "finish", "material", "interior", "sky_sphere")
# What a library needs included before it, as POV-Ray's own documentation says.
NEEDS = {
    "woods.inc": ["colors.inc"],
    "stones1.inc": ["colors.inc"],
    "stones2.inc": ["colors.inc"],
    "glass.inc": ["colors.inc"],
    "textures.inc": ["colors.inc"],
    "metals.inc": ["colors.inc"],
    "golds.inc": ["colors.inc"],
    "skies.inc": ["colors.inc"],
}


def strip_comments(text):
    """The text with its `//` and `/* */` comments blanked, strings kept."""
    out = []
    i, n = 0, len(text)
    while i < n:
        c = text[i]
        if c == '"':
            j = text.find('"', i + 1)
            j = n if j < 0 else j + 1
            out.append(text[i:j])
            i = j
        elif text.startswith("//", i):
            j = text.find("\n", i)
            i = n if j < 0 else j
            out.append(" ")
        elif text.startswith("/*", i):
            j = text.find("*/", i + 2)
            i = n if j < 0 else j + 2
            out.append(" ")
        else:
            out.append(c)
            i += 1
    return "".join(out)


def declarations(path):
    """(name, kind) of each `#declare NAME = KIND …` in the file, in order; a name
    declared as another name takes that one's kind."""
    text = strip_comments(open(path, encoding="latin-1").read())
    known = {}
    out = []
    # Only declarations outside macro bodies: a stack of the open blocks.
    blocks = []
    for m in re.finditer(
        r"#\s*(macro|if|ifdef|ifndef|while|for|switch|end|declare)\b\s*(\w+)?\s*(=)?\s*(\w+)?",
        text,
    ):
        word, name, eq, value = m.groups()
        if word == "end":
            if blocks:
                blocks.pop()
            continue
        if word != "declare":
            blocks.append(word)
            continue
        if "macro" in blocks or not eq or not name or not value:
            continue
        kind = value if value in KINDS else known.get(value)
        if kind is None:
            continue
        known[name] = kind
        if name not in [n for n, _ in out]:
            out.append((name, kind))
    return out


def sample(name, kind):
    if kind == "texture":
        return f"texture {{ {name} }}"
    if kind == "pigment":
        return f"pigment {{ {name} }}"
    if kind == "normal":
        return f"pigment {{ rgb <0.8, 0.75, 0.7> }} normal {{ {name} }}"
    if kind == "finish":
        return f"pigment {{ rgb <0.8, 0.45, 0.2> }} finish {{ {name} }}"
    if kind == "material":
        return f"material {{ {name} }}"
    if kind == "interior":
        return f"pigment {{ rgbf <1, 1, 1, 0.95> }} interior {{ {name} }}"
    raise ValueError(kind)


def write_scene(lib):
    decls = declarations(os.path.join(INCLUDE, lib))
    skies = [n for n, k in decls if k == "sky_sphere"]
    items = [(n, k) for n, k in decls if k != "sky_sphere"]
    stem = lib.replace(".inc", "")
    lines = [
        f"// Every texture, pigment, normal, finish, material and interior that {lib}",
        "// declares, one ball each, in declaration order from the top left, row by row.",
        "// Made by scenes/libraries/generate.py; the names are listed in README.md.",
        "#version 3.7;",
        "global_settings { assumed_gamma 1.0 max_trace_level 10 }",
    ]
    for inc in NEEDS.get(lib, []) + [lib]:
        lines.append(f'#include "{inc}"')
    # One scene per sky: a sky_sphere alone fills the background.
    for name in skies:
        sky_lines = [
            f"// {name} of {lib}, seen looking up from the ground.",
            "// Made by scenes/libraries/generate.py.",
        ] + lines[3:] + [
            "camera { location <0, 1, 0> look_at <0, 1.4, 1> angle 90 right x*image_width/image_height }",
            f"sky_sphere {{ {name} }}",
            "plane { y, 0 pigment { rgb <0.3, 0.28, 0.2> } }",
            "light_source { <-20, 30, -40> color rgb 1 }",
        ]
        write(f"{stem}-{name}", sky_lines)
    if not items:
        return stem, [(n, "sky_sphere") for n in skies]
    n = len(items)
    cols = max(1, math.ceil(math.sqrt(n * 4 / 3)))
    rows = math.ceil(n / cols)
    # A distant camera with a narrow angle, so the balls look nearly alike across the grid.
    span = max(cols, rows * 4 / 3)
    distance = 60.0
    angle = math.degrees(2 * math.atan(span / 2 / distance))
    cx, cy = (cols - 1) / 2, -(rows - 1) / 2
    lines += [
        "background { rgb <0.35, 0.38, 0.45> }",
        f"camera {{ location <{cx}, {cy}, {-distance}> look_at <{cx}, {cy}, 0> "
        f"angle {angle:.6f} right x*image_width/image_height }}",
        "light_source { <-40, 60, -80> color rgb 1 }",
        "light_source { <60, 20, -60> color rgb 0.35 shadowless }",
        "// A checkered wall behind the balls, for what they reflect and let through.",
        "plane { z, 1 pigment { checker rgb 0.25 rgb 0.45 scale 0.5 } }",
    ]
    for i, (name, kind) in enumerate(items):
        x, y = i % cols, -(i // cols)
        lines.append(f"sphere {{ <{x}, {y}, 0>, 0.45 {sample(name, kind)} }} // {name}")
    write(stem, lines)
    return stem, [(n, "sky_sphere") for n in skies] + items


def write(stem, lines):
    with open(os.path.join(OUT, f"{stem}.pov"), "w") as f:
        f.write("\n".join(lines) + "\n")


def gallery(results):
    """The README gallery: each library's image and its samples' names in order."""
    out = ["| library | samples (row by row from the top left) | POV-Ray 3.7 and povrs |", "|---|---|---|"]
    for lib, (stem, items) in zip(LIBRARIES, results):
        grid = [n for n, k in items if k != "sky_sphere"]
        skies = [n for n, k in items if k == "sky_sphere"]
        images = []
        if grid:
            images.append(f"![{stem}](reference/library-{stem}.png)")
        for sky in skies:
            images.append(f"![{sky}](reference/library-{stem}-{sky.lower().replace('_', '-')}.png)")
        names = ", ".join(f"`{n}`" for n in grid)
        if skies:
            names = (names + "; " if names else "") + "skies: " + ", ".join(f"`{n}`" for n in skies)
        out.append(f"| `{lib}` | {names} | {' '.join(images)} |")
    return "\n".join(out)


if __name__ == "__main__":
    results = [write_scene(lib) for lib in LIBRARIES]
    if "--readme" in sys.argv:
        print(gallery(results))
    else:
        for stem, items in results:
            print(f"{stem}: {len(items)} samples")
