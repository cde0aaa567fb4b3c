"""Python values as the TOML text of scene overrides (``--set KEY=VALUE``).

spp reads every value with toml++ (scene/overrides.cpp), so this side only
writes: the shortest repr of a float (which reads back to the same double),
JSON's escapes for strings (a subset of TOML's), arrays and inline tables.
"""
import json
import math
import numbers
from collections.abc import Mapping


def value(v):
    """The TOML text of one value."""
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, numbers.Integral):
        return str(int(v))
    if isinstance(v, numbers.Real):
        x = float(v)
        if math.isnan(x):
            return "nan"
        if math.isinf(x):
            return "inf" if x > 0 else "-inf"
        text = repr(x)
        # repr gives "1e-05" and "1.5": both TOML floats; "1e+16" too.
        return text
    if isinstance(v, str):
        # TOML has no raw DEL in a basic string; JSON leaves it as it is.
        return json.dumps(v, ensure_ascii=False).replace("\x7f", "\\u007f")
    if isinstance(v, Mapping):
        return "{ " + ", ".join(f"{key(k)} = {value(x)}" for k, x in v.items()) + " }"
    if hasattr(v, "tolist"):  # a numpy array or scalar
        return value(v.tolist())
    if isinstance(v, (list, tuple)):
        return "[" + ", ".join(value(x) for x in v) + "]"
    raise TypeError(f"spp: no TOML value for {type(v).__name__} {v!r}")


def key(k):
    """A key as TOML writes it: bare where it can be, quoted otherwise."""
    k = str(k)
    if k and all(c.isascii() and (c.isalnum() or c in "_-") for c in k):
        return k
    return value(k)


def overrides(items):
    """[(dotted key, TOML text)] from {dotted key: Python value}."""
    return [(str(k), value(v)) for k, v in items.items()]


def flatten(prefix, section):
    """A section given as a dict, as overrides of its dotted keys: nested dicts
    become subtables key by key, so that each key is checked and named alone."""
    if not isinstance(section, Mapping):
        raise TypeError(f"spp: {prefix} must be a dict of its keys, got {type(section).__name__}")
    out = []
    for k, v in section.items():
        dotted = f"{prefix}.{k}"
        if isinstance(v, Mapping) and v:
            out += flatten(dotted, v)
        else:
            out.append((dotted, value(v)))
    return out
