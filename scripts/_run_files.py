"""A run folder's tables, plain or gzip-compressed (output.compress writes
timeseries.csv.gz, tether_links.csv.gz): found in the order `tethersim view`
looks for them and opened as text either way. pandas reads either by its
extension: pandas.read_csv(find_table(run_dir, "timeseries"))."""
import gzip
import os

ENDINGS = (".csv", ".csv.gz", ".partial.csv", ".partial.csv.gz")


def find_table(run_dir, stem, endings=ENDINGS):
    """The first of stem.csv, stem.csv.gz, stem.partial.csv, stem.partial.csv.gz
    in run_dir that exists (or of `endings`), else None."""
    for end in endings:
        path = os.path.join(run_dir, stem + end)
        if os.path.exists(path):
            return path
    return None


def open_table(path):
    """A table as a text file object, decompressed when its name ends in .gz."""
    if path.endswith(".gz"):
        return gzip.open(path, "rt", newline="")
    return open(path, newline="")
