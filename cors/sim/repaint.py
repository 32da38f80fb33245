"""Repainting rendered views with an image model (OpenAI image edit), cached on disk; optional.

A :class:`Repainter` sends one rendered camera view and a situation's text to an image-edit
model and gets back a PNG of the same scene with the situation drawn in photorealistically.
It is off by default: nothing in the simulator or the benchmark calls it unless asked
(``cors render ... --repaint openai:gpt-image-1``), and the benchmark's images are the plain
renders. Needs ``pip install 'cors-planner[repaint]'`` (the ``openai`` SDK and Pillow).

The model layer's conventions hold here too: the SDK is imported lazily with an install
hint, the key comes from ``OPENAI_API_KEY`` (or ``api_key=``) and never enters a cache key,
a file name or a message, errors are :class:`~cors.models.errors.ProviderError` with
``retryable`` set, the SDK's own retries are off and :class:`~cors.models.RetryPolicy`
paces ours (exactly the ``retry-after`` a provider asks for).

Every answer is kept in a :class:`RepaintCache`: one PNG file per request under a cache
directory, named by the SHA-256 of the canonical JSON of provider, model, base URL, size,
quality, prompt version, prompt text and the SHA-256 of the input image. Only answers that
decode as PNG images are stored; a second identical run sends nothing.
"""

from __future__ import annotations

import asyncio
import base64
import binascii
import hashlib
import io
import os
import random
import tempfile
from collections.abc import Awaitable, Callable, Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from cors.errors import install_hint
from cors.models.cache import canonical_json
from cors.models.client import RetryPolicy
from cors.models.errors import CacheError, ModelConfigError, ModelTimeout, ProviderError, scrub

REPAINT_PROMPT_VERSION = "cors-repaint-1"
"""Enters every repaint's cache key: change it whenever :data:`REPAINT_PROMPT` changes."""

REPAINT_PROMPT = (
    "This image is a view from a ceiling-mounted camera looking down into an indoor space. "
    "The camera is aimed at an area of the floor near the centre of the image. Edit the image "
    "so that this situation is present in that area:\n\n{description}\n\n"
    "Keep the rest of the scene as it is: the same camera position and angle, the same walls, "
    "shelves, furniture, floor and lighting. Make the result photorealistic, like a real "
    "security-camera photograph. Do not add text overlays, captions, labels, borders or "
    "watermarks; text belongs in the image only where the situation itself has it, such as "
    "the words on a sign."
)

PROVIDERS = ("openai",)
INSTALL_HINT = install_hint("repaint")
DEFAULT_SIZE = "1024x1024"
DEFAULT_TIMEOUT = 300.0
"""Seconds per attempt: an image edit takes far longer than a chat answer."""

_PNG_SIGNATURE = b"\x89PNG\r\n\x1a\n"


def _openai_sdk() -> Any:
    from cors.models.openai_backend import _sdk

    return _sdk()


def repaint_prompt(description: str) -> str:
    """The image model's instruction for one situation ``description`` (the catalogue text)."""
    if not description or not description.strip():
        raise ModelConfigError("a repaint needs the situation's description; it is empty")
    return REPAINT_PROMPT.format(description=description.strip())


def default_cache_dir() -> Path:
    """Beside the model-answer cache: ``<model cache dir>/repaint`` (``$CORS_CACHE`` moves both)."""
    from cors.models.options import default_cache_path

    return default_cache_path().parent / "repaint"


def check_png(data: bytes, what: str) -> None:
    """Raise ``ValueError`` naming ``what`` unless ``data`` is a PNG that Pillow decodes."""
    try:
        from PIL import Image
    except ImportError:
        raise ModelConfigError(f"repainting needs Pillow: {INSTALL_HINT}") from None
    if not data.startswith(_PNG_SIGNATURE):
        raise ValueError(f"{what} is not a PNG image ({len(data)} bytes)")
    try:
        with Image.open(io.BytesIO(data)) as im:
            im.load()  # decodes every pixel: a truncated file fails here, not later
            if im.format != "PNG" or im.width < 1 or im.height < 1:
                raise ValueError(f"{what} is not a PNG image")
    except (OSError, SyntaxError) as exc:  # Pillow's errors for undecodable files
        raise ValueError(f"{what} does not decode as a PNG image ({exc})") from None


