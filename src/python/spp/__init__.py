"""spp for Python: scenes, runs, classifications, sweeps and renders of the
deformable self-propelled particle, computed by the same pipeline as the
``spp`` program (docs/python.md).

    >>> import spp
    >>> scene = spp.load_scene("scenes/gravity/zigzag1.toml", **{"model.g": 1.1})
    >>> spp.classify(scene)["motion"]
    >>> traj = spp.simulate(scene, every=0.01)      # numpy arrays traj.t, traj.phi, ...

Every run releases the GIL (threads run in parallel), answers Ctrl-C with
KeyboardInterrupt within a fraction of a second (its files whole or gone),
and takes ``progress=callable(done, total)``. Bad input raises
spp.InputError (a ValueError) with spp's own message; a run that blows up
raises spp.NumericalFailure with its time and state.
"""
import json
import os
import sys
import tempfile

from . import _core

try:
    import numpy  # noqa: F401  (the arrays spp returns)
except ImportError as missing:
    # pyenv or a virtual environment first on PATH finds the package but not
    # the numpy of the interpreter it was built for: say which one that is.
    raise ImportError(
        f"spp needs numpy, which {os.path.realpath(sys.executable)} lacks: spp was built for "
        f"{_core.built_for}; run that interpreter (its python3-numpy), or build spp with "
        "-DPython_EXECUTABLE=" + sys.executable) from missing

from . import _tables, _toml
from ._core import InputError, NumericalFailure
from ._tables import Table

__all__ = [
    "Scene", "Table", "Trajectory", "InputError", "NumericalFailure", "load_scene", "simulate",
    "classify", "basins", "sweep", "continue_branch", "continue_scan", "render_still", "render",
    "portrait", "figure",
]

COLUMNS = ("t", "x", "y", "v1", "v2", "S11", "S12", "v", "phi", "s", "theta", "psi")
_SECTIONS = ("model", "initial", "integrator", "time", "render", "portrait", "basins")
_FIGURE_EXTENSIONS = (".png", ".pdf", ".svg", ".eps")


class Scene:
    """A validated scene: from a file (spp.load_scene) or from its sections.

    ``Scene(model={"g": 1.1, "gamma": 3}, initial={"v": [0.5, 0.1]})`` gives the
    scene file with those keys, every other key at its default; each key is
    checked and named as in a file. Scenes are immutable: ``replace`` gives a
    new one.
    """

    def __init__(self, *, title=None, model=None, initial=None, integrator=None, time=None,
                 render=None, portrait=None, basins=None):
        given = dict(model=model, initial=initial, integrator=integrator, time=time,
                     render=render, portrait=portrait, basins=basins)
        overrides = [] if title is None else [("title", _toml.value(title))]
        for name in _SECTIONS:
            if given[name] is not None:
                overrides += _toml.flatten(name, given[name])
        self._data = _core.scene_from_overrides(overrides)

    @classmethod
    def _of(cls, data):
        scene = cls.__new__(cls)
        scene._data = data
        return scene

    def replace(self, **overrides):
        """A new scene with these keys changed, as ``--set`` changes them:
        ``scene.replace(**{"model.g": 1.1, "time.duration": 50.0})``. A scene
        from a file reads the file again."""
        return Scene._of(self._data.replace(_toml.overrides(overrides)))

    def to_toml(self):
        """The scene with every value resolved, defaults included: the
        scene.toml a render folder keeps, which spp reads back to this scene."""
        return self._data.to_toml()

    def to_dict(self):
        """The same as run.json records it (a dict of its sections)."""
        return json.loads(self._data.to_json())

    @property
    def path(self):
        """The scene file, or None for a scene made in Python."""
        return self._data.path if self._data.from_file else None

    @property
    def title(self):
        return self._data.title

    @property
    def overrides(self):
        """The (key, TOML value) pairs applied to the file, in order."""
        return list(self._data.overrides)

    def __repr__(self):
        where = self.path if self.path is not None else "Scene(...)"
        changed = "".join(f", {k}={v}" for k, v in self.overrides)
        return f"<spp.Scene {where}{changed}>"


