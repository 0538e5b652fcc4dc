"""optimize.hybrid."""
