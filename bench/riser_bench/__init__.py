"""The benchmark of dsmcParcelFoam against MPPICFoam on Tanaka et al.'s riser
(``bench/riser``): cases (the riser and its MPPICFoam twin), runner (the
runs and their per-step costs), ratios (the figures the README quotes) and
cli (the command)."""
