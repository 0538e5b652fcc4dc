"""Visualisation of simulated gaits: videos and snapshot strips (docs/gaits.md)."""
