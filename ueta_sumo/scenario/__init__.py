"""Scenarios: background demand, orders and riders for one simulated day, and their files."""
