"""deck.synth: see the docstring of :mod:`deck._deck.synth`."""

from ._deck.synth import *  # noqa: F401,F403
from ._deck import synth as _impl

__doc__ = _impl.__doc__
__all__ = [name for name in dir(_impl) if not name.startswith("_")]
