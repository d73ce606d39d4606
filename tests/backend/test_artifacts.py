"""Content-addressed artifact storage (used by jobs)."""

from __future__ import annotations

import hashlib

import pytest

from backend.artifacts import blob_path, open_blob, store_blob
from backend.models import Artifact, Job


def test_store_and_open_a_blob(db, settings):
    data = b"int main() { return 0; }\n"
    digest = hashlib.sha256(data).hexdigest()
    with db.begin() as session:
        artifact = store_blob(session, data, name="main.cpp", media_type="text/x-c++src")
        assert artifact.id is not None
    path = settings.blob_dir / digest[:2] / digest
    assert blob_path(settings.blob_dir, digest) == path
    assert path.read_bytes() == data
    with db.session() as session:
        stored = session.get(Artifact, artifact.id)
        assert (stored.sha256, stored.size, stored.name, stored.media_type) == (
            digest,
            len(data),
            "main.cpp",
            "text/x-c++src",
        )
        with open_blob(stored) as blob:
            assert blob.read() == data


def test_equal_contents_share_one_file(db, settings):
    with db.begin() as session:
        first = store_blob(session, b"same", name="a.txt", media_type="text/plain")
        second = store_blob(session, b"same", name="b.txt", media_type="text/plain")
    assert first.id != second.id and first.sha256 == second.sha256
    files = [p for p in settings.blob_dir.rglob("*") if p.is_file()]
    assert len(files) == 1


def test_artifacts_belong_to_jobs(db, model):
    with db.begin() as session:
        job = Job(
            model_id=model["id"], revision_id=model["head"], kind="generate", params={"targets": ["cpp"]}
        )
        session.add(job)
        session.flush()
        artifact = store_blob(
            session, b"trace", name="trace.jsonl", media_type="application/jsonl", job_id=job.id
        )
        job_id, artifact_id = job.id, artifact.id
    with db.session() as session:
        job = session.get(Job, job_id)
        assert (job.state, job.progress, job.result, job.error) == ("queued", 0.0, None, None)
        assert session.get(Artifact, artifact_id).job_id == job_id


def test_a_rolled_back_artifact_leaves_no_row(db):
    with pytest.raises(RuntimeError), db.begin() as session:
        store_blob(session, b"x", name="x", media_type="text/plain")
        raise RuntimeError
    with db.session() as session:
        assert session.query(Artifact).count() == 0
