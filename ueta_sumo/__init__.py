"""ueta_sumo: ETA-aware dispatch for on-demand delivery, coupled to the SUMO traffic simulator."""

__version__ = "0.1.0"
