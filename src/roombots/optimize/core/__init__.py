"""optimize.core."""
