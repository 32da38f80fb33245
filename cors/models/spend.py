"""A spend cap as one budget that several model clients draw on (a run's judge and describer).

Each :class:`~cors.models.client.ModelClient` reserves a call's worst-case cost before
sending it, releases the reservation when the call ends, and charges what the call cost.
Clients given the same :class:`SpendCap` therefore stop together once *their sum* could
pass the cap, instead of each spending up to it.
"""

from __future__ import annotations

from cors.models.errors import ModelConfigError, SpendLimitReached


class SpendCap:
    """``limit`` USD for every client that holds this object (mutable accounting, not a value).

    ``spent`` is what the clients have paid; ``reserved`` is the worst case of the calls in
    flight. All clients of one cap run on one event loop at a time, so the check and the
    reservation in :meth:`reserve` happen without an ``await`` between them.
    """

    def __init__(self, limit: float):
        if not limit >= 0:
            raise ModelConfigError(
                f"the spend cap must be a non-negative amount of USD, got {limit!r}"
            )
        self.limit = float(limit)
        self.spent = 0.0
        self.reserved = 0.0

    def check(self, amount: float, who: str, what: str = "the next call") -> None:
        """Raise :class:`SpendLimitReached` if ``amount`` more could take the spend past the cap."""
        if self.spent + self.reserved + amount > self.limit:
            raise SpendLimitReached(
                f"spend cap ${self.limit:.4f} reached for {who}: "
                f"spent ${self.spent:.4f} (by every client "
                f"sharing this cap), ${self.reserved:.4f} in flight, and {what} may cost up to "
                f"${amount:.4f}; raise the cap or resume later (cached answers are kept)"
            )

    def reserve(self, amount: float, who: str) -> None:
        """Hold ``amount`` for a call about to be sent, or raise if it does not fit."""
        self.check(amount, who)
        self.reserved += amount

    def release(self, amount: float) -> None:
        """The call holding ``amount`` has ended (its cost is charged separately)."""
        self.reserved -= amount

    def charge(self, cost: float | None) -> None:
        """Count ``cost`` USD as spent (``None``, an unknown cost, counts nothing)."""
        if cost:
            self.spent += cost

    def __repr__(self) -> str:
        return f"SpendCap(limit={self.limit}, spent={self.spent}, reserved={self.reserved})"
