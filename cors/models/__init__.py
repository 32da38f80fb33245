"""Chat models behind one small async interface, with caching, retries and cost around them.

A backend implements one method, ``generate`` (:class:`Provider`); :class:`ModelClient`
wraps any of them once with the response cache, a concurrency limit, retries, timeouts,
cost accounting, a spend cap and a dry run. A backend that can also edit images implements
``edit_image`` (:class:`ImageEditor`), which ``ModelClient.edit_image`` wraps with the same
retries, limits, spend cap and cost. Backends import their SDK only when used:

>>> client = make_model("anthropic:claude-haiku-4-5", cache="cache/models.sqlite")  # doctest: +SKIP
"""

from cors.models.base import ImageEditor, Provider
from cors.models.batch import BatchImport, export_batch, import_batch_results, run_batch
from cors.models.cache import ResponseCache, request_key
from cors.models.client import ModelClient, RetryPolicy, Stats, parse_answer
from cors.models.errors import (
    CacheError,
    Deferred,
    ModelConfigError,
    ModelTimeout,
    ProviderError,
    QuotaExceeded,
    SpendLimitReached,
)
from cors.models.pricing import (
    IMAGE_PRICES,
    PRICES,
    ImagePrice,
    Price,
    image_price_for,
    price_for,
)
from cors.models.spec import make_model, parse_model_spec
from cors.models.spend import SpendCap
from cors.models.types import (
    Completion,
    Image,
    ImageEdit,
    ImageEditRequest,
    Message,
    Request,
    Response,
    Settings,
    Usage,
)

__all__ = [
    "IMAGE_PRICES",
    "PRICES",
    "BatchImport",
    "CacheError",
    "Completion",
    "Deferred",
    "Image",
    "ImageEdit",
    "ImageEditRequest",
    "ImageEditor",
    "ImagePrice",
    "Message",
    "ModelClient",
    "ModelConfigError",
    "ModelTimeout",
    "Price",
    "Provider",
    "ProviderError",
    "QuotaExceeded",
    "Request",
    "Response",
    "ResponseCache",
    "RetryPolicy",
    "Settings",
    "SpendCap",
    "SpendLimitReached",
    "Stats",
    "Usage",
    "export_batch",
    "image_price_for",
    "import_batch_results",
    "make_model",
    "parse_answer",
    "parse_model_spec",
    "price_for",
    "request_key",
    "run_batch",
]
