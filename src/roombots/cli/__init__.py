"""The ``roombots`` command-line tool (top layer: nothing imports from here)."""
