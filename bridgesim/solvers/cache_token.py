"""The cache token of a numba kernel built by a factory: a hash of the source files its compiled code inlines.

numba's disk cache keys a function on its own source and its closure variables, not on the modules whose
``@njit`` helpers it inlines (the random streams, the polynomial sine): an edit there would leave a stale cached
kernel.  A factory closes its kernel over this token, so that such an edit gives another cache entry.
"""

from __future__ import annotations

import hashlib
from types import ModuleType


def source_token(*modules: ModuleType) -> int:
    """A 56-bit integer from the SHA-256 of the source files of ``modules``, in order.

    Parameters
    ----------
    *modules
        The modules whose source the kernel depends on.

    Returns
    -------
    int
        The first 7 bytes of the digest, little-endian (fits a numba int64 closure constant).
    """
    h = hashlib.sha256()
    for mod in modules:
        with open(mod.__file__, "rb") as fh:
            h.update(fh.read())
    return int.from_bytes(h.digest()[:7], "little")
