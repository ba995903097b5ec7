"""Reports a user reads: figures in markdown and plots as PNG."""
