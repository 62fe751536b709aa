"""Lowerings: views of the IR that several targets share (relational model, namers, features)."""
