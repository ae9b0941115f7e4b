"""What the fdibench plot scripts share: matplotlib on the Agg backend (no display needed), a clear
error when it is missing, the reading of fdibench's CSV files by column name, and the saving of a
figure (PNG unless --out names another format matplotlib writes, e.g. .pdf or .svg).

Exit codes of every script: 0 written, 1 bad input (missing file, column or key), 2 bad options
(argparse), 3 matplotlib missing (fdibench plot then tries another python3).
"""
import csv
import math
import os
import sys

EXIT_BAD_INPUT = 1
EXIT_NO_MATPLOTLIB = 3


class InputError(Exception):
    """A file that is not what the script reads; the message says what is missing."""


def pyplot():
    try:
        import matplotlib
    except ImportError:
        sys.stderr.write(
            f"error: matplotlib is not installed for {sys.executable}; `make deps` installs python3-matplotlib "
            "(Debian), or set FDIBENCH_PYTHON to an interpreter that has it\n")
        sys.exit(EXIT_NO_MATPLOTLIB)
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    return plt


def read_columns(path, wanted, text=()):
    """The named columns of a CSV with a header line, as lists of floats ('nan' allowed; empty
    cells are NaN), those named in `text` as strings. Raises InputError naming the first missing
    column."""
    try:
        f = open(path, newline="")
    except OSError as e:
        raise InputError(f"cannot read {path}: {e.strerror}")
    with f:
        reader = csv.reader(f)
        header = next(reader, None)
        if header is None:
            raise InputError(f"{path} is empty (expected a CSV with a header line)")
        index = {name: i for i, name in enumerate(header)}
        for name in wanted:
            if name not in index:
                raise InputError(f"{path} has no column '{name}'")
        cols = {name: [] for name in wanted}
        for line, row in enumerate(reader, start=2):
            for name in wanted:
                try:
                    cell = row[index[name]]
                    cols[name].append(cell if name in text else float(cell) if cell else math.nan)
                except (IndexError, ValueError):
                    raise InputError(f"{path}:{line}: column '{name}' is not a number")
    return cols


def read_header(path):
    try:
        with open(path, newline="") as f:
            return next(csv.reader(f), [])
    except OSError as e:
        raise InputError(f"cannot read {path}: {e.strerror}")


def finite(values):
    return [v for v in values if not math.isnan(v)]


def save(fig, out):
    folder = os.path.dirname(out)
    if folder:
        os.makedirs(folder, exist_ok=True)
    # A figure with a layout engine (layout="constrained") is laid out in the one draw; the others
    # get the "tight" bounding box, a second draw.
    fig.savefig(out, dpi=120, bbox_inches=None if fig.get_layout_engine() else "tight")
    print(f"wrote {out}")


def run(main):
    """Runs main() and turns an InputError into its message and exit code 1."""
    try:
        main()
    except InputError as e:
        sys.stderr.write(f"error: {e}\n")
        sys.exit(EXIT_BAD_INPUT)
