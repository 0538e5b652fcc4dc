"""reconfig.planning."""
