"""Repainting rendered views with an image model (OpenAI image edit), cached on disk; optional.

A :class:`Repainter` sends one rendered camera view and a situation's text to an image-edit
model and gets back a PNG of the same scene with the situation drawn in photorealistically.
It is off by default: nothing in the simulator or the benchmark calls it unless asked
(``cors render ... --repaint openai:gpt-image-1``), and the benchmark's images are the plain
renders. Needs ``pip install 'cors-planner[repaint]'`` (the ``openai`` SDK and Pillow).

This module is the drawing side only: the prompt, which images, the cache of answers, the
files written and the report. The call itself is the model layer's
(:meth:`cors.models.ModelClient.edit_image`): its retries (exactly the ``retry-after`` a
provider asks for), spend cap, cost, timeouts and secret handling, the SDK imported lazily
with an install hint. The key comes from ``OPENAI_API_KEY`` (or ``api_key=``) and never
enters a cache key, a file name or a message.

Every answer is kept in a :class:`RepaintCache`: one PNG file per request under a cache
directory, named by the SHA-256 of the canonical JSON of provider, model, base URL, size,
quality, prompt version, prompt text and the SHA-256 of the input image. Only answers that
decode as PNG images are stored; a second identical run sends nothing.
"""

from __future__ import annotations

import asyncio
import hashlib
import io
import os
import tempfile
from collections.abc import Awaitable, Callable, Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from cors.errors import install_hint
from cors.models import (
    CacheError,
    ImageEditRequest,
    ImagePrice,
    ModelClient,
    ModelConfigError,
    ProviderError,
    RetryPolicy,
    SpendCap,
    Usage,
)
from cors.models.cache import canonical_json
from cors.models.redact import redact_url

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


@dataclass(frozen=True)
class RepaintStats:
    """What one :class:`Repainter` has done so far (a snapshot): its model client's calls,
    attempts, retries and usage, its cache hits, and the repaints that failed."""

    calls: int = 0
    """Edits answered by the model (each one paid for, kept or not)."""
    attempts: int = 0
    retries: int = 0
    cache_hits: int = 0
    failures: int = 0
    """Repaints that raised: the call failed, or its answer was not a PNG (not kept)."""
    usage: Usage = field(default_factory=Usage)
    """Tokens the provider reported, summed, and their cost (``None`` when unknown)."""


class Repainter:
    """An image-edit model that repaints a rendered view with a situation, cached.

    ``spec`` is ``openai:<model>`` (e.g. ``openai:gpt-image-1``); ``base_url`` (else
    ``OPENAI_BASE_URL``) points at any server that speaks ``POST /v1/images/edits``.
    ``cache`` is a directory (default :func:`default_cache_dir`) or a :class:`RepaintCache`.
    ``quality`` is sent only when given (the model's default otherwise). ``retry``,
    ``timeout`` (seconds per attempt), ``spend_cap`` (USD, or a shared
    :class:`~cors.models.SpendCap`), ``image_prices`` and ``sleep`` (the function that waits
    between attempts; tests pass a recorder) go to the :class:`~cors.models.ModelClient`
    that sends the edits, :attr:`client`.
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
        spend_cap: float | SpendCap | None = None,
        image_prices: Mapping[str, ImagePrice] | None = None,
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
                f"unknown repaint backend {backend!r} in {spec!r}; "
                f"choose one of: {', '.join(PROVIDERS)}"
            )
        if not model:
            raise ModelConfigError(f"repaint model spec {spec!r} names no model after '{backend}:'")
        try:
            import PIL  # noqa: F401  (checked now: every answer is decoded before it is kept)
        except ImportError:
            raise ModelConfigError(f"repainting needs Pillow: {INSTALL_HINT}") from None
        from cors.models.openai_backend import OpenAIProvider  # imports the SDK, or says how

        provider = OpenAIProvider(
            model, api_key=api_key, base_url=base_url, http_client=http_client
        )
        provider.check_key()  # no key: fail now, before anything is rendered or sent
        self.client = ModelClient(
            provider,
            retry=retry,
            timeout=timeout,
            spend_cap=spend_cap,
            image_prices=image_prices,
            sleep=sleep,
            seed=seed,
        )
        self.provider = backend
        self.model = model
        self.base_url = provider.base_url
        self.quality = quality
        self.cache = (
            cache if isinstance(cache, RepaintCache) else RepaintCache(cache or default_cache_dir())
        )
        self._cache_hits = 0
        self._rejected = 0

    @property
    def name(self) -> str:
        return f"{self.provider}:{self.model}"

    @property
    def stats(self) -> RepaintStats:
        """The counts so far: the client's calls, attempts and retries, and the cache's hits."""
        client = self.client.stats
        return RepaintStats(
            calls=client.calls,
            attempts=client.attempts,
            retries=client.retries,
            cache_hits=self._cache_hits,
            failures=client.failures + self._rejected,
            usage=client.usage,
        )

    def __repr__(self) -> str:  # never shows the key, nor a credential in the base URL
        return (
            f"Repainter({self.name!r}, base_url={redact_url(self.base_url)!r}, "
            f"cache={self.cache!r})"
        )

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
            self._cache_hits += 1
            return hit
        request = ImageEditRequest(
            image_png, repaint_prompt(description), size=size, quality=self.quality
        )
        png = (await self.client.edit_image(request)).image
        try:
            check_png(png, f"{self.name}'s answer")
        except ValueError as exc:
            # Not asked again: a server that sends something else is unlikely to change its
            # mind, and every answer is paid for.
            self._rejected += 1
            raise ProviderError(f"{exc}; it is not kept") from None
        self.cache.put(key, png)
        return png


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
