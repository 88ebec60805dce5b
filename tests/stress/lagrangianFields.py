"""Read and edit the ascii lagrangian fields of a time folder
(<time>/lagrangian/particles/<field>), for the stress scenarios that start
from a deliberately damaged state. Python's standard library only."""

import math
import os
import re

FIELDS = ("positions", "U", "rho", "kind", "origId")


def _split(text):
    """header, count, entries, footer of an ascii list file."""
    m = re.search(r"^(\d+)\s*\n\(\s*\n", text, re.M)
    if not m:
        raise ValueError("not an ascii list field (set writeFormat ascii)")
    n = int(m.group(1))
    body_start = m.end()
    body_end = text.index("\n)", body_start)
    entries = text[body_start:body_end].split("\n")
    if len(entries) != n:
        raise ValueError(f"{n} entries announced, {len(entries)} found")
    return text[:m.start()], n, entries, text[body_end:]


def _path(time_dir, field):
    return os.path.join(time_dir, "lagrangian", "particles", field)


def read(time_dir, field):
    """The entries of a field as strings."""
    with open(_path(time_dir, field)) as f:
        return _split(f.read())[2]


def write(time_dir, field, entries):
    path = _path(time_dir, field)
    with open(path) as f:
        header, _, _, footer = _split(f.read())
    with open(path, "w") as f:
        f.write(f"{header}{len(entries)}\n(\n" + "\n".join(entries) + footer)


def vector(entry):
    """(x y z) [cell] -> [x, y, z]"""
    return [float(v) for v in entry[entry.index("(") + 1:entry.index(")")].split()]


def format_vector(v, tail=""):
    return "(" + " ".join(repr(float(c)) for c in v) + ")" + tail


def positions(time_dir):
    return [vector(e) for e in read(time_dir, "positions")]


def duplicate_particle(time_dir, index):
    """Append an exact copy of particle index (every field)."""
    for field in FIELDS:
        entries = read(time_dir, field)
        copy = entries[index]
        if field == "origId":
            copy = str(len(entries))
        write(time_dir, field, entries + [copy])


def set_vector(time_dir, field, index, value):
    entries = read(time_dir, field)
    tail = entries[index][entries[index].index(")") + 1:]
    entries[index] = format_vector(value, tail)
    write(time_dir, field, entries)


def fluid_indices(time_dir):
    return [i for i, k in enumerate(read(time_dir, "kind")) if k.strip() == "0"]


def nearest_distances(points, cell):
    """Each point's distance to its nearest other point closer than cell
    (inf where there is none; a hashed grid of that cell size, O(N))."""
    grid = {}
    for i, p in enumerate(points):
        grid.setdefault(tuple(math.floor(c / cell) for c in p), []).append(i)
    best = [math.inf] * len(points)
    for key, members in grid.items():
        for di in (-1, 0, 1):
            for dj in (-1, 0, 1):
                for dk in (-1, 0, 1):
                    for j in grid.get((key[0] + di, key[1] + dj, key[2] + dk), ()):
                        for i in members:
                            if i != j:
                                best[i] = min(best[i], math.dist(points[i], points[j]))
    return best