class Trajectory(Table):
    """The samples of ``spp simulate --csv``: one float64 array a column
    (t, x, y, v1, v2, S11, S12, v, phi, s, theta, psi), the same doubles."""

    def __repr__(self):
        return f"<spp trajectory: {len(self)} samples of {', '.join(self.columns)}>"


def load_scene(path, **overrides):
    """Reads and validates a scene file; keyword arguments override its keys as
    ``--set`` does: ``load_scene(path, **{"model.g": 1.1})``. Raises
    InputError (file:line:column, the key, what is wrong)."""
    return Scene._of(_core.load_scene(os.fspath(path), _toml.overrides(overrides)))


def _scene(scene):
    if isinstance(scene, Scene):
        return scene._data
    if isinstance(scene, (str, os.PathLike)):
        return load_scene(scene)._data
    raise TypeError(f"spp: expected a Scene or a scene file's path, got {type(scene).__name__}")


def simulate(scene, every=0.01, *, progress=None):
    """Integrates the scene and samples it every ``every`` time units over its
    window: the trajectory of ``spp simulate --every``, bit for bit, without a
    copy (the arrays hold the run's own vectors)."""
    return Trajectory(_core.simulate(_scene(scene), float(every), progress))


def classify(scene, *, progress=None):
    """Runs past the transient and names the motion: the JSON object of
    ``spp classify`` as a dict (motion, period, omega_over_omega0, ...)."""
    return json.loads(_core.classify(_scene(scene), progress))


def basins(scene, samples=None, seed=None, *, threads=0, progress=None):
    """Classifies ``samples`` initial states drawn from the scene's [basins]
    box (with ``seed``) and groups them by attractor: the list of ``spp
    basins``, the largest basin first."""
    return json.loads(_core.basins(_scene(scene), samples, seed, threads, progress))


def _with_table(table, run):
    """Runs run(path) with the CSV going to ``table`` (or a temporary file)
    and reads it back."""
    if table is not None:
        run(os.fspath(table))
        return _tables.read_csv(table)
    with tempfile.TemporaryDirectory(prefix="spp-") as folder:
        path = os.path.join(folder, "table.csv")
        run(path)
        return _tables.read_csv(path)


def sweep(sweep, *, threads=0, exact=False, table=None, progress=None, **overrides):
    """Classifies every point of a sweep (a sweep file's path, or the file as
    a dict: ``{"base": "scenes/...", "sweep": {...}, "time": {...}}``) as
    ``spp diagram`` does: its table (x, y, init, motion, period,
    omega_over_omega0, v_mean, s_mean, eta; a scan adds branch) as a Table of
    numpy arrays (``.to_pandas()`` where pandas is installed). ``table=PATH``
    keeps the CSV too; keyword overrides change the file's keys."""
    sets = _toml.overrides(overrides)
    if isinstance(sweep, dict):
        path = ""
        given = []
        for name, part in sweep.items():
            if isinstance(part, dict):
                given += _toml.flatten(name, part)
            else:
                given.append((name, _toml.value(part)))
        sets = given + sets
    else:
        path = os.fspath(sweep)
    return _with_table(table, lambda out: _core.sweep(path, sets, threads, exact, out, progress))


def continue_branch(scene, param, to, *, table=None, points=None, progress=None):
    """Follows the scene's attractor (an equilibrium or a periodic orbit) in
    ``param`` ("model.g", ...) to ``to``, as ``spp continue --param --to``:
    a dict with ``special`` (the lines spp prints: "hopf model.g = ..."),
    ``table`` (the branch, a Table of --table's columns) and ``points`` (the
    special points of --points, a list of dicts)."""

    data = _scene(scene)
    return _continuation(
        lambda t, p: _core.continue_branch(data, param, float(to), t, p, progress), table, points,
        "branch.csv")


def continue_scan(scan, *, table=None, points=None, progress=None, **overrides):
    """Follows every attractor a scan file's initial states fall into at its
    starts to both ends of its axis, as ``spp continue SCAN.toml``: a dict
    with ``special`` (the lines spp prints: "branch 2 torus model.g = ..."),
    ``table`` (every branch, a Table of --table's columns with ``branch``)
    and ``points`` (the special points of --points, each with its
    ``branch``). Keyword overrides change the file's keys."""
    sets = _toml.overrides(overrides)
    return _continuation(
        lambda t, p: _core.continue_scan(os.fspath(scan), sets, t, p, progress), table, points,
        "branches.csv")


