"""Figures: one module per thesis chapter, datasets in, PNG + the CSV it plots out."""
