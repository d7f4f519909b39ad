"""deck.servo: see the docstring of :mod:`deck._deck.servo`."""

from ._deck.servo import *  # noqa: F401,F403
from ._deck import servo as _impl

__doc__ = _impl.__doc__
__all__ = [name for name in dir(_impl) if not name.startswith("_")]
