"""Committed outputs of the code generators for the examples (see regen.py)."""
