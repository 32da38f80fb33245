"""The model layer's errors, all :class:`cors.errors.ModelError`: which are retried and which not.

Messages never carry an API key: providers scrub the key, and any credential in a URL, out
of every error text they raise (see :func:`scrub`).
"""

from __future__ import annotations

from datetime import UTC

from cors.errors import ModelError


class ModelConfigError(ModelError, ValueError):
    """A model is configured wrongly: a bad spec, a missing SDK or key, a missing price."""


class ProviderError(ModelError):
    """A provider call failed. ``retryable`` says whether trying again may help.

    ``status`` is the HTTP status where there was one; ``retry_after`` the seconds the
    provider asked to wait (from ``retry-after`` / ``retry-after-ms``), if it said.
    """

    def __init__(
        self,
        message: str,
        *,
        status: int | None = None,
        retryable: bool = False,
        retry_after: float | None = None,
    ):
        super().__init__(message)
        self.status = status
        self.retryable = retryable
        self.retry_after = retry_after


class ModelTimeout(ProviderError):
    """One attempt took longer than its timeout (retried)."""

    def __init__(self, message: str):
        super().__init__(message, retryable=True)


class QuotaExceeded(ProviderError):
    """The provider refused for lack of credit or a spend limit (a 429 that waiting won't fix)."""

    def __init__(self, message: str, *, status: int | None = 429):
        super().__init__(message, status=status, retryable=False)


class SpendLimitReached(ModelError):
    """The next call could take the spend past the cap set on the client; nothing was sent."""


class CacheError(ModelError):
    """The response cache could not be read or written (never silently ignored)."""


# HTTP statuses worth another attempt: rate limits, overload (Anthropic's 529), server errors.
RETRYABLE_STATUS = frozenset({408, 409, 429, 500, 502, 503, 504, 529})

# Words by which providers say a 429 is about money, not rate: OpenAI's "insufficient_quota"
# ("You exceeded your current quota"), a billing hard limit, an exhausted credit balance, or
# Anthropic's workspace spend limit ("reached your specified workspace API usage limits").
# A bare "quota" is not enough: some servers call a per-minute rate limit a quota.
_QUOTA_MARKERS = (
    "insufficient_quota",
    "exceeded your current quota",
    "billing",
    "credit balance",
    "spend limit",
    "spending limit",
    "usage limit",
)


def is_quota_error(*texts: object) -> bool:
    """Whether any of ``texts`` (error codes, types, messages) names a quota or spend limit."""
    joined = " ".join(str(t).lower() for t in texts if t)
    return any(marker in joined for marker in _QUOTA_MARKERS)


def scrub(text: str, *secrets: str | None) -> str:
    """``text`` with every secret (API key) replaced by ``***``, and every URL in it without
    userinfo or key-like query values (see :func:`cors.models.redact.redact_url`)."""
    from cors.models.redact import redact_urls

    for secret in secrets:
        if secret:
            text = text.replace(secret, "***")
    return redact_urls(text)


def parse_retry_after(headers: object) -> float | None:
    """Seconds to wait from ``retry-after-ms`` or ``retry-after`` (seconds or an HTTP date)."""
    get = getattr(headers, "get", None)
    if get is None:
        return None
    ms = get("retry-after-ms")
    if ms is not None:
        try:
            return max(0.0, float(ms) / 1000.0)
        except ValueError:
            pass
    value = get("retry-after")
    if value is None:
        return None
    try:
        return max(0.0, float(value))
    except ValueError:
        pass
    from datetime import datetime
    from email.utils import parsedate_to_datetime

    try:
        when = parsedate_to_datetime(value)
    except (TypeError, ValueError):
        return None
    if when.tzinfo is None:
        when = when.replace(tzinfo=UTC)
    return max(0.0, (when - datetime.now(UTC)).total_seconds())


class Deferred(ModelError):
    """A batch-collecting client has no cached answer yet: the request was set aside for a
    batch file, and whatever needed the answer stops here, to go on after the import."""


def status_error(message: str, status: int, headers: object, *, quota: bool) -> ProviderError:
    """The error for an HTTP error status: a quota refusal (not retried), or a provider error
    retried when the status is one of :data:`RETRYABLE_STATUS`, honouring ``retry-after``."""
    if quota:
        return QuotaExceeded(message + " (a spend or credit limit; not retried)", status=status)
    return ProviderError(
        message,
        status=status,
        retryable=status in RETRYABLE_STATUS,
        retry_after=parse_retry_after(headers),
    )
