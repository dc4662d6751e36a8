"""Mesh export (meshio) and pictures (matplotlib)."""
