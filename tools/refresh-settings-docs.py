#!/usr/bin/env python3
"""Rewrites the key tables of docs/scenario-format.md from the settings table.

    tools/refresh-settings-docs.py [build/rcmsim]

Each block between `<!-- settings:SECTION ... -->` and `<!-- /settings -->` is replaced by
`rcmsim info --settings`'s table of that section (settings_table_test compares them).
"""
import os
import re
import subprocess
import sys

root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
binary = sys.argv[1] if len(sys.argv) > 1 else os.path.join(root, "build", "rcmsim")
md = subprocess.run([binary, "info", "--settings"], check=True, capture_output=True,
                    text=True).stdout
blocks = {m.group(1): m.group(2)
          for m in re.finditer(r"### `([^`]+)`\n\n(.*?)\n(?=### |\Z)", md, re.S)}
path = os.path.join(root, "docs", "scenario-format.md")
with open(path) as f:
    text = f.read()
for section, table in blocks.items():
    pattern = r"(<!-- settings:%s [^\n]*\n).*?(<!-- /settings -->)" % re.escape(section)
    text, n = re.subn(pattern, lambda m: m.group(1) + table + m.group(2), text, flags=re.S)
    if n != 1:
        sys.exit(f"refresh-settings-docs: docs/scenario-format.md has {n} blocks of {section}")
with open(path, "w") as f:
    f.write(text)
print(f"refresh-settings-docs: {len(blocks)} tables written")
