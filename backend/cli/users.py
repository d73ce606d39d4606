"""`dd-designer users create NAME [--admin]`: create a user; the password is read from stdin."""

from __future__ import annotations

import argparse
import getpass
import sys

from pydantic import TypeAdapter, ValidationError

from backend.core.config import Settings
from backend.core.db import Database, upgrade
from backend.crud import users
from backend.schemas import Password, UserName


def register(subparsers) -> None:
    parser = subparsers.add_parser("users", help="manage users of the service")
    actions = parser.add_subparsers(dest="action", required=True, metavar="ACTION")
    create = actions.add_parser(
        "create", help="create a user; the password is read from stdin (asked for on a terminal)"
    )
    create.add_argument("name")
    create.add_argument("--admin", action="store_true", help="an administrator may do everything")
    actions.add_parser("list", help="list users")
    parser.set_defaults(func=run)


def _read_password() -> str:
    if sys.stdin.isatty():
        first = getpass.getpass("Password: ")
        if getpass.getpass("Again: ") != first:
            raise ValueError("the passwords differ")
        return first
    return sys.stdin.readline().rstrip("\r\n")


def run(args: argparse.Namespace) -> int:
    settings = Settings.from_env()
    db = Database(settings)
    try:
        upgrade(db.engine, settings=settings)
        with db.session(write=True) as session:
            if args.action == "list":
                for user in users.list_users(session):
                    print(f"{user.name}{'  (admin)' if user.is_admin else ''}")
                return 0
            try:
                name = TypeAdapter(UserName).validate_python(args.name)
            except ValidationError:
                print("error: a user name is 1-64 letters, digits, '_', '.' or '-'", file=sys.stderr)
                return 2
            if users.get_by_name(session, name) is not None:
                print(f"error: user {name!r} exists", file=sys.stderr)
                return 1
            try:
                password = TypeAdapter(Password).validate_python(_read_password())
            except (ValueError, ValidationError):
                print("error: the password must be 8 to 1024 characters (read from stdin)", file=sys.stderr)
                return 2
            users.create_user(session, name, password, is_admin=args.admin)
            print(f"created {'administrator' if args.admin else 'user'} {name}")
            return 0
    finally:
        db.dispose()
