"""Benchmarks behind `dd-designer bench NAME`: one module per benchmark (see backend/cli/bench.py)."""
