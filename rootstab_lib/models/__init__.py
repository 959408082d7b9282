"""Thin models of the mechanisms studied by the papers; they call the generic methods."""
