"""optimize.runs."""
