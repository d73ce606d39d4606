"""First-run seeding of platforms and example models."""

from __future__ import annotations

from dataclasses import replace

import yaml

from backend.models import Model, Platform, Revision
from backend.seed import seed
from tests.backend.conftest import sample_document


def test_seeds_platforms_and_examples_once(db, settings, tmp_path):
    (settings.examples_dir / "a.yaml").write_text(yaml.safe_dump(sample_document("alpha")))
    (settings.examples_dir / "b.yaml").write_text(yaml.safe_dump(sample_document("beta")))
    (settings.examples_dir / "broken.yaml").write_text("name: [unclosed")
    with db.session(write=True) as session:
        report = seed(session, settings)
    assert report.models == ["alpha", "beta"]
    assert report.platforms == ["gmd-robot"]
    assert [note.split(":")[0] for note in report.skipped] == ["broken.yaml"]
    with db.session(write=True) as session:
        again = seed(session, settings)
        assert again.models == [] and again.platforms == []
        assert session.query(Model).count() == 2
        assert {m.visibility for m in session.query(Model)} == {"users"}
        revision = session.query(Revision).first()
        assert revision.author_id is None and revision.message.startswith("Shipped example examples/")
        platform = session.query(Platform).one()
        assert platform.document["name"] == "gmd-robot" and platform.source == "gmd-robot.yaml"


def test_examples_are_readable_by_every_signed_in_user(db, settings, people):
    (settings.examples_dir / "a.yaml").write_text(yaml.safe_dump(sample_document("alpha")))
    with db.session(write=True) as session:
        seed(session, replace(settings))
    ada = people.client("ada")
    [listed] = ada.get("/api/models").json()
    assert listed["name"] == "alpha"
    assert ada.get(f"/api/models/{listed['id']}").json()["document"]["name"] == "alpha"


def test_platforms_api(db, settings, admin):
    with db.session(write=True) as session:
        seed(session, settings)
    [summary] = admin.get("/api/platforms").json()
    assert summary["name"] == "gmd-robot"
    platform = admin.get("/api/platforms/gmd-robot").json()
    assert any(s["name"] == "ir" for s in platform["document"]["sensors"])
    assert admin.get("/api/platforms/nope").status_code == 404
