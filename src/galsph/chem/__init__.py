"""Molecular hydrogen: formation on grains and destruction by UV and cosmic rays (thesis
Chapter 5). `h2` holds the rates and the time integration, `columns` the column-density
lengths (local disk scale height, smoothing length)."""