class RepaintCache:
    """Repainted PNGs on disk, one file per request key (``<dir>/<k[:2]>/<k>.png``).

    Writes are atomic (a temporary file in the same directory, then a rename), so a killed
    run never leaves half an image behind. Read and write failures raise
    :class:`~cors.models.errors.CacheError`; they are never ignored.
    """

    def __init__(self, directory: str | Path):
        self.directory = Path(directory)

    def path(self, key: str) -> Path:
        return self.directory / key[:2] / f"{key}.png"

    def get(self, key: str) -> bytes | None:
        """The stored PNG for ``key``, or ``None``."""
        path = self.path(key)
        try:
            data = path.read_bytes()
        except FileNotFoundError:
            return None
        except OSError as exc:
            raise CacheError(f"cannot read the repaint cache {path}: {exc}") from exc
        try:
            check_png(data, f"repaint cache entry {path}")
        except ValueError as exc:
            raise CacheError(f"{exc}; delete the file and run again") from None
        return data

    def put(self, key: str, png: bytes) -> None:
        """Store ``png`` under ``key`` (it must already have passed :func:`check_png`)."""
        path = self.path(key)
        try:
            path.parent.mkdir(parents=True, exist_ok=True)
            fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=".tmp-", suffix=".png")
            try:
                with os.fdopen(fd, "wb") as f:
                    f.write(png)
                os.replace(tmp, path)
            except BaseException:
                os.unlink(tmp)
                raise
        except OSError as exc:
            raise CacheError(f"cannot write the repaint cache {path}: {exc}") from exc

    def __len__(self) -> int:
        return sum(1 for _ in self.directory.glob("??/*.png"))

    def __repr__(self) -> str:
        return f"RepaintCache({str(self.directory)!r})"


@dataclass
class RepaintStats:
    """Running totals of one :class:`Repainter` (mutable accounting, not a value)."""

    calls: int = 0
    attempts: int = 0
    retries: int = 0
    cache_hits: int = 0
    failures: int = 0
    usage: dict[str, int] = field(default_factory=dict)
    """Token counts the provider reported (``input_tokens``, ``output_tokens``), summed."""


