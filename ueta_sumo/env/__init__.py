"""The gymnasium environment of the dispatch CMDP; registered as ``ueta/Dispatch-v0``."""

import gymnasium

gymnasium.register(id="ueta/Dispatch-v0", entry_point="ueta_sumo.env.dispatch_env:make_dispatch_env")
