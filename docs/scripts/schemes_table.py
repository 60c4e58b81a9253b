"""The step-1 schemes of the catalog and their parameters: the table of docs/files.md.

Run: python docs/scripts/schemes_table.py. One row per registered scheme
(redopt.catalog.SCHEMES, from the CATALOG line of each file in
redopt/redundancy/): its name, its help line, and its task-file section's
fields with their defaults ("from ds" where the default follows the step).
"""

from __future__ import annotations

from redopt.catalog import SCHEMES
from redopt.config.schemes import SCHEME_SECTIONS


def main() -> None:
    print("| `planner.method` | scheme | `planner.<method>` fields (default) |")
    print("|---|---|---|")
    for name, entry in SCHEMES.entries.items():
        fields = SCHEME_SECTIONS[name].model_fields
        cells = ", ".join(
            f"`{key}` ({'from ds' if field.default is None else field.default})"
            for key, field in fields.items()
        )
        print(f"| `{name}` | {entry.help} | {cells} |")


if __name__ == "__main__":
    main()
