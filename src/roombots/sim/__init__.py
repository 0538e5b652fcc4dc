"""Gaits, their fitness, and the batch evaluation engine (local threads or a Dask cluster)."""
