"""Artifacts: generated code, docs, binaries and traces, stored by content hash.

The bytes go to `DD_DATA_DIR/blobs/ab/abcdef...` (the sha256, split after two characters so that no
folder grows too large); the metadata goes to the `artifacts` table. Equal contents share one file.
"""

from __future__ import annotations

import hashlib
import os
import tempfile
from pathlib import Path
from typing import BinaryIO

from sqlalchemy.orm import Session, object_session

from backend.core.config import Settings
from backend.models import Artifact


def blob_dir(session: Session) -> Path:
    """The blob folder of the database this session talks to (set by backend.core.db.Database)."""
    folder = session.info.get("blob_dir")
    return Path(folder) if folder is not None else Settings.from_env().blob_dir


def blob_path(root: Path, sha256: str) -> Path:
    return root / sha256[:2] / sha256


def store_blob(
    session: Session, data: bytes, *, name: str, media_type: str, job_id: int | None = None
) -> Artifact:
    """Write `data` to the blob folder (once per content) and add its metadata row to `session`.

    The row is flushed, not committed: it belongs to the caller's transaction. The file is written
    to a temporary name and renamed, so a reader never sees half a blob.
    """
    digest = hashlib.sha256(data).hexdigest()
    path = blob_path(blob_dir(session), digest)
    if not path.exists():
        path.parent.mkdir(parents=True, exist_ok=True)
        fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=".tmp-")
        try:
            with os.fdopen(fd, "wb") as out:
                out.write(data)
            os.replace(tmp, path)
        except BaseException:
            Path(tmp).unlink(missing_ok=True)
            raise
    artifact = Artifact(sha256=digest, size=len(data), name=name, media_type=media_type, job_id=job_id)
    session.add(artifact)
    session.flush()
    return artifact


def open_blob(artifact: Artifact, session: Session | None = None) -> BinaryIO:
    """Open an artifact's bytes for reading (binary). Raises FileNotFoundError if the blob is gone.

    The blob folder comes from `session`, else from the session the artifact is attached to, else
    from the environment (DD_DATA_DIR).
    """
    session = session or object_session(artifact)
    root = blob_dir(session) if session is not None else Settings.from_env().blob_dir
    return blob_path(root, artifact.sha256).open("rb")