def _continuation(call, table, points, table_name):
    # The core writes the table and the points to files (the command's own
    # writers, so the bytes are the command's); read back, in a temporary
    # folder where the caller keeps neither.
    with tempfile.TemporaryDirectory(prefix="spp-") as folder:
        table_path = os.path.join(folder, table_name) if table is None else os.fspath(table)
        points_path = os.path.join(folder, "points.json") if points is None else os.fspath(points)
        lines = call(table_path, points_path)
        with open(points_path) as f:
            found = json.load(f)
        return {"special": lines, "table": _tables.read_csv(table_path), "points": found}


def render_still(scene, t, size=None, *, progress=None):
    """The frame at time ``t`` as a numpy uint8 array (height, width, 3): the
    pixels of ``spp render --still T [--size WxH]``'s PNG. ``size=(W, H)``."""
    sets = {"time.transient": float(t), "time.duration": 0.0}
    if size is not None:
        width, height = size
        sets.update({"render.width": int(width), "render.height": int(height)})
    data = _scene(scene).replace(_toml.overrides(sets))
    return _core.render_still(data, progress)


def render(scene, out_dir=None, video=None, *, force=False, resume=False, progress=None):
    """Renders the scene as ``spp render`` does: PNG frames, scene.toml and
    run.json in ``out_dir`` and/or a video (.mp4, .webm, .gif) at ``video``.
    Returns what the render reports (frames, seconds, frames_per_second, ...)."""
    if out_dir is None and video is None:
        raise InputError("spp.render: error: give out_dir (frames), video (a video) or both")
    directory = "" if out_dir is None else os.fspath(out_dir)
    movie = "" if video is None else os.fspath(video)
    data = _scene(scene)
    line = f"python: spp.render({data.path!r}, out_dir={directory!r}, video={movie!r})"
    return _core.render(data, directory, movie, force, resume, line, progress)


def portrait(scene, path, size=None, *, dpi=300, scale=1.0, progress=None):
    """The phase portrait of ``spp portrait`` (one scene, or a list of them,
    a panel each) written to ``path``: PNG, PDF, SVG or EPS by the extension.
    ``size=(W, H)``: each side pixels (1400) or a length ("8.6cm", "86mm",
    "3.4in", "244pt"), either one None for "in proportion"; by default the
    scene's [portrait] width and height, else 8.6cm (17.8cm for several
    panels). ``dpi`` for a PNG of a physical size."""
    scenes = list(scene) if isinstance(scene, (list, tuple)) else [scene]
    data = [_scene(s) for s in scenes]
    path = os.fspath(path)
    if os.path.splitext(path)[1].lower() not in _FIGURE_EXTENSIONS:
        raise InputError(f"{path}: error: figures are written as PNG, PDF, SVG or EPS "
                         f"(FILE.png, FILE.pdf, FILE.svg, FILE.eps)")
    width, height = size if size is not None else (None, None)
    side = lambda v: "" if v is None else str(v)
    _core.portrait(data, path, side(width), side(height), int(dpi), float(scale), progress)


def figure(path, out, size=None, *, dpi=300, scale=1.0, progress=None):
    """The multi-panel figure of ``spp figure PATH -o OUT``: the figure file's
    panels (traces, portraits, diagrams, scans, frames) lettered in a grid,
    written to ``out`` (PNG, PDF, SVG or EPS by the extension). ``size`` as
    portrait's; by default the file's width and height."""
    out = os.fspath(out)
    if os.path.splitext(out)[1].lower() not in _FIGURE_EXTENSIONS:
        raise InputError(f"{out}: error: figures are written as PNG, PDF, SVG or EPS "
                         f"(FILE.png, FILE.pdf, FILE.svg, FILE.eps)")
    width, height = size if size is not None else (None, None)
    side = lambda v: "" if v is None else str(v)
    _core.figure(os.fspath(path), out, side(width), side(height), int(dpi), float(scale),
                 progress)
