"""The plan check's defaults: what an ``ok`` plan may exceed, and how densely it is looked at.

A limit may be exceeded by 1e-4 of itself (a drive's rating is not a
percent), checked at 40 samples per interval of the plan's grid or mesh (10
per interval missed excesses of 0.2-0.8 % between grid points), and the
path may be left by 10 um. The task's ``check`` section overrides each.
"""

LIMIT_TOLERANCE = 1e-4
CHECK_DENSITY = 40
PATH_TOLERANCE_M = 1e-5
