"""Grubhub's Meal Delivery Routing Problem (MDRP) instances as a world of their own.

The field's shared yardstick (Reyes et al. 2018; instances and evaluator in the public repository
``grubhub/mdrplib``, which has no licence, so neither is copied here): orders placed and ready at
integer minutes, couriers with shifts, Euclidean travel times rounded up to minutes, bundles of one
restaurant delivered in sequence, and couriers that cannot be diverted while executing an assignment.

The room stands on ``dispatch/`` (the Pareto filter) and ``fileio``; nothing below imports it.

* :mod:`~ueta_sumo.mdrp.instance` reads an instance folder and times travel between its points;
* :mod:`~ueta_sumo.mdrp.plan` times an assignment the way the problem defines it;
* :mod:`~ueta_sumo.mdrp.dispatch` holds the methods (greedy, pareto, reopt);
* :mod:`~ueta_sumo.mdrp.simulate` plays a method through the day, minute by minute;
* :mod:`~ueta_sumo.mdrp.solution` writes the evaluator's files, checks the problem's rules and scores;
* :mod:`~ueta_sumo.mdrp.run` runs methods over instances (``ueta mdrp``), with the official evaluator
  where it is given;
* :mod:`~ueta_sumo.mdrp.synthetic` writes small instances in the same format (tests, the demo).
"""
