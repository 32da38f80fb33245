"""Bearer tokens: who may use the service, and whose missions are whose.

A token file has one token a line, ``name:token`` or the token alone (named ``token-N`` by
its line); blank lines and lines starting with ``#`` are skipped. A token is at least
:data:`MIN_TOKEN` characters of printable ASCII without spaces or ``:``. Tokens are kept only
as SHA-256 digests and compared in constant time (:func:`hmac.compare_digest` against every
digest, with no early exit); an owner is known by its digest, which is what the journal
stores, never the token itself.
"""

from __future__ import annotations

import hashlib
import hmac
import ipaddress
from dataclasses import dataclass
from pathlib import Path

from cors.errors import CorsError

MIN_TOKEN = 16
"""Characters a token needs at least; make one with
``python -c "import secrets; print(secrets.token_urlsafe(24))"``."""

COOKIE = "cors_token"
"""The cookie the live page's browser keeps the token in (HttpOnly, SameSite=Strict)."""

ANONYMOUS = "anonymous"
"""The owner of every mission when the server runs without tokens (on loopback only)."""


class TokenError(CorsError):
    """A token file that cannot be used (names the line, never shows the token)."""


@dataclass(frozen=True)
class Owner:
    """Who made a request: the token's name (for logs) and its digest (owns missions)."""

    name: str
    id: str


def digest(token: str) -> str:
    """The SHA-256 hex digest a token is known by."""
    return hashlib.sha256(token.encode("utf-8")).hexdigest()


class Tokens:
    """The tokens of ``--token-file``, by digest; empty when the server runs without them."""

    def __init__(self, named: dict[str, str] | None = None):
        self._by_digest = {digest(token): name for name, token in (named or {}).items()}
        self._digests = [bytes.fromhex(d) for d in self._by_digest]

    @classmethod
    def from_file(cls, path: str | Path) -> Tokens:
        """The tokens of a token file; :class:`TokenError` naming a bad line by number."""
        try:
            text = Path(path).read_text("utf-8")
        except (OSError, UnicodeDecodeError) as exc:
            raise TokenError(
                f"cannot read the token file: {getattr(exc, 'strerror', None) or exc}"
            ) from None
        named: dict[str, str] = {}
        seen: set[str] = set()
        for n, line in enumerate(text.splitlines(), 1):
            line = line.strip()
            if not line or line.startswith("#"):
                continue
            name, _, token = line.rpartition(":")
            name = name.strip() or f"token-{n}"
            token = token.strip()
            if (
                len(token) < MIN_TOKEN
                or not token.isascii()
                or not token.isprintable()
                or " " in token
            ):
                raise TokenError(
                    f"token file line {n}: a token is at least {MIN_TOKEN} printable ASCII "
                    "characters "
                    "without spaces or ':'"
                )
            if name in named:
                raise TokenError(f"token file line {n}: the name {name!r} is used twice")
            if token in seen:
                raise TokenError(f"token file line {n}: the same token is on two lines")
            named[name] = token
            seen.add(token)
        if not named:
            raise TokenError("the token file has no token")
        return cls(named)

    @property
    def required(self) -> bool:
        """Whether requests need a token (a token file was given)."""
        return bool(self._by_digest)

    def owner(self, token: str | None) -> Owner | None:
        """The owner of ``token``, or None; every known digest is compared, in constant time."""
        if not self.required:
            return Owner(ANONYMOUS, ANONYMOUS)
        if not token:
            return None
        given = hashlib.sha256(token.encode("utf-8", "replace")).digest()
        found = None
        for d in self._digests:  # no early exit: the time does not tell which token matched
            if hmac.compare_digest(given, d):
                found = d
        if found is None:
            return None
        return Owner(self._by_digest[found.hex()], found.hex())


def is_loopback(host: str) -> bool:
    """Whether ``host`` is a loopback address (``127.0.0.0/8``, ``::1`` or ``localhost``)."""
    if host.strip().lower() == "localhost":
        return True
    try:
        return ipaddress.ip_address(host.strip("[]")).is_loopback
    except ValueError:
        return False  # a host name other than localhost may resolve anywhere


def bearer(header: str | None) -> str | None:
    """The token of an ``Authorization: Bearer TOKEN`` header, or None."""
    if not header:
        return None
    scheme, _, value = header.partition(" ")
    return value.strip() or None if scheme.lower() == "bearer" else None


__all__ = [
    "ANONYMOUS",
    "COOKIE",
    "MIN_TOKEN",
    "Owner",
    "TokenError",
    "Tokens",
    "bearer",
    "digest",
    "is_loopback",
]
