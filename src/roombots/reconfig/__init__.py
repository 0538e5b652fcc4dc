"""Distributed reconfiguration of Roombots metamodules on a structured grid (paper Section IV).

Metamodules walk caterpillar-like over connector ports (floor, walls, exposed sockets of the
growing structure), guided by a virtual force field (eqs. 1-2) towards the active seeds of a
seeding recipe, avoiding the swept collision clouds of their transitions. See docs/reconfig.md.
"""
