# SPDX-License-Identifier: MIT
"""The LICENSE at the root is the MIT licence that every source file's SPDX tag names."""

import pathlib

ROOT = pathlib.Path(__file__).resolve().parents[2]
SOURCES = ("pkg", "python", "scripts", "tests")


def test_license_file_is_mit():
    text = (ROOT / "LICENSE").read_text()
    assert text.startswith("MIT License\n")
    assert "Permission is hereby granted, free of charge" in text


def test_every_source_file_names_the_mit_licence():
    untagged, counted = [], 0
    for folder in SOURCES:
        for path in sorted((ROOT / folder).rglob("*")):
            if path.suffix not in (".py", ".cpp", ".hpp") or not path.is_file():
                continue
            counted += 1
            head = path.read_text().split("\n")[:3]
            if not any(line.endswith("SPDX-License-Identifier: MIT") for line in head):
                untagged.append(str(path.relative_to(ROOT)))
    assert counted > 200
    assert not untagged, f"{len(untagged)} files without the MIT SPDX tag: {untagged[:10]}"
