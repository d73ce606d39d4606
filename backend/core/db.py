"""Database engine, sessions and migrations.

SQLite (the embedded default) runs in WAL mode with foreign keys on; a session that is going to write
takes the write lock when its transaction begins (`BEGIN IMMEDIATE`), so two concurrent saves queue
on the busy timeout instead of failing with "database is locked" when one upgrades a stale read
snapshot. PostgreSQL needs nothing special: saves are compare-and-set updates (see crud/revisions.py).
"""

from __future__ import annotations

from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path

from alembic import command
from alembic.config import Config
from sqlalchemy import Engine, create_engine, event, inspect
from sqlalchemy.orm import Session, sessionmaker

from backend.core.config import REPO_ROOT, Settings

# Execution option that marks a session as a writer (see the module docstring).
WRITE_OPTION = "dd_write"
SQLITE_BUSY_TIMEOUT_MS = 30_000


def normalize_url(url: str) -> str:
    """Pick the installed PostgreSQL driver (psycopg 3) for a plain `postgresql://` URL.

    >>> normalize_url("postgresql://postgres@127.0.0.1:5432/test")
    'postgresql+psycopg://postgres@127.0.0.1:5432/test'
    """
    for prefix in ("postgresql://", "postgres://"):
        if url.startswith(prefix):
            return "postgresql+psycopg://" + url[len(prefix) :]
    return url


def make_engine(url: str) -> Engine:
    url = normalize_url(url)
    if not url.startswith("sqlite"):
        return create_engine(url, pool_pre_ping=True)
    database = url.split("///", 1)[-1].split("?", 1)[0]
    if database and database != ":memory:":
        Path(database).parent.mkdir(parents=True, exist_ok=True)
    engine = create_engine(url, connect_args={"check_same_thread": False})

    @event.listens_for(engine, "connect")
    def _on_connect(dbapi_connection, _record):
        # Let SQLAlchemy's "begin" event emit BEGIN itself (the pysqlite recipe in the SQLAlchemy docs).
        dbapi_connection.isolation_level = None
        cursor = dbapi_connection.cursor()
        cursor.execute("PRAGMA journal_mode=WAL")
        cursor.execute("PRAGMA foreign_keys=ON")
        cursor.execute(f"PRAGMA busy_timeout={SQLITE_BUSY_TIMEOUT_MS}")
        cursor.execute("PRAGMA synchronous=NORMAL")
        cursor.close()

    @event.listens_for(engine, "begin")
    def _on_begin(conn):
        immediate = conn.get_execution_options().get(WRITE_OPTION)
        conn.exec_driver_sql("BEGIN IMMEDIATE" if immediate else "BEGIN")

    return engine


class Database:
    """One engine and its session factory; the app keeps one of these on `app.state.db`."""

    def __init__(self, settings: Settings, engine: Engine | None = None):
        self.settings = settings
        self.engine = engine or make_engine(settings.url)
        self._sessions = sessionmaker(self.engine, expire_on_commit=False)

    def session(self, *, write: bool = False) -> Session:
        session = self._sessions(execution_options={WRITE_OPTION: True} if write else None)
        # artifacts.store_blob finds the blob folder here.
        session.info["blob_dir"] = self.settings.blob_dir
        return session

    @contextmanager
    def begin(self) -> Iterator[Session]:
        """A writing session whose transaction commits on success and rolls back on error."""
        with self.session(write=True) as session, session.begin():
            yield session

    def dispose(self) -> None:
        self.engine.dispose()


def alembic_config(settings: Settings | None = None, url: str | None = None) -> Config:
    """An Alembic configuration that works from an installed package (no alembic.ini needed)."""
    migrations = settings.migrations_dir if settings else REPO_ROOT / "migrations"
    config = Config()
    config.set_main_option("script_location", str(migrations))
    if url is None and settings is not None:
        url = settings.url
    if url is not None:
        # ConfigParser interpolation: a literal % in a URL (an encoded password) must be doubled.
        config.set_main_option("sqlalchemy.url", normalize_url(url).replace("%", "%%"))
    return config


def upgrade(engine: Engine, revision: str = "head", settings: Settings | None = None) -> None:
    """Bring the schema to `revision` (default: the newest migration)."""
    config = alembic_config(settings)
    with engine.begin() as connection:
        config.attributes["connection"] = connection
        command.upgrade(config, revision)


def downgrade(engine: Engine, revision: str = "base", settings: Settings | None = None) -> None:
    config = alembic_config(settings)
    with engine.begin() as connection:
        config.attributes["connection"] = connection
        command.downgrade(config, revision)


def current_revision(engine: Engine) -> str | None:
    """The migration the database is at, or None for an empty (never migrated) database."""
    with engine.connect() as connection:
        if not inspect(connection).has_table("alembic_version"):
            return None
        return connection.exec_driver_sql("SELECT version_num FROM alembic_version").scalar()
