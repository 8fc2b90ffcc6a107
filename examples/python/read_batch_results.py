#!/usr/bin/env python3
"""A batch's SQLite results in pandas (python3-pandas), if it is installed: outcome counts, and
the least clearance by outcome.

    python3 examples/python/read_batch_results.py walls.sqlite
"""

import sqlite3
import sys


def main() -> int:
    if len(sys.argv) != 2:
        print(__doc__, file=sys.stderr)
        return 2
    try:
        import pandas as pd
    except ImportError:
        print("pandas is not installed (apt install python3-pandas)", file=sys.stderr)
        return 1
    with sqlite3.connect(sys.argv[1]) as db:
        runs = pd.read_sql_query("SELECT * FROM runs", db)
    print(runs["outcome"].value_counts().to_string())
    print(runs.groupby("outcome")["min_clearance"].describe().to_string())
    return 0


if __name__ == "__main__":
    sys.exit(main())
