"""Service settings: one immutable object built from the environment (or by tests, directly).

`Settings.from_env()` is the one place the service reads a `DD_*` variable; every other module of
backend/ gets its value from a Settings (through backend/api/deps.py, or passed in). The table of
every setting, its variable and its default is docs/settings.md; a setting without a variable
takes its default below.
"""

from __future__ import annotations

import os
from dataclasses import dataclass, field, replace
from pathlib import Path

from backend.jobs.spec import KINDS

# The repository root: migrations/, examples/ and platforms/ live next to the backend package.
REPO_ROOT = Path(__file__).resolve().parents[2]


def _env_flag(name: str) -> bool:
    return os.environ.get(name, "").strip().lower() in {"1", "true", "yes", "on"}


@dataclass(frozen=True)
class Limits:
    """Bounds on what a client may send; each is reported by name when exceeded (413 or 422)."""

    max_body_bytes: int = 2 * 1024 * 1024
    max_processors: int = 5_000
    max_states: int = 20_000
    max_code_chars: int = 64 * 1024
    max_name_chars: int = 200
    max_message_chars: int = 10_000
    max_comment_chars: int = 20_000
    max_document_depth: int = 64


@dataclass(frozen=True)
class JobLimits:
    """Wall-clock seconds a job may run (from its start on a worker): `default` for every kind
    (DD_JOB_TIME_LIMIT), `kinds` per kind (DD_JOB_TIME_LIMIT_BUILD and so on). 0: no limit."""

    default: float = 600.0
    kinds: dict[str, float] = field(default_factory=dict)

    def of(self, kind: str) -> tuple[float, str]:
        """The limit of `kind` and the setting it comes from: (600.0, "DD_JOB_TIME_LIMIT")."""
        if kind in self.kinds:
            return self.kinds[kind], f"DD_JOB_TIME_LIMIT_{kind.upper()}"
        return self.default, "DD_JOB_TIME_LIMIT"

    @classmethod
    def from_env(cls, env) -> JobLimits:
        kinds = {
            kind.value: float(env[f"DD_JOB_TIME_LIMIT_{kind.upper()}"])
            for kind in KINDS
            if env.get(f"DD_JOB_TIME_LIMIT_{kind.upper()}")
        }
        return cls(default=float(env.get("DD_JOB_TIME_LIMIT") or cls.default), kinds=kinds)


@dataclass(frozen=True)
class LoginLimits:
    """Failed sign-ins allowed within `window_s` seconds per user name (DD_LOGIN_MAX_FAILURES,
    DD_LOGIN_WINDOW) and per client address (DD_LOGIN_MAX_FAILURES_PER_ADDRESS) before
    `POST /api/auth/login` answers 429 (0: no such limit); at most `max_keys` names and addresses
    are tracked."""

    max_failures: int = 5
    max_failures_per_address: int = 50
    window_s: float = 300.0
    max_keys: int = 10_000

    @classmethod
    def from_env(cls, env) -> LoginLimits:
        return cls(
            max_failures=int(env.get("DD_LOGIN_MAX_FAILURES") or cls.max_failures),
            max_failures_per_address=int(
                env.get("DD_LOGIN_MAX_FAILURES_PER_ADDRESS") or cls.max_failures_per_address
            ),
            window_s=float(env.get("DD_LOGIN_WINDOW") or cls.window_s),
        )


@dataclass(frozen=True)
class Settings:
    """What the service is configured with; each field's variable is in `from_env` and docs/settings.md."""

    data_dir: Path = Path("data")
    database_url: str | None = None
    allow_anonymous_read: bool = False
    session_cookie: str = "dd_session"
    session_days: int = 14
    # Secure cookies need HTTPS; the embedded default serves plain HTTP on loopback.
    cookie_secure: bool = False
    examples_dir: Path = REPO_ROOT / "examples"
    platforms_dir: Path = REPO_ROOT / "platforms"
    migrations_dir: Path = REPO_ROOT / "migrations"
    # The built browser IDE (`npm run build` in frontend/), served at /; DD_FRONTEND_DIR elsewhere.
    frontend_dir: Path = REPO_ROOT / "frontend" / "dist"
    limits: Limits = field(default_factory=Limits)
    job_limits: JobLimits = field(default_factory=JobLimits)
    login: LoginLimits = field(default_factory=LoginLimits)
    # Where clients reach this service (a simulation job streams its run back to it); None: the
    # address the job's request came in on.
    public_url: str | None = None
    # Local job worker processes (None: backend.jobs.executor.DEFAULT_WORKERS), unless
    # dask_scheduler names a Dask cluster to run the jobs on.
    job_workers: int | None = None
    dask_scheduler: str | None = None
    # The TCP monitoring ingest (backend/monitoring/tcp.py): off unless a port is set; loopback by
    # default because the robot's stream carries no credentials.
    ingest_port: int | None = None
    ingest_host: str = "127.0.0.1"
    # `dd-designer bench service` only: a file the served app's cProfile is written to.
    bench_profile: Path | None = None

    @classmethod
    def from_env(cls, **overrides) -> Settings:
        env = os.environ
        limits = Limits(
            max_body_bytes=int(env.get("DD_MAX_BODY_BYTES", Limits.max_body_bytes)),
            max_processors=int(env.get("DD_MAX_PROCESSORS", Limits.max_processors)),
            max_code_chars=int(env.get("DD_MAX_CODE_CHARS", Limits.max_code_chars)),
        )
        settings = cls(
            data_dir=Path(env.get("DD_DATA_DIR", "data")),
            database_url=env.get("DD_DATABASE_URL") or None,
            allow_anonymous_read=_env_flag("DD_ALLOW_ANONYMOUS_READ"),
            cookie_secure=_env_flag("DD_COOKIE_SECURE"),
            limits=limits,
            job_limits=JobLimits.from_env(env),
            login=LoginLimits.from_env(env),
            public_url=env.get("DD_PUBLIC_URL") or None,
            job_workers=int(workers) if (workers := env.get("DD_JOB_WORKERS", "").strip()) else None,
            dask_scheduler=env.get("DD_DASK_SCHEDULER", "").strip() or None,
            ingest_port=int(port) if (port := env.get("DD_INGEST_PORT", "").strip()) else None,
            ingest_host=env.get("DD_INGEST_HOST", cls.ingest_host),
            bench_profile=Path(env["DD_BENCH_PROFILE"]) if env.get("DD_BENCH_PROFILE") else None,
        )
        if env.get("DD_FRONTEND_DIR"):
            settings = replace(settings, frontend_dir=Path(env["DD_FRONTEND_DIR"]))
        return replace(settings, **overrides)

    @property
    def url(self) -> str:
        """The database URL: `DD_DATABASE_URL`, or the embedded SQLite file in the data folder."""
        if self.database_url:
            return self.database_url
        return f"sqlite:///{(self.data_dir / 'dd-designer.sqlite3').resolve()}"

    @property
    def blob_dir(self) -> Path:
        return self.data_dir / "blobs"
