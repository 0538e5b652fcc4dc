"""optimize.baselines."""
