"""One process-wide counter: a state group's serial identifies its content uniquely."""
import itertools

_serials = itertools.count(1)


def next_serial() -> int:
    return next(_serials)
