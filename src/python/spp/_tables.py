"""Tables that spp writes as CSV (sweep and continuation), read back into
numpy arrays with the csv module: the same file `spp diagram --table` and
`spp continue --table` write, so the same numbers."""
import csv

import numpy as np


class Table(dict):
    """Columns by name, each a numpy array; ``table.x`` is ``table["x"]``."""

    def __getattr__(self, name):
        try:
            return self[name]
        except KeyError:
            raise AttributeError(name) from None

    @property
    def columns(self):
        return tuple(self.keys())

    def __len__(self):
        """The rows (the columns are ``len(table.columns)``)."""
        return len(next(iter(self.values()))) if dict.__len__(self) else 0

    def to_pandas(self):
        """A pandas DataFrame of the same columns (needs pandas: python3-pandas)."""
        import pandas

        return pandas.DataFrame({k: v for k, v in self.items()})

    def __repr__(self):
        return f"<spp table: {len(self)} rows of {', '.join(self.columns)}>"


def _column(cells):
    try:
        return np.array([int(c) for c in cells], dtype=np.int64)
    except ValueError:
        pass
    try:
        # An empty cell is a value that does not apply (a period of a straight motion).
        return np.array([float(c) if c != "" else np.nan for c in cells], dtype=np.float64)
    except ValueError:
        return np.array(cells, dtype=str)


def read_csv(path):
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    header, body = rows[0], rows[1:]
    return Table((name, _column([r[i] for r in body])) for i, name in enumerate(header))
