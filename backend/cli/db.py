"""`dd-designer db upgrade|downgrade|current`: the database schema (Alembic migrations)."""

from __future__ import annotations

import argparse

from backend.core.config import Settings
from backend.core.db import current_revision, downgrade, make_engine, upgrade


def register(subparsers) -> None:
    parser = subparsers.add_parser("db", help="migrate the database schema (DD_DATABASE_URL or DD_DATA_DIR)")
    actions = parser.add_subparsers(dest="action", required=True, metavar="ACTION")
    up = actions.add_parser("upgrade", help="bring the schema to the newest migration (or REVISION)")
    up.add_argument("revision", nargs="?", default="head")
    down = actions.add_parser("downgrade", help="go back to REVISION ('base' empties the database)")
    down.add_argument("revision")
    actions.add_parser("current", help="print the migration the database is at")
    parser.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    settings = Settings.from_env()
    engine = make_engine(settings.url)
    try:
        if args.action == "upgrade":
            upgrade(engine, args.revision, settings)
        elif args.action == "downgrade":
            downgrade(engine, args.revision, settings)
        print(current_revision(engine) or "empty (no migration applied)")
    finally:
        engine.dispose()
    return 0
