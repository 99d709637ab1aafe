"""dpem.sweep: the points of a sweep file, solved as `dpem sweep` solves them."""
from concurrent.futures import ThreadPoolExecutor

from . import _dpem


def sweep(file, jobs=1, threads=1, yes=False):
    """Solve every point of a sweep file (a run file with a [sweep] table; see the README's
    "Design sweeps") and return the rows of `dpem sweep`'s table.json, in point order: dicts
    with "point", the swept values by key, "status", "message", the fuel, "final_state", "cost"
    and "seconds". A point that fails is a row with its status; a bad [sweep] raises RunError
    (a ValueError) before any work. `jobs` points are solved at once (each releases the GIL),
    each with `threads` threads; the rows do not depend on either.
    """
    n = _dpem.sweep_size(str(file), yes)
    if jobs <= 1:
        return [_dpem.sweep_point(str(file), i, threads, yes) for i in range(n)]
    with ThreadPoolExecutor(max_workers=jobs) as pool:
        return list(pool.map(lambda i: _dpem.sweep_point(str(file), i, threads, yes), range(n)))
