"""Benchmarks behind `tmo bench`. Timings are measured here, never asserted in tests."""
