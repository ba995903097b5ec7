"""The evaluation pipeline: experiment groups A–E × scales × seeds, resumable, with tables and tests."""