class Repainter:
    """An image-edit model that repaints a rendered view with a situation, cached.

    ``spec`` is ``openai:<model>`` (e.g. ``openai:gpt-image-1``); ``base_url`` (else
    ``OPENAI_BASE_URL``) points at any server that speaks ``POST /v1/images/edits``.
    ``cache`` is a directory (default :func:`default_cache_dir`) or a :class:`RepaintCache`.
    ``quality`` is sent only when given (the model's default otherwise). ``sleep`` is the
    function that waits between attempts (tests pass a recorder).
    """

    def __init__(
        self,
        spec: str,
        *,
        base_url: str | None = None,
        api_key: str | None = None,
        cache: RepaintCache | str | Path | None = None,
        quality: str | None = None,
        retry: RetryPolicy | None = None,
        timeout: float = DEFAULT_TIMEOUT,
        sleep: Callable[[float], Awaitable[Any]] = asyncio.sleep,
        seed: int | None = None,
        http_client: Any = None,
    ):
        if not isinstance(spec, str) or ":" not in spec:
            raise ModelConfigError(
                f"repaint model spec {spec!r} must be 'backend:model', e.g. 'openai:gpt-image-1'"
            )
        backend, _, model = spec.partition(":")
        backend, model = backend.strip().lower(), model.strip()
        if backend not in PROVIDERS:
            raise ModelConfigError(
                f"unknown repaint backend {backend!r} in {spec!r}; choose one of: {', '.join(PROVIDERS)}"
            )
        if not model:
            raise ModelConfigError(f"repaint model spec {spec!r} names no model after '{backend}:'")
        if timeout <= 0:
            raise ModelConfigError(f"timeout must be positive, got {timeout}")
        try:
            import PIL  # noqa: F401  (checked now: every answer is decoded before it is kept)
        except ImportError:
            raise ModelConfigError(f"repainting needs Pillow: {INSTALL_HINT}") from None
        from cors.models.openai_backend import OpenAIProvider

        # The chat backend already owns the SDK import (with its install hint), the key and
        # base-URL rules and the mapping of SDK errors to ours (scrubbed, retryable, quota,
        # retry-after); the image edit borrows its client rather than repeating all of that.
        self._openai = OpenAIProvider(
            model, api_key=api_key, base_url=base_url, http_client=http_client
        )
        self._openai._key()  # no key: fail now, before anything is rendered or sent
        self.provider = backend
        self.model = model
        self.base_url = self._openai.base_url
        self.quality = quality
        self.cache = (
            cache if isinstance(cache, RepaintCache) else RepaintCache(cache or default_cache_dir())
        )
        self.retry = retry or RetryPolicy()
        self.timeout = timeout
        self.stats = RepaintStats()
        self._sleep = sleep
        self._rng = random.Random(seed)

    @property
    def name(self) -> str:
        return f"{self.provider}:{self.model}"

    def __repr__(self) -> str:  # never shows the key
        return f"Repainter({self.name!r}, base_url={self.base_url!r}, cache={self.cache!r})"

    def key(self, image_png: bytes, description: str, *, size: str = DEFAULT_SIZE) -> str:
        """The cache key of one repaint: everything that shapes the answer, never the key."""
        payload = {
            "provider": self.provider,
            "model": self.model,
            "base_url": self.base_url,
            "size": size,
            "quality": self.quality,
            "prompt_version": REPAINT_PROMPT_VERSION,
            "prompt": repaint_prompt(description),
            "image_sha256": hashlib.sha256(image_png).hexdigest(),
        }
        return hashlib.sha256(canonical_json(payload).encode("utf-8")).hexdigest()

    async def repaint(
        self, image_png: bytes, description: str, *, size: str = DEFAULT_SIZE
    ) -> bytes:
        """``image_png`` repainted with ``description``: PNG bytes, from the cache or the model."""
        check_png(image_png, "the image to repaint")
        key = self.key(image_png, description, size=size)
        hit = self.cache.get(key)
        if hit is not None:
            self.stats.cache_hits += 1
            return hit
        png = await self._attempts(image_png, repaint_prompt(description), size)
        self.stats.calls += 1
        self.cache.put(key, png)
        return png

    async def _attempts(self, image_png: bytes, prompt: str, size: str) -> bytes:
        for attempt in range(self.retry.max_attempts):
            self.stats.attempts += 1
            try:
                return await asyncio.wait_for(self._edit(image_png, prompt, size), self.timeout)
            except TimeoutError:
                error: ProviderError = ModelTimeout(
                    f"{self.name}: no image within {self.timeout:g} s"
                )
            except ProviderError as exc:
                error = exc
            too_long = (
                error.retry_after is not None and error.retry_after > self.retry.max_retry_after
            )
            if not error.retryable or too_long or attempt + 1 == self.retry.max_attempts:
                self.stats.failures += 1
                if error.retryable and too_long:
                    error.args = (
                        (
                            f"{error} (the provider asks to wait {error.retry_after:g} s, more "
                            f"than max_retry_after={self.retry.max_retry_after:g} s; not retried)"
                        ),
                    )
                elif error.retryable:
                    error.args = (f"{error} (gave up after {attempt + 1} attempts)",)
                raise error
            self.stats.retries += 1
            await self._sleep(self.retry.delay(attempt, error.retry_after, self._rng))
        raise AssertionError("unreachable: the loop returns or raises")

    async def _edit(self, image_png: bytes, prompt: str, size: str) -> bytes:
        client = self._openai._client()
        options: dict[str, Any] = {"model": self.model, "prompt": prompt, "size": size}
        if self.quality is not None:
            options["quality"] = self.quality
        sdk = _openai_sdk()
        try:
            # A file tuple with a name and type: servers check the upload's media type.
            response = await self._openai._call(
                f"the image edit of {self.model} at {self.base_url}",
                client.images.edit,
                image=("view.png", image_png, "image/png"),
                **options,
            )
        except sdk.APIError as exc:  # e.g. a body that is not the JSON of an images response
            raise ProviderError(
                scrub(
                    f"{self.name}: unusable answer from {self.base_url} ({exc})",
                    *self._openai._secrets(),
                )
            ) from None
        self._count_usage(getattr(response, "usage", None))
        data = getattr(response, "data", None) or []
        b64 = getattr(data[0], "b64_json", None) if data else None
        if not b64:
            raise ProviderError(f"{self.name}: the answer holds no base64 image (data[0].b64_json)")
        try:
            png = base64.b64decode(b64, validate=True)
        except (binascii.Error, ValueError):
            raise ProviderError(
                f"{self.name}: the answer's data[0].b64_json is not valid base64"
            ) from None
        try:
            check_png(png, f"{self.name}'s answer")
        except ValueError as exc:
            # Not retried: a server that sends something else is unlikely to change its mind,
            # and every attempt is paid for.
            raise ProviderError(f"{exc}; it is not kept") from None
        return png

    def _count_usage(self, usage: Any) -> None:
        for name in ("input_tokens", "output_tokens"):
            value = getattr(usage, name, None)
            if isinstance(value, int):
                self.stats.usage[name] = self.stats.usage.get(name, 0) + value


