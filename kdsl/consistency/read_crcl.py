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
    reader = csv.reader(io.StringIO(text, newline=""), strict=True)
    table: dict[str, list[list[object]]] = {}
    try:
        header = next(reader, None)
        if header != HEADER:
            shown = ",".join(header) if header else "missing"
            inv.fail(Failure(COMMANDS_FILE, f"the header is {shown}, not {','.join(HEADER)}", "csv", 1))
            return inv
        for row in reader:
            line = reader.line_num
            if len(row) != len(HEADER):
                inv.fail(Failure(COMMANDS_FILE, f"row has {len(row)} fields, not {len(HEADER)}", "csv", line))
                continue
            action, step, command, arguments = row
            try:
                number = int(step)
            except ValueError:
                inv.fail(Failure(COMMANDS_FILE, f"step '{step}' is not an integer", "csv", line, None, (COMMANDS, action)))
                continue
            table.setdefault(action, []).append([number, command, arguments])
    except csv.Error as e:
        inv.fail(Failure(COMMANDS_FILE, str(e), "csv", reader.line_num))
        return inv
    for action, steps in table.items():
        inv.add(COMMANDS, action, steps, COMMANDS_FILE)
    return inv
