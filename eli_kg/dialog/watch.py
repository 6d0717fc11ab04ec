"""The dialog's name for the file watch (eli_kg/watch.py), which memory and the supervisor share."""

from eli_kg.watch import FileWatch, stamp

__all__ = ["FileWatch", "stamp"]
