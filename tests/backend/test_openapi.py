"""The OpenAPI schema is complete: the browser client is generated from it."""

from __future__ import annotations

from backend.app import ROUTERS


def test_every_operation_is_summarised_and_typed(client):
    schema = client.get("/openapi.json").json()
    problems = []
    for path, operations in schema["paths"].items():
        for method, operation in operations.items():
            where = f"{method.upper()} {path}"
            if not operation.get("summary"):
                problems.append(f"{where}: no summary")
            success = {code: r for code, r in operation["responses"].items() if code.startswith("2")}
            if not success:
                problems.append(f"{where}: no success response")
            for code, response in success.items():
                content = response.get("content", {})
                typed = any(media.get("schema") not in (None, {}) for media in content.values())
                # A file download declares its media types (yaml, zip, octet-stream) instead of a schema.
                download = any(not media_type.endswith("json") for media_type in content)
                if not typed and not download:
                    problems.append(f"{where}: {code} has no response schema")
            if method in ("post", "put", "patch") and "requestBody" in operation:
                for media in operation["requestBody"]["content"].values():
                    if not media.get("schema"):
                        problems.append(f"{where}: untyped request body")
    assert not problems, "\n".join(problems)


def test_the_contract_routes_exist(client):
    paths = client.get("/openapi.json").json()["paths"]
    for path, method in [
        ("/api/models", "get"),
        ("/api/models/{model_id}", "get"),
        ("/api/models/{model_id}/revisions", "post"),
        ("/api/auth/login", "post"),
        ("/api/validate", "post"),
        ("/api/platforms", "get"),
        ("/api/models/import", "post"),
        ("/api/models/{model_id}/export", "get"),
        ("/api/models/{model_id}/diff", "get"),
    ]:
        assert method in paths.get(path, {}), f"{method.upper()} {path}"
    conflict = paths["/api/models/{model_id}/revisions"]["post"]["responses"]["409"]
    assert conflict["content"]["application/json"]["schema"] == {"$ref": "#/components/schemas/Conflict"}
    assert {"auth", "models", "revisions"} <= set(ROUTERS)


def test_security_schemes_are_declared(client):
    schemes = client.get("/openapi.json").json()["components"]["securitySchemes"]
    assert {"HTTPBearer", "APIKeyCookie"} <= set(schemes)
