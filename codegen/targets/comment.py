"""Model text (docs, code, units) made safe to place in comments of generated files.

Model text only ever reaches generated code inside line comments: each line is stripped of
control and line-separator characters, of a trailing backslash (which would continue a C++
`//` comment onto the next line), and of `*/`, so it cannot end the comment or start code.
"""

from __future__ import annotations

import re
import unicodedata

_TRAILING = re.compile(r"[\s\\]+$")


def _clean(line: str) -> str:
    line = "".join(
        ch if unicodedata.category(ch)[0] != "C" and ch not in "\u2028\u2029" else " " for ch in line
    )
    line = line.replace("*/", "* /").replace("/*", "/ *")
    return _TRAILING.sub("", line)


def comment_lines(text: str | None, limit: int = 200) -> list[str]:
    """The lines of `text`, each safe after a `#` or `//`, at most `limit` lines."""
    if not text:
        return []
    lines = [
        _clean(line) for line in re.split(r"\r\n|\r|\n|\u2028|\u2029|\x0b|\x0c|\x1c|\x1d|\x1e|\x85", text)
    ]
    if len(lines) > limit:
        lines = [*lines[:limit], f"... ({len(lines) - limit} more lines)"]
    return lines
