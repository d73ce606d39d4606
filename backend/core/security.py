"""Passwords (argon2id via argon2-cffi) and random tokens (sessions, API tokens).

Tokens are 256-bit random strings shown once; the database keeps only their sha256, so a leaked
database does not leak working credentials. A sha256 is enough there (unlike passwords) because
the tokens have full entropy.
"""

from __future__ import annotations

import hashlib
import secrets

from argon2 import Parameters, PasswordHasher
from argon2.exceptions import InvalidHashError, VerificationError

# argon2-cffi's default: RFC 9106's low-memory profile (argon2id, 64 MiB, 3 passes).
_hasher = PasswordHasher()

# Prefix of personal API tokens, so that a token pasted in the wrong place is recognisable.
API_TOKEN_PREFIX = "ddt_"


def hash_password(password: str) -> str:
    return _hasher.hash(password)


def verify_password(password_hash: str, password: str) -> bool:
    try:
        return _hasher.verify(password_hash, password)
    except (VerificationError, InvalidHashError):
        return False


# Verified against when the user does not exist, so that a login takes as long either way.
_dummy_hash = hash_password(secrets.token_urlsafe(16))


def verify_dummy(password: str) -> None:
    verify_password(_dummy_hash, password)


def use_parameters(parameters: Parameters) -> None:
    """Hash new passwords with other argon2 parameters (tests use argon2.profiles.CHEAPEST).
    Existing hashes carry their own parameters and still verify."""
    global _hasher, _dummy_hash
    _hasher = PasswordHasher.from_parameters(parameters)
    _dummy_hash = hash_password(secrets.token_urlsafe(16))


def new_token(prefix: str = "") -> str:
    return prefix + secrets.token_urlsafe(32)


def token_hash(token: str) -> str:
    return hashlib.sha256(token.encode("utf-8", "surrogatepass")).hexdigest()
