"""Algorithms: each analysis returns a typed :class:`bridgesim.result.Result`."""
