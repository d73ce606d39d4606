"""Property-based API test: schemathesis generates requests from /openapi.json; none may get a 5xx.

Bounded to a few examples per operation so that it runs in seconds. Requests are authenticated as
an administrator (with a fresh token each time, since an example may revoke tokens), and half of
them point their ids at a stored model and revision, so that they reach the handlers' depths
instead of stopping at 401 or 404.
"""

from __future__ import annotations

from collections import Counter

import pytest
import schemathesis
from hypothesis import HealthCheck, Phase, given, settings
from hypothesis import strategies as st

from backend.crud import users

EXAMPLES_PER_OPERATION = 12


@pytest.mark.slow
def test_no_server_errors(app, db, admin, model):
    schema = schemathesis.openapi.from_asgi("/openapi.json", app)
    operations = [result.ok() for result in schema.get_all_operations()]
    assert len(operations) >= 25, "the schema lost operations"
    known = {"model_id": model["id"], "revision_id": model["head"], "username": "admin", "name": "gmd-robot"}
    failures: list[str] = []
    statuses: Counter[int] = Counter()

    def fresh_token() -> str:
        with db.session(write=True) as session:
            return users.create_token(session, users.get_by_name(session, "admin"), "schemathesis")[1]

    def exercise(operation) -> None:
        @settings(
            max_examples=EXAMPLES_PER_OPERATION,
            deadline=None,
            database=None,
            phases=[Phase.explicit, Phase.generate],
            suppress_health_check=list(HealthCheck),
        )
        @given(case=operation.as_strategy(), aim=st.booleans())
        def check(case, aim):
            if aim:
                for key in list(case.path_parameters or {}):
                    case.path_parameters[key] = known.get(key, case.path_parameters[key])
                for key in ("base", "head", "revision"):
                    if case.query and key in case.query:
                        case.query[key] = model["head"]
            response = case.call(headers={"Authorization": f"Bearer {fresh_token()}"})
            statuses[response.status_code] += 1
            if response.status_code >= 500:
                failures.append(f"{operation.label}: {response.status_code} for {case.as_curl_command()}")

        check()

    for operation in operations:
        exercise(operation)
    assert not failures, "\n".join(failures[:20])
    # The run reached the handlers: stored things were found and changed, not only refused.
    assert statuses[200] > 0 and statuses[201] > 0, statuses
