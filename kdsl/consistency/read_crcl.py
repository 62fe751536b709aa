"""Consistency stage, CRCL reader: ``crcl/commands.csv`` read by the csv module.

The table must have the header ``action,step,command,arguments`` and an integer step in every
row; the inventory is each action's rows, ``[step, command, arguments]`` in file order.
"""

from __future__ import annotations

import csv
import io

from kdsl.consistency.inventory import COMMANDS, Failure, Inventory

COMMANDS_FILE = "crcl/commands.csv"
HEADER = ["action", "step", "command", "arguments"]


def read_crcl(files: dict[str, str]) -> Inventory:
    inv = Inventory("crcl")
    text = files.get(COMMANDS_FILE)
    if text is None:
        return inv
    try:
        rows = list(csv.reader(io.StringIO(text, newline=""), strict=True))
    except csv.Error as e:
        inv.fail(Failure(COMMANDS_FILE, str(e), "csv"))
        return inv
    if not rows or rows[0] != HEADER:
        inv.fail(Failure(COMMANDS_FILE, f"the header is {','.join(rows[0]) if rows else 'missing'}, not {','.join(HEADER)}", "csv", 1))
        return inv
    table: dict[str, list[list[object]]] = {}
    for line, row in enumerate(rows[1:], start=2):
        if len(row) != len(HEADER):
            inv.fail(Failure(COMMANDS_FILE, f"row has {len(row)} fields, not {len(HEADER)}", "csv", line))
            continue
        action, step, command, arguments = row
        try:
            number = int(step)
        except ValueError:
            inv.fail(Failure(COMMANDS_FILE, f"step '{step}' is not an integer", "csv", line, None, ("action", action)))
            continue
        table.setdefault(action, []).append([number, command, arguments])
    for action, steps in table.items():
        inv.add(COMMANDS, action, steps, COMMANDS_FILE)
    return inv
