"""`dd-designer serve`: migrate, seed a fresh database, then serve the API (uvicorn)."""

from __future__ import annotations

import argparse
from dataclasses import replace

from sqlalchemy.engine import make_url

from backend.core.config import Settings
from backend.core.db import Database, normalize_url, upgrade
from backend.crud.users import has_users
from backend.seed import seed

FIRST_USER_HINT = """\
No user exists yet. Create the first one, an administrator, with
    dd-designer users create NAME --admin
(it reads the password from stdin), then sign in at http://{host}:{port}/docs (POST /api/auth/login)."""


def register(subparsers) -> None:
    parser = subparsers.add_parser("serve", help="run the service (REST API, OpenAPI docs at /docs)")
    parser.add_argument("--host", default="127.0.0.1", help="interface to listen on (default 127.0.0.1)")
    parser.add_argument("--port", type=int, default=8000, help="port (default 8000)")
    parser.add_argument(
        "--allow-anonymous-read",
        action="store_true",
        help="let visitors who are not signed in read every model (also DD_ALLOW_ANONYMOUS_READ=1)",
    )
    parser.set_defaults(func=run)


def prepare(settings: Settings) -> tuple[Database, bool]:
    """Bring the schema to head and seed a fresh database; print what happened."""
    db = Database(settings)
    upgrade(db.engine, settings=settings)
    with db.session(write=True) as session:
        report = seed(session, settings)
        if report.platforms:
            print(f"added platforms: {', '.join(report.platforms)}")
        if report.models:
            print(f"added example models: {', '.join(report.models)}")
        for note in report.skipped:
            print(f"skipped {note}")
        any_user = has_users(session)
    return db, any_user


def run(args: argparse.Namespace) -> int:
    import uvicorn

    from backend.app import create_app

    settings = Settings.from_env()
    if args.allow_anonymous_read:
        settings = replace(settings, allow_anonymous_read=True)
    db, has_users = prepare(settings)
    if not has_users:
        print(FIRST_USER_HINT.format(host=args.host, port=args.port))
    print(f"database: {make_url(normalize_url(settings.url)).render_as_string(hide_password=True)}")
    from backend.monitoring.transport import MonitoringProtocol

    # The monitoring websockets need a bounded send buffer, or a slow client's backlog hides in
    # the kernel instead of being dropped and counted (backend/monitoring/transport.py).
    uvicorn.run(create_app(settings, database=db), host=args.host, port=args.port, ws=MonitoringProtocol)
    db.dispose()
    return 0
