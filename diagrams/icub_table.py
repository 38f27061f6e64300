"""The `icub-table` station: `python diagrams/icub_table.py [--out out/diagrams] [--meshcat]`."""

from _common import main

if __name__ == "__main__":
    main("icub-table")
