"""reconfig.run."""
