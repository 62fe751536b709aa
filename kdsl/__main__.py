"""``python -m kdsl``: the command line."""

from kdsl.cli import main

main()
