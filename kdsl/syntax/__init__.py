"""Syntax stage: the lark grammar, its parser, and the transformer that builds IR."""
