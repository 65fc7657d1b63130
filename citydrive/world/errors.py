"""`CityError`: everything that goes wrong in the city room, with a message a person can act on."""

from __future__ import annotations


class CityError(RuntimeError):
    """SUMO could not start, a network or route is unusable, or the simulation failed mid-run.

    Errors raised by libsumo are wrapped into this one, with what the city was doing at the
    time and, where SUMO wrote one, the last lines of its error log.
    """