@dataclass(frozen=True)
class RepaintTask:
    """One rendered image to repaint: its file (relative to the output directory) and text."""

    file: str
    description: str

    @property
    def repainted_file(self) -> str:
        """Where the repainted copy goes: beside the image, ``<stem>_repainted.png``."""
        return f"{self.file.removesuffix('.png')}_repainted.png"


@dataclass
class RepaintReport:
    """What :func:`repaint_files` did: files written and the failures, by image file."""

    written: list[str] = field(default_factory=list)
    failed: dict[str, str] = field(default_factory=dict)


async def repaint_files(
    repainter: Repainter,
    tasks: Sequence[RepaintTask],
    out_dir: str | Path,
    *,
    size: str = DEFAULT_SIZE,
    concurrency: int = 4,
    progress: Callable[[int, int, RepaintTask, str | None], None] | None = None,
) -> RepaintReport:
    """Repaint every task's image under ``out_dir``, at most ``concurrency`` at once.

    Each repainted copy is written atomically beside its image. A failed image does not stop
    the others (their answers are paid for and kept); it is listed in the report's
    ``failed`` with its error. ``progress(done, total, task, error)`` follows each image.
    """
    if concurrency < 1:
        raise ModelConfigError(f"concurrency must be at least 1, got {concurrency}")
    out = Path(out_dir)
    gate = asyncio.Semaphore(concurrency)
    report = RepaintReport()
    done = 0

    async def one(task: RepaintTask) -> None:
        nonlocal done
        error: str | None = None
        async with gate:
            try:
                png = await repainter.repaint(
                    (out / task.file).read_bytes(), task.description, size=size
                )
                target = out / task.repainted_file
                tmp = target.with_suffix(".png.tmp")
                tmp.write_bytes(png)
                os.replace(tmp, target)
                report.written.append(task.file)
            except ProviderError as exc:
                error = str(exc)
            except (OSError, ValueError) as exc:  # an unreadable or non-PNG render
                error = f"{task.file}: {exc}"
        if error is not None:
            report.failed[task.file] = error
        done += 1
        if progress is not None:
            progress(done, len(tasks), task, error)

    await asyncio.gather(*(one(t) for t in tasks))
    return report


def repaint_tasks(
    index: Mapping[str, Any], descriptions: Mapping[tuple[str, str], str]
) -> list[RepaintTask]:
    """The images of ``index`` whose (scenario, region) has a description, in index order."""
    tasks = []
    for (scenario, region), description in descriptions.items():
        for image in index["scenarios"][scenario][region]["images"]:
            tasks.append(RepaintTask(image["file"], description))
    return tasks


def record_repainted(index: dict[str, Any], report: RepaintReport) -> None:
    """Add ``"repainted": file`` to every image entry of ``index`` that was repainted."""
    written = set(report.written)
    for regions in index["scenarios"].values():
        for entry in regions.values():
            for image in entry["images"]:
                if image["file"] in written:
                    image["repainted"] = RepaintTask(image["file"], "").repainted_file
