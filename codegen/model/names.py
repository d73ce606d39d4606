"""Names a model may use, and the ones the language keeps for itself.

Names are validated here, once, so that no text of a model reaches generated code except as a
checked identifier (code generation mangles those that collide with a target's keywords).
"""

import re

IDENTIFIER = re.compile(r"^[A-Za-z][A-Za-z0-9_]{0,63}$")

KEYWORDS = frozenset(
    {"if", "else", "for", "while", "bound", "break", "continue", "static", "true", "false"}
    | {"float", "int", "bool", "mates"}
)

# Named constants every processor can read.
CONSTANTS = frozenset({"PI", "E", "INF", "CYCLE", "TEAM_SIZE"})

# The last schedule step is the generated actuator superposition; no processor may take its name.
RESERVED_PROCESSORS = frozenset({"superposition"})


def identifier_problem(name: object) -> str | None:
    """Why `name` cannot name a state, processor, parameter or behavior, or None when it can."""
    if not isinstance(name, str):
        return f"expected a name (text), got {type(name).__name__}"
    if not IDENTIFIER.match(name):
        shown = name if len(name) <= 40 else name[:40] + "..."
        return (
            f"{shown!r} is not a valid name: use a letter followed by letters, digits or '_', "
            "at most 64 characters"
        )
    if name in KEYWORDS:
        return f"{name!r} is a keyword of the equation language"
    if name in CONSTANTS:
        return f"{name!r} is a built-in constant"
    if "__" in name:
        return f"{name!r} contains '__', which generated code keeps for its own names"
    return None
