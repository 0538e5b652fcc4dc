"""reconfig.grid."""
