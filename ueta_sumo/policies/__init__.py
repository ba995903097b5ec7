"""Dispatch policies behind one protocol: Greedy, Pareto, Random, Ablation, and a slot for PPO."""
