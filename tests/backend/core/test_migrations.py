"""The migration chain, and that migrations and ORM models describe the same schema."""

from __future__ import annotations

from alembic.autogenerate import compare_metadata
from alembic.migration import MigrationContext
from alembic.script import ScriptDirectory
from sqlalchemy import inspect

from backend.core.db import alembic_config, current_revision, downgrade, make_engine, upgrade
from backend.models import Base

TABLES = {t.name for t in Base.metadata.sorted_tables}


def _tables(engine) -> set[str]:
    with engine.connect() as conn:
        return set(inspect(conn).get_table_names()) - {"alembic_version"}


def _schema_diff(engine) -> list:
    with engine.connect() as conn:
        context = MigrationContext.configure(
            conn, opts={"compare_type": True, "compare_server_default": True}
        )
        return compare_metadata(context, Base.metadata)


def test_upgrade_downgrade_upgrade(empty_database_url):
    engine = make_engine(empty_database_url)
    try:
        assert current_revision(engine) is None
        upgrade(engine)
        head = ScriptDirectory.from_config(alembic_config()).get_current_head()
        assert current_revision(engine) == head
        assert _tables(engine) == TABLES
        downgrade(engine, "base")
        assert _tables(engine) == set()
        upgrade(engine)
        assert current_revision(engine) == head
        assert _tables(engine) == TABLES
    finally:
        engine.dispose()


def test_orm_models_match_migrations(empty_database_url):
    engine = make_engine(empty_database_url)
    try:
        upgrade(engine)
        assert _schema_diff(engine) == [], "ORM models and migrations disagree: write a migration"
    finally:
        engine.dispose()


def test_schema_drift_is_detected(empty_database_url):
    """The comparison above can fail: a table the migrations do not create shows up as a difference."""
    engine = make_engine(empty_database_url)
    try:
        upgrade(engine)
        with engine.begin() as conn:
            conn.exec_driver_sql("DROP TABLE reviews")
        diff = _schema_diff(engine)
        assert any(entry[0] == "add_table" and entry[1].name == "reviews" for entry in diff)
    finally:
        engine.dispose()


def test_migration_chain_is_linear():
    script = ScriptDirectory.from_config(alembic_config())
    assert len(script.get_heads()) == 1
    assert script.get_base() is not None


def test_sqlite_pragmas(tmp_path):
    engine = make_engine(f"sqlite:///{tmp_path / 'pragma.sqlite3'}")
    try:
        with engine.connect() as conn:
            assert conn.exec_driver_sql("PRAGMA journal_mode").scalar() == "wal"
            assert conn.exec_driver_sql("PRAGMA foreign_keys").scalar() == 1
    finally:
        engine.dispose()
