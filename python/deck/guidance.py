"""deck.guidance: see the docstring of :mod:`deck._deck.guidance`."""

from ._deck.guidance import *  # noqa: F401,F403
from ._deck import guidance as _impl

__doc__ = _impl.__doc__
__all__ = [name for name in dir(_impl) if not name.startswith("_")]
