"""Host-side tools of divepilot: run metrics, plots, log decoding (used by the tools/ scripts)."""
