"""reconfig.agent."""
