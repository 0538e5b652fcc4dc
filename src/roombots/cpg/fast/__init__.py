"""cpg.fast."""
