"""Analysis of simulation output: pure functions on arrays and datasets."""
