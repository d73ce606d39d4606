"""First-run content: the shipped platforms (platforms/*.yaml) and example models (examples/*.yaml).

Platforms are added when their name is not stored yet; examples only into a database without any
model (a fresh one), readable by every signed-in user. A file that does not load is skipped with
a note, never stops the service from starting.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import yaml
from sqlalchemy import select
from sqlalchemy.orm import Session

from backend import checking
from backend.core.config import Settings
from backend.crud.models import create_model
from backend.documents import DocumentError, content_hash, enforce_limits, from_yaml_value
from backend.models import Model, Platform


@dataclass
class SeedReport:
    platforms: list[str] = field(default_factory=list)
    models: list[str] = field(default_factory=list)
    skipped: list[str] = field(default_factory=list)


def _load(path: Path) -> dict[str, Any]:
    loaded = from_yaml_value(yaml.safe_load(path.read_text(encoding="utf-8")))
    if not isinstance(loaded, dict):
        raise DocumentError(["file"], "not a mapping at the top level")
    return loaded


def _name_of(document: dict[str, Any], path: Path) -> str:
    """The document's `name` if it has one, else the file's stem."""
    name = document.get("name")
    return name if isinstance(name, str) else path.stem


def seed(session: Session, settings: Settings) -> SeedReport:
    report = SeedReport()
    known = set(session.scalars(select(Platform.name)))
    for path in sorted(settings.platforms_dir.glob("*.yaml")):
        try:
            document = _load(path)
        except (OSError, yaml.YAMLError, DocumentError) as exc:
            report.skipped.append(f"{path.name}: {exc}")
            continue
        name = _name_of(document, path)
        if name in known:
            continue
        session.add(
            Platform(name=name, document=document, content_hash=content_hash(document), source=path.name)
        )
        known.add(name)
        report.platforms.append(name)
    session.commit()

    if session.scalar(select(Model.id).limit(1)) is not None:
        return report
    for path in sorted(settings.examples_dir.glob("*.yaml")):
        try:
            document = _load(path)
            enforce_limits(document, settings.limits)
        except (OSError, yaml.YAMLError, DocumentError) as exc:
            report.skipped.append(f"{path.name}: {exc}")
            continue
        name = _name_of(document, path)
        create_model(
            session,
            name=name,
            document=document,
            message=f"Shipped example examples/{path.name}",
            author=None,
            visibility="users",
            check=checking.check(document),
        )
        report.models.append(name)
    return report
