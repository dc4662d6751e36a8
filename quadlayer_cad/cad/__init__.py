"""Adapters from CAD objects (build123d, cadquery, OCP) to core Curves."""
