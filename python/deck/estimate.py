"""deck.estimate: see the docstring of :mod:`deck._deck.estimate`."""

from ._deck.estimate import *  # noqa: F401,F403
from ._deck import estimate as _impl

__doc__ = _impl.__doc__
__all__ = [name for name in dir(_impl) if not name.startswith("_")]
